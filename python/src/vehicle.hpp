#pragma once
// wheelset.run, wheelset.stability, wheelset.bifurcation and wheelset.tolerance on a bogie or a car (docs/model.md
// §29): the CLI's files as a FileResult (file_result.hpp).

#include <memory>
#include <vector>

#include "common.hpp"
#include "file_result.hpp"
#include "wheelset/analysis/vehicle_bifurcation_diagram.hpp"
#include "wheelset/config/scenario.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"

namespace wheelset::python {

// `wheelset run` on s's vehicle: timeseries.csv (every body's columns) and summary.json.
std::shared_ptr<FileResult> vehicle_run(const Scenario& s);
// `wheelset stability` on s's vehicle: eigen.csv at `speeds` [m/s] and summary.json with v_cr
// in [v_min, v_max] to tol [m/s].
std::shared_ptr<FileResult> vehicle_stability(const Scenario& s, const std::vector<double>& speeds, double v_min,
                                              double v_max, double tol);
// `wheelset bifurcation` on s's vehicle (docs/model.md §29.13): vehicle_bifurcation.csv and
// summary.json of the request (its stop flag is set here).
std::shared_ptr<FileResult> vehicle_bifurcation(const Scenario& s, VehicleBifurcationRequest r);
// `wheelset tolerance` on s's vehicle (docs/model.md §29.10): the search over every phase of
// every wheel with t's settings (its stop flag is set here); vehicle_tolerance.csv,
// vehicle_tolerance_candidates.csv and summary.json.
std::shared_ptr<FileResult> vehicle_tolerance(const Scenario& s, sweeps::ToleranceOptions t);

}  // namespace wheelset::python
