#pragma once
// Numerical continuation of the hunting limit cycle of the autonomous (e = 0) wheelset
// (docs/model.md §10): from the Hopf point at v_cr through the fold, where the branch turns
// back in speed; the fold is the nonlinear critical speed v_lim.
//
// Unknowns u = (x0 (6), T, v): the state on the Poincare plane ydot = 0 (y > 0, the maximum
// of y), the period [s] and the speed [m/s]. Equations: the periodicity x(T; x0, v) - x0 = 0
// (6), the phase condition ydot(0) = 0, and the pseudo-arclength condition
// <u - u_k, t_k> = ds in scaled coordinates. Newton's Jacobian comes from the variational
// equations (Phi, dx/dv) and the vector field (d/dT). The branch starts from the Hopf
// eigenvector at a small amplitude; Floquet multipliers along it give its stability and the
// fold, period-doubling and torus points.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "wheelset/analysis/floquet.hpp"
#include "wheelset/analysis/hopf_criticality.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/variational.hpp"

namespace wheelset {

struct ContinuationOptions {
  IntegratorSettings flow = flow_settings;
  double amplitude0 = 0.05e-3;  // y amplitude of the first cycle [m]
  double ds = 0.05;             // first arclength step, scaled units (docs/stability.md)
  double ds_min = 1e-4, ds_max = 0.25;
  int max_points = 400;
  double v_min = 0.5;           // stop below this speed [m/s]
  double v_max = 2000.0;        // stop above this speed [m/s]
  double max_amplitude = 0.025; // stop beyond this y amplitude [m]
  int points_past_fold = 6;     // points computed after the first fold, then stop
  int newton_max = 12;
  double newton_tol = 1e-10;    // scaled residual (|.|_inf)
  // When *stop becomes true the branch ends before its next point (message "stopped").
  const std::atomic<bool>* stop = nullptr;
  // The Newton iterations' flow maps (null: flow_with_sensitivity on this thread); the branch
  // is the same from any source (analysis/variational.hpp).
  FlowSource* flows = nullptr;
  double v_scale = 10.0;        // speed scale of the arclength [m/s]
  double max_turn = 0.1;        // largest angle between consecutive secants [rad]; else ds is halved
};

struct BranchPoint {
  double speed = 0.0;       // [m/s]
  double period = 0.0;      // [s]
  double amplitude = 0.0;   // y at the section point = max y along the cycle [m]
  double arclength = 0.0;   // scaled arclength from the first point [-]
  State x0 = State::Zero(); // section state
  FloquetMultipliers floquet;
  bool stable = false;
  CycleBifurcation bifurcation = CycleBifurcation::none;  // between the previous point and this one
  int newton_iterations = 0;
};

struct BranchEvent {
  CycleBifurcation type = CycleBifurcation::fold;
  int index = 0;      // branch point after which it was detected
  double speed = 0.0; // estimate [m/s] (folds: vertex of a parabola through three points)
  double amplitude = 0.0;  // [m]
};

struct ContinuationResult {
  bool ok = false;
  std::string message;          // why the continuation stopped
  double v_hopf = 0.0, f_hopf = 0.0;   // [m/s], [Hz]
  // subcritical: the branch starts towards lower speeds
  HopfCriticality criticality = HopfCriticality::undetermined;
  std::vector<BranchPoint> branch;
  std::vector<BranchEvent> events;
  bool fold_found = false;
  double v_fold = 0.0;          // first fold (speed minimum) [m/s]
  double fold_amplitude = 0.0;  // [m]
  double v_lim = 0.0;           // lowest speed on the branch (fold, or v_hopf if supercritical) [m/s]
};

// Continues the cycle born at the Hopf point `hopf` (from linear_critical_speed) for the
// parameters p with the eccentricities removed. `progress` (may be empty) gets the number of
// points so far.
ContinuationResult continue_hunting_cycle(const Parameters& p, const LinearCriticalSpeed& hopf,
                                          const ContinuationOptions& o,
                                          const std::function<void(int)>& progress = {});

}  // namespace wheelset
