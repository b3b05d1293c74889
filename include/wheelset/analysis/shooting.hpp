#pragma once
// Periodic forced response of the eccentric wheelset (e != 0, docs/model.md §10) by
// single shooting: Newton's method on the stroboscopic map over one rotation period
// T = 2 pi/Omega, P(x0) = x(T; x0, t0 = 0), with the Jacobian dP/dx0 from the variational
// equations; the converged Jacobian is the monodromy matrix, whose eigenvalues are the
// Floquet multipliers. v_cr(e) is the lowest speed at which one leaves the unit circle.

#include <vector>

#include "wheelset/analysis/floquet.hpp"
#include "wheelset/analysis/variational.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

struct ShootingOptions {
  IntegratorSettings flow = flow_settings;
  int max_iterations = 25;
  double tol_abs = 1e-13;     // converged when |P(x0) - x0|_inf <= tol_abs + tol_rel |x0|_inf [SI]
  double tol_rel = 1e-9;
  double settle_time = 1.0;   // transient from the guess before the first Newton step [s]
};

struct PeriodicResponse {
  bool converged = false;
  State x0 = State::Zero();        // state at t = 0 (mod T) on the orbit
  double period = 0.0;             // T [s]
  StateMatrix monodromy = StateMatrix::Identity();
  FloquetMultipliers floquet;
  int iterations = 0;
  double residual = 0.0;           // |P(x0) - x0|_inf at the end [SI]
  long flange_events = 0;          // flange switches along one period
};

// Forced periodic response at the model's speed, starting Newton from `guess` (after a
// transient of o.settle_time if settle is true).
PeriodicResponse forced_periodic_response(const Model& m, const State& guess, const ShootingOptions& o,
                                          bool settle = true);

struct ForcedScanPoint {
  double speed = 0.0;              // [m/s]
  bool converged = false;
  double max_modulus = 0.0;        // largest |multiplier| [-]
  PeriodicResponse orbit;
};

struct ForcedCriticalSpeed {
  bool found = false;
  bool unstable_at_v_lo = false;
  double v_cr = 0.0;               // [m/s]
  PeriodicResponse at_v_cr;        // orbit just below v_cr (last stable)
  std::vector<ForcedScanPoint> scan;
};

// v_cr(e): scan n_scan speeds on [v_lo, v_hi] following the forced orbit, then bisect to
// tol [m/s] on max |multiplier| = 1.
ForcedCriticalSpeed forced_critical_speed(const Parameters& p, double v_lo, double v_hi, int n_scan,
                                          double tol, const ShootingOptions& o);

}  // namespace wheelset
