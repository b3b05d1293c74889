#include "wheelset/results/vehicle_tolerance_summary.hpp"

#include <string>

#include "wheelset/results/parameters_json.hpp"

namespace wheelset::results {

nlohmann::ordered_json vehicle_tolerance_document(const Scenario& s, const sweeps::ToleranceOptions& o,
                                                  const std::vector<sweeps::VehicleToleranceResult>& results) {
  nlohmann::ordered_json j;
  j["command"] = "tolerance";
  j["scenario"] = s.source;
  j["name"] = s.name;
  j["vehicle"] = std::string(to_string(s.parameters.vehicle.vehicle));
  j["status"] = "completed";
  j["gpe_max"] = o.gpe_max;
  j["gpe_resolution"] = o.gpe_resolution;
  j["threads"] = o.point.threads;
  nlohmann::ordered_json speeds = nlohmann::ordered_json::array();
  for (const sweeps::VehicleToleranceResult& r : results)
    speeds.push_back({{"speed", r.speed}, {"any_admissible", r.any}, {"e_tol", r.e_tol}, {"next_gpe", r.next_gpe},
                      {"limited_by", std::string(to_string(r.limited_by))}, {"worst_output", r.worst.aligned_output},
                      {"points", r.points}});
  j["speeds"] = speeds;
  j["input"] = parameters_json(s.parameters);
  return j;
}

}  // namespace wheelset::results
