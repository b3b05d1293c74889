#pragma once
// The bifurcation diagram and the nonlinear critical speed of a bogie or a car
// (docs/model.md §29.13): the single wheelset's speed sweep (analysis/bifurcation.hpp) and
// speed ramp (analysis/speed_ramp.hpp), §10.2, on the vehicle's attractor run
// (analysis/vehicle_attractor.hpp). Each speed continues from the whole vehicle's end
// state at the speed before (wheelsets, frames and body), as on a roller rig.

#include <cstddef>
#include <functional>
#include <vector>

#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/model/parameters.hpp"

namespace wheelset {

struct VehicleSweepPoint {
  double speed = 0.0;  // [m/s]
  bool down = false;   // direction of the sweep that produced it
  VehicleAttractorResult run;
};

// The vehicle's start state: every wheelset at the lateral state x0 (§1), frames and body at
// rest in the centre (§29.5a).
Eigen::VectorXd vehicle_start_state(Vehicle vehicle, const State& x0);

// Sweeps the speeds in the given order on the vehicle p.vehicle (bogie or car). The first
// speed starts from vehicle_start_state(x_start); each later one from the previous speed's
// end_state (a derailed or blown-up run: from the start again). With reseed, once every
// wheelset's motion has decayed below |x_start's y| (its envelope and its end state), that
// offset is added to every wheelset's y before the next speed (as the single wheelset's
// up-sweep, §10). A stopped run ends the sweep and is not returned.
std::vector<VehicleSweepPoint> vehicle_speed_sweep(const Parameters& p, const std::vector<double>& speeds, bool down,
                                                   const State& x_start, const AttractorOptions& o,
                                                   const std::function<void(std::size_t)>& progress = {},
                                                   bool reseed = false);

// The vehicle's hunting at one speed persists if any wheelset's limit_amplitude_estimate of
// its window's maxima (§10.2, speed_ramp.hpp) is at least min_amplitude, and (e != 0 on a
// wheel) any wheelset's run is classified as hunting.
// The ramp of ramp_down on the vehicle: from every wheelset at hunting_state(p, o.y0) at
// v_start [m/s], down in coarse steps, then bisection to o.tol, always from the whole
// vehicle's state at the lowest persisting speed. RampPoint::amplitude is the worst wheel's
// max |y|, limit_amplitude the largest over the wheelsets.
RampResult vehicle_ramp_down(const Parameters& p, double v_start, const RampOptions& o);

// p with the GPE of every wheelset removed (the autonomous vehicle of §29.6).
Parameters vehicle_without_eccentricity(Parameters p);
// Whether any wheel of the vehicle carries a GPE.
bool vehicle_has_gpe(const Parameters& p);

}  // namespace wheelset
