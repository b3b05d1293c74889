// Stage 5 of the paper's study, Fig. 8: frictional work per segment around the wheel at
// the paper's speed, e = fig8_gpe, beta = 45 deg (docs/model.md §8). Writes fig8_work/ in
// the format of `wheelset wear`.
#include "paper/stages.hpp"

namespace wheelset::paper {

bool run_fig8_work(Context& c, WorkStage& r) {
  const Scenario s = paper_wear_scenario("paper-fig8", fig8_gpe, 45.0 * deg, 1000e3, 1000e3, c.quick);
  if (!run_wear_stage(c, 5, "Fig. 8 frictional work per segment", dir_work, s, r.run)) return false;
  const auto& work = r.run.state.first_work;
  r.left = periodicity(work[0]);
  const Periodicity right = periodicity(work[1]);
  double total = 0.0;
  for (double x : work[0]) total += x;
  c.numbers["fig8"] = {{"status", wear::to_string(r.run.status)},
                       {"segments", work[0].size()},
                       {"work_per_rev_L", total},
                       {"dominant_order_L", r.left.order},
                       {"dominant_amplitude_L", r.left.amplitude},
                       {"modulation_L", r.left.modulation},
                       {"dominant_order_R", right.order},
                       {"modulation_R", right.modulation}};
  return true;
}

}  // namespace wheelset::paper
