#pragma once
// `wheelset bifurcation` on a bogie or a car (docs/model.md §29.13): the speed sweeps up and
// down on the whole vehicle, the linear v_cr (§29.6) and, without GPE, the nonlinear
// critical speed by the speed ramp; vehicle_bifurcation.csv and summary.json.

#include <string>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/config/scenario.hpp"

namespace wheelset::app {

struct VehicleBifurcationRequest {
  std::vector<double> speeds;     // [m/s], ascending
  std::string direction = "both";  // up, down or both
  AttractorOptions attractor;     // settle and window per speed
  double y0 = -1.0;               // hunting start offset [m] (-1: delta)
  bool ramp = true;               // the nonlinear critical speed (no GPE only)
};

// Runs the request on s's vehicle and writes its files to out; returns the exit code.
int run_vehicle_bifurcation(const Scenario& s, const VehicleBifurcationRequest& r, const std::string& out, bool quiet);

}  // namespace wheelset::app
