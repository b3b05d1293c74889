#pragma once
// Location of the switching events of a SwitchedSystem (integrate/system.hpp) within an
// accepted Dormand-Prince step.
//
// Why the method keeps its order across a switch (flange contact): during a step the
// system's branch is locked to the region it started in, so every stage sees one smooth
// right-hand side. After a trial step is accepted, the switching functions are checked at
// the step's midpoint and end; if one changed sign, its zero is located on the dense
// output of the locked (smooth) branch, the step is retaken to end exactly there, and the
// region flips. No stage ever straddles the kink.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

// Zero of f on [a, b] with f(a) and f(b) of opposite signs (Illinois variant of the
// false-position method). Returns the end of the final bracket that lies on f(b)'s side.
template <class F>
double bracketed_root(F&& f, double a, double fa, double b, double fb, double tol) {
  int side = 0;
  for (int it = 0; it < 200 && (b - a) > tol; ++it) {
    double c = (fa * b - fb * a) / (fa - fb);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0) == (fb > 0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  return b;
}

inline int sign_of(double g) { return g > 0.0 ? 1 : (g < 0.0 ? -1 : 0); }

// What the event check did to the accepted trial step.
enum class EventOutcome {
  None,     // no switching function changed sign: keep the step
  Retry,    // the motion was already across at the step's start: region flipped, retry
  Retaken,  // the step was retaken to end on the switching surface
};

// The signs of a switched system's switching functions along the motion, and the event
// check of each step. Sys must satisfy SwitchedSystem<Sys, Vec>.
template <class Sys, class Vec>
class EventLocator {
 public:
  static constexpr int n = Sys::n_switching;

  // Region of the initial state (x, t0); a start exactly on a surface takes the side that
  // the motion heads to. Locks the system's branch to it.
  void start(Sys& sys, const Vec& x, double t0, double t1) {
    const auto g0 = sys.switching_functions(x, t0);
    Vec f0;
    sys(x, f0, t0);
    const Vec ahead = x + (1e-6 * std::max(std::abs(t1 - t0), 1e-3)) * f0;
    const auto ga = sys.switching_functions(ahead, t0);
    for (int i = 0; i < n; ++i) {
      signs_[i] = sign_of(g0[i]);
      if (signs_[i] == 0) signs_[i] = sign_of(ga[i]) >= 0 ? 1 : -1;
    }
    sys.set_region(signs_);
  }

  // Checks the trial step (x, t) -> (x1, t + h) of dp for the earliest sign change. On an
  // event the signs flip (the system keeps its old branch until apply()); on Retaken, h is
  // the shortened step, x1/err hold its result and theta its fraction of the old step.
  EventOutcome check(Sys& sys, DormandPrince54<Vec>& dp, const Vec& x, double t, double& h, Vec& x1,
                     Vec& err, double& theta, Statistics& st) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    // the midpoint (to catch a short excursion that enters and leaves within one step)
    // comes from the cubic Hermite interpolant of the end values and slopes, which is
    // cheap and O(h^4) accurate: good enough to detect, the root itself is then located
    // on the full dense output
    double theta_first = 2.0;
    int which = -1;
    bool at_start = false;
    const auto g_begin = sys.switching_functions(x, t);
    const Vec xm = 0.5 * (x + x1) + (0.125 * h) * (dp.derivative_begin() - dp.derivative_end());
    const auto g_mid = sys.switching_functions(xm, t + 0.5 * h);
    const auto g_end = sys.switching_functions(x1, t + h);
    for (int i = 0; i < n; ++i) {
      const int s = signs_[i];
      double lo, hi, glo, ghi;
      if (g_mid[i] * s < 0.0) {
        lo = 0.0; hi = 0.5; glo = g_begin[i]; ghi = g_mid[i];
      } else if (g_end[i] * s < 0.0) {
        lo = 0.5; hi = 1.0; glo = g_mid[i]; ghi = g_end[i];
      } else {
        continue;
      }
      double th;
      if (glo * s < 0.0) {  // already on the other side at the start: grazing contact
        th = 0.0;
      } else {
        auto g_of = [&](double q) {
          Vec xs;
          dp.dense(t + q * h, xs);
          return sys.switching_functions(xs, t + q * h)[i];
        };
        th = bracketed_root(g_of, lo, glo, hi, ghi, 1e-15 + 4.0 * eps * (std::abs(t) / h));
      }
      if (th < theta_first) {
        theta_first = th;
        which = i;
        at_start = (th == 0.0);
      }
    }
    if (which < 0) return EventOutcome::None;
    ++st.events;
    signs_[which] = -signs_[which];
    if (at_start) {
      // flip the region without advancing; the caller retries the step from here
      apply(sys, dp, x, t, st);
      return EventOutcome::Retry;
    }
    h *= theta_first;
    dp.try_step(sys, x, t, h, x1, err);  // same locked branch, now ends on the surface
    st.rhs_evaluations += DormandPrince54<Vec>::stages;
    theta = theta_first;
    return EventOutcome::Retaken;
  }

  // Locks the system to the current region and restarts the stepper's first stage at
  // (x, t): the right-hand side changed branch, so the FSAL stage is stale.
  void apply(Sys& sys, DormandPrince54<Vec>& dp, const Vec& x, double t, Statistics& st) {
    sys.set_region(signs_);
    dp.init(sys, x, t);
    st.rhs_evaluations += 1;
  }

 private:
  std::array<int, n> signs_{};
};

}  // namespace wheelset::integrate
