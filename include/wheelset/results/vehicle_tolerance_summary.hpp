#pragma once
// summary.json of `wheelset tolerance` on a bogie or a car (docs/model.md §29.10): the
// search's settings, each speed's e_tol with its binding candidate and criterion, and the
// scenario's parameters. The CLI and Python write this one document.

#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/config/scenario.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"

namespace wheelset::results {

nlohmann::ordered_json vehicle_tolerance_document(const Scenario& s, const sweeps::ToleranceOptions& o,
                                                  const std::vector<sweeps::VehicleToleranceResult>& results);

}  // namespace wheelset::results
