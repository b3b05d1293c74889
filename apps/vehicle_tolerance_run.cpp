// `wheelset tolerance` on a bogie or a car (docs/model.md §29.10).
#include "vehicle_tolerance_run.hpp"

#include <cstdio>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/unbalance.hpp"
#include "wheelset/results/vehicle_tolerance_csv.hpp"
#include "wheelset/results/vehicle_tolerance_summary.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"

namespace wheelset::app {

int run_vehicle_tolerance(const Scenario& s, const sweeps::ToleranceOptions& t, const std::string& out, bool quiet) {
  const int n = wheelset_count(s.parameters.vehicle.vehicle);
  const std::vector<sweeps::VehicleToleranceResult> results = sweeps::vehicle_gpe_tolerance(s.parameters, t);
  if (results.size() < t.speeds.size()) {
    std::fprintf(stderr, "wheelset: interrupted; a partial tolerance search answers nothing, so no result file was "
                         "written to %s\n", out.c_str());
    return exit_interrupted;
  }
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);
  results::write_vehicle_tolerance_csv((dir / "vehicle_tolerance.csv").string(), results, n, s.parameters.m_w);
  results::write_vehicle_tolerance_candidates_csv((dir / "vehicle_tolerance_candidates.csv").string(), results, n);
  const nlohmann::ordered_json j = results::vehicle_tolerance_document(s, t, results);
  io::write_file_atomically((dir / "summary.json").string(), j.dump(2) + "\n");
  if (quiet) return exit_ok;
  std::printf("wheelset tolerance: %s, %zu speeds, every phase of %d wheels (%d aligned candidates), e up to %.4g mm, "
              "on %d threads\n", std::string(to_string(s.parameters.vehicle.vehicle)).c_str(), results.size(), 2 * n,
              6 * n, t.gpe_max * 1e3, t.point.threads);
  for (const sweeps::VehicleToleranceResult& r : results) {
    if (!r.any) {
      std::printf("  v = %8.3f m/s: no admissible GPE (%s at e = 0)\n", r.speed, to_string(r.limited_by));
      continue;
    }
    std::printf("  v = %8.3f m/s: e_tol %.4g mm = %.4g g m (worst: %s aligned, %s)\n", r.speed, r.e_tol * 1e3,
                results::unbalance_g_m(r.e_tol, s.parameters.m_w), r.worst.aligned_output.c_str(), to_string(r.limited_by));
  }
  std::printf("  wrote %s/{vehicle_tolerance.csv,vehicle_tolerance_candidates.csv,summary.json}\n", out.c_str());
  return exit_ok;
}

}  // namespace wheelset::app
