// `wheelset wear` on a bogie or a car (docs/model.md §29.14).
#include "vehicle_wear_run.hpp"

#include <cstdio>

#include "commands.hpp"
#include "interrupt.hpp"
#include "wheelset/study/vehicle_wear_run.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::app {

namespace {

// The exit code and the report of a run that ended or stopped.
int report(const Scenario& s, const study::VehicleWearRun& r, const std::string& out, bool quiet) {
  const wear::VehicleWearState& st = r.state;
  if (r.interrupted) {
    std::fprintf(stderr, "wheelset: interrupted after wear step %ld (%.6g km); continue with: wheelset wear --resume %s\n",
                 st.step, st.distance / 1000.0, out.c_str());
    return exit_interrupted;
  }
  if (!quiet) {
    std::printf("wheelset wear: %s, %s\n", s.name.c_str(), std::string(to_string(s.parameters.vehicle.vehicle)).c_str());
    std::printf("  status        %s, %.6g km in %ld wear steps\n", std::string(wear::to_string(st.status)).c_str(),
                st.distance / 1000.0, st.step);
    std::printf("  end           %s: %s", wear::to_string(st.end), wear::describe(st.end));
    if (st.limit_wheelset > 0) std::printf(" (wheelset %d)", st.limit_wheelset);
    std::printf("\n");
    for (std::size_t i = 0; i < st.radius.size(); ++i)
      for (int j = 0; j < 2; ++j) {
        const wear::ProfileStats a = wear::analyse_profile(st.radius[i][std::size_t(j)]);
        std::printf("  wheelset%zu.%s  worn %.4g g, mean radius %.7g m, OOR %.4g um\n", i + 1, j == 0 ? "L" : "R",
                    st.worn_mass[i][std::size_t(j)] * 1e3, a.mean, a.oor_pp * 1e6);
      }
    std::printf("  wrote         %s/{vehicle_wear_history.csv, vehicle_profiles.csv, vehicle_frictional_work.csv, summary.json}\n",
                out.c_str());
  }
  return exit_ok;  // a failed simulation is the run's end (summary.json's status and end), as for one wheelset
}

}  // namespace

int run_vehicle_wear(const Scenario& s, const std::string& scenario_text, const std::string& out, bool quiet) {
  return report(s, study::run_vehicle_wear_into(out, s, scenario_text, [] { return !interrupted(); }), out, quiet);
}

int resume_vehicle_wear(const std::string& dir, bool quiet) {
  Scenario s;
  const study::VehicleWearRun r = study::resume_vehicle_wear(dir, s, [] { return !interrupted(); });
  return report(s, r, dir, quiet);
}

}  // namespace wheelset::app
