#pragma once
// The attractor run of a bogie or a car (docs/model.md §29.9): the vehicle's system
// integrated from every wheelset at one lateral state and the frames and the body at rest.
// Each wheelset's part of every accepted step goes to an AttractorObserver of its own (the
// single wheelset's, on that wheelset's Model), so that each wheelset's window, sections,
// safety envelope, early decision and hunting class follow the single wheelset's rules. The
// run ends when every wheelset's observer has finished (its window, or its early decision),
// at the first derailment of any wheelset, or when the stop flag is set.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace wheelset {

struct VehicleAttractorResult {
  std::vector<AttractorResult> wheelset;  // per wheelset, leading first
  // The vehicle as one point of a sweep: derailed, blow_up, stopped and hunting if any
  // wheelset's is; the envelope of the worst wheel (worst_wheel_envelope); t_end and
  // window_recorded the longest; end_state and the sections those of wheelset 1.
  AttractorResult worst;
  // The vehicle's whole state (docs/model.md §29.1 layout) at the end of the run, from which
  // a bifurcation sweep continues at its next speed.
  Eigen::VectorXd end_state;
  // Each frame's and the body's largest |y| [m], |psi|, |phi| [rad] over the accepted steps'
  // end states at t >= settle (the window; the frames and the body have no observer).
  struct BodyPeak {
    std::string body;  // "frame1", "frame2", "body"
    double max_y = 0.0, max_psi = 0.0, max_phi = 0.0;
  };
  std::vector<BodyPeak> bodies;
};

// Every quantity of the envelopes at its largest over the wheelsets; wheel_lift if any
// wheel lifted, at the earliest lift time (docs/model.md §29.5a).
SafetyEnvelope worst_wheel_envelope(const std::vector<SafetyEnvelope>& per_wheelset);

// Runs the vehicle vm (bogie or car) from every wheelset at the lateral state x0 (§1) and
// the frames and the body at rest, at t = 0, on the rigid vertical model.
VehicleAttractorResult run_vehicle_attractor(const VehicleModel& vm, const State& x0, const AttractorOptions& o);

// Runs the vehicle from its whole state x_start (size 18 for a bogie, 42 for a car), as a
// bifurcation sweep continues from the previous speed's end state (§29.13).
VehicleAttractorResult run_vehicle_attractor_from(const VehicleModel& vm, const Eigen::VectorXd& x_start,
                                                  const AttractorOptions& o);

}  // namespace wheelset
