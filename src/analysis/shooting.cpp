#include "wheelset/analysis/shooting.hpp"

#include <cmath>

#include <Eigen/LU>

namespace wheelset {

PeriodicResponse forced_periodic_response(const Model& m, const State& guess, const ShootingOptions& o,
                                          bool settle) {
  PeriodicResponse r;
  r.period = rotation_period(m);
  State x0 = guess;
  if (settle && o.settle_time > 0.0) {
    // whole periods, so that the final state is again at phase t = 0 mod T
    const double n = std::ceil(o.settle_time / r.period);
    if (!flow(m, x0, 0.0, n * r.period, o.flow)) x0 = guess;
  }
  for (int it = 0; it <= o.max_iterations; ++it) {
    const FlowSensitivity fs = flow_with_sensitivity(m, x0, 0.0, r.period, o.flow, false);
    r.iterations = it;
    if (!fs.ok) return r;
    const State res = fs.x - x0;
    r.residual = res.cwiseAbs().maxCoeff();
    r.monodromy = fs.Phi;
    r.x0 = x0;
    r.flange_events = fs.stats.events;
    if (r.residual <= o.tol_abs + o.tol_rel * x0.cwiseAbs().maxCoeff()) {
      r.converged = true;
      break;
    }
    if (it == o.max_iterations) break;
    const State dx = (fs.Phi - StateMatrix::Identity()).fullPivLu().solve(-res);
    if (!dx.allFinite()) return r;
    x0 += dx;
  }
  r.floquet = floquet_multipliers(r.monodromy);
  return r;
}

ForcedCriticalSpeed forced_critical_speed(const Parameters& p, double v_lo, double v_hi, int n_scan, double tol,
                                          const ShootingOptions& o) {
  ForcedCriticalSpeed out;
  n_scan = std::max(n_scan, 2);
  State guess = State::Zero();
  bool have_guess = false;
  ForcedScanPoint last_stable;
  bool have_stable = false;
  auto solve_at = [&](double v, const State& g, bool settle) {
    const Model m = make_model(p, v);
    PeriodicResponse pr = forced_periodic_response(m, g, o, settle);
    if (!pr.converged && !settle) pr = forced_periodic_response(m, State::Zero(), o, true);
    ForcedScanPoint sp;
    sp.speed = v;
    sp.converged = pr.converged;
    sp.max_modulus = pr.floquet.max_modulus;
    sp.orbit = pr;
    return sp;
  };
  for (int i = 0; i < n_scan; ++i) {
    const double v = v_lo + (v_hi - v_lo) * i / (n_scan - 1);
    const ForcedScanPoint sp = solve_at(v, guess, !have_guess);
    out.scan.push_back(sp);
    if (!sp.converged) {
      have_guess = false;
      continue;
    }
    guess = sp.orbit.x0;
    have_guess = true;
    if (sp.max_modulus < 1.0) {
      last_stable = sp;
      have_stable = true;
      continue;
    }
    if (!have_stable) {
      if (i == 0) out.unstable_at_v_lo = true;
      return out;
    }
    // bisection between the last stable and this unstable orbit
    double a = last_stable.speed, b = v;
    State ga = last_stable.orbit.x0;
    ForcedScanPoint sa = last_stable;
    while (b - a > tol) {
      const double c = 0.5 * (a + b);
      const ForcedScanPoint sc = solve_at(c, ga, false);
      if (sc.converged && sc.max_modulus < 1.0) {
        a = c;
        ga = sc.orbit.x0;
        sa = sc;
      } else {
        b = c;
      }
    }
    out.found = true;
    out.v_cr = 0.5 * (a + b);
    out.at_v_cr = sa.orbit;
    return out;
  }
  return out;
}

}  // namespace wheelset
