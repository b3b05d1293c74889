// Uses the installed library: simulate 1 s of the paper's Fig. 8 case and print max |y|.
#include <cstdio>

#include <wheelset/analysis/simulation.hpp>
#include <wheelset/config/scenario.hpp>

int main() {
  wheelset::Scenario s = wheelset::default_scenario();
  s.duration = 1.0;
  const wheelset::RunSummary r = wheelset::simulate(s, {});
  std::printf("consumer: status %s, max |y| = %.6g m, %ld steps\n", wheelset::to_string(r.status), r.envelope.max_abs_y, r.steps);
  return r.status == wheelset::RunStatus::Completed && r.envelope.max_abs_y > 0 ? 0 : 1;
}
