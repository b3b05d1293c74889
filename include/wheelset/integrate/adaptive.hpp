#pragma once
// Error-controlled integration with the Dormand-Prince 5(4) pair, dense output, and
// location of switching events of a SwitchedSystem.
//
// Event handling (why the method keeps its order across flange contact): during a step
// the system's branch is locked to the region it started in, so every stage sees one
// smooth right-hand side. After a trial step is accepted, the switching functions are
// checked at the step's midpoint and end; if one changed sign, its zero is located on
// the dense output of the locked (smooth) branch, the step is retaken to end exactly
// there, and the region flips. No stage ever straddles the kink.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

struct AdaptiveOptions {
  double rtol = 1e-9;          // relative tolerance [-]
  double atol = 1e-12;         // absolute tolerance, in the units of each state component
  double h_initial = 0.0;      // first step [s]; 0 chooses one automatically
  double h_max = std::numeric_limits<double>::infinity();  // largest step [s]
  bool adaptive = true;        // false: constant step h_initial (convergence studies)
  bool locate_events = true;   // locate switching events of a SwitchedSystem
  long max_steps = 2'000'000'000L;
  double safety = 0.9;         // step-size controller safety factor
  double fac_min = 0.2;        // smallest step shrink factor
  double fac_max = 5.0;        // largest step growth factor
};

namespace detail {

template <class Vec>
double error_norm(const Vec& err, const Vec& x0, const Vec& x1, double rtol, double atol) {
  const Vec scale = (atol + rtol * x0.cwiseAbs().cwiseMax(x1.cwiseAbs()).array()).matrix();
  return std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / static_cast<double>(err.size()));
}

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

template <class Sys, class Vec>
constexpr int switching_count() {
  if constexpr (SwitchedSystem<Sys, Vec>) return Sys::n_switching;
  else return 1;
}

// e^(-1/5) for the step-size controller, via log2/exp2 (cheaper than pow; the factor is
// a heuristic, and this is still accurate to a few ulp).
inline double inverse_fifth_root(double e) { return std::exp2(-0.2 * std::log2(e)); }

inline int sign_of(double g) { return g > 0.0 ? 1 : (g < 0.0 ? -1 : 0); }

}  // namespace detail

// Integrates x from t0 to t1 [s]. After every accepted step the observer is called as
// bool obs(const DormandPrince54<Vec>& step): the step's begin/end states and its dense
// output are available through `step`; returning false stops with Stop::Observer.
template <class Vec, class Sys, class Observer>
Statistics integrate_adaptive(DormandPrince54<Vec>& dp, Sys& sys, Vec& x, double t0, double t1,
                              const AdaptiveOptions& opt, Observer&& obs) {
  constexpr bool switched = SwitchedSystem<Sys, Vec>;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Statistics st;
  st.t = t0;
  double t = t0;

  std::array<int, detail::switching_count<Sys, Vec>()> signs{};
  const bool events = switched && opt.locate_events;
  if constexpr (switched) {
    if (events) {
      // Region of the initial state; a start exactly on a surface takes the side that
      // the motion heads to.
      const auto g0 = sys.switching_functions(x, t);
      Vec f0;
      sys(x, f0, t);
      const Vec ahead = x + (1e-6 * std::max(std::abs(t1 - t0), 1e-3)) * f0;
      const auto ga = sys.switching_functions(ahead, t);
      for (int i = 0; i < Sys::n_switching; ++i) {
        signs[i] = detail::sign_of(g0[i]);
        if (signs[i] == 0) signs[i] = detail::sign_of(ga[i]) >= 0 ? 1 : -1;
      }
      sys.set_region(signs);
    }
  }
  dp.init(sys, x, t);
  st.rhs_evaluations += 1;

  // First step (Hairer, Norsett & Wanner, section II.4, algorithm for the starting step).
  double h = opt.h_initial;
  if (!(h > 0.0)) {
    const Vec& f0 = dp.derivative_begin();
    const Vec sc = (opt.atol + opt.rtol * x.cwiseAbs().array()).matrix();
    const double d0 = x.cwiseQuotient(sc).norm() / std::sqrt(double(x.size()));
    const double d1 = f0.cwiseQuotient(sc).norm() / std::sqrt(double(x.size()));
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, opt.h_max);
    const Vec x_try = x + h0 * f0;
    Vec f1;
    sys(x_try, f1, t + h0);
    st.rhs_evaluations += 1;
    const double d2 = (f1 - f0).cwiseQuotient(sc).norm() / std::sqrt(double(x.size())) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.2);
    h = std::min({100.0 * h0, h1, opt.h_max});
  }

  Vec x1, err;
  double fac_max = opt.fac_max;
  while (t < t1) {
    if (st.accepted + st.rejected >= opt.max_steps) {
      st.stop = Stop::MaxSteps;
      break;
    }
    bool last = false;
    if (t + h >= t1 || t1 - (t + h) <= 1e-12 * h) {
      h = t1 - t;
      last = true;
    }
    if (h <= 16.0 * eps * std::max(std::abs(t), 1.0)) {
      st.stop = Stop::StepUnderflow;
      break;
    }
    dp.try_step(sys, x, t, h, x1, err);
    st.rhs_evaluations += DormandPrince54<Vec>::stages;
    double factor = 1.0;
    if (opt.adaptive) {
      const double e = detail::error_norm(err, x, x1, opt.rtol, opt.atol);
      if (!(e <= 1.0)) {  // also catches NaN
        ++st.rejected;
        factor = std::isfinite(e) ? std::max(opt.fac_min, opt.safety * detail::inverse_fifth_root(e)) : opt.fac_min;
        h *= factor;
        fac_max = 1.0;  // no growth right after a rejection
        continue;
      }
      factor = e == 0.0 ? fac_max : std::clamp(opt.safety * detail::inverse_fifth_root(e), opt.fac_min, fac_max);
      fac_max = opt.fac_max;
    } else if (!x1.allFinite()) {
      st.stop = Stop::NonFinite;
      break;
    }

    bool crossed = false;
    if constexpr (switched) {
      if (events) {
        // earliest sign change of any switching function within the step; the midpoint
        // (to catch a short excursion that enters and leaves within one step) comes from
        // the cubic Hermite interpolant of the end values and slopes, which is cheap and
        // O(h^4) accurate: good enough to detect, the root itself is then located on the
        // full dense output
        double theta_first = 2.0;
        int which = -1;
        bool at_start = false;
        const auto g_begin = sys.switching_functions(x, t);
        const Vec xm = 0.5 * (x + x1) + (0.125 * h) * (dp.derivative_begin() - dp.derivative_end());
        const auto g_mid = sys.switching_functions(xm, t + 0.5 * h);
        const auto g_end = sys.switching_functions(x1, t + h);
        for (int i = 0; i < Sys::n_switching; ++i) {
          const int s = signs[i];
          double lo, hi, glo, ghi;
          if (g_mid[i] * s < 0.0) {
            lo = 0.0; hi = 0.5; glo = g_begin[i]; ghi = g_mid[i];
          } else if (g_end[i] * s < 0.0) {
            lo = 0.5; hi = 1.0; glo = g_mid[i]; ghi = g_end[i];
          } else {
            continue;
          }
          double theta;
          if (glo * s < 0.0) {  // already on the other side at the start: grazing contact
            theta = 0.0;
          } else {
            auto g_of = [&](double th) {
              Vec xs;
              dp.dense(t + th * h, xs);
              return sys.switching_functions(xs, t + th * h)[i];
            };
            theta = detail::bracketed_root(g_of, lo, glo, hi, ghi, 1e-15 + 4.0 * eps * (std::abs(t) / h));
          }
          if (theta < theta_first) {
            theta_first = theta;
            which = i;
            at_start = (theta == 0.0);
          }
        }
        if (which >= 0) {
          crossed = true;
          ++st.events;
          signs[which] = -signs[which];
          if (at_start) {
            // flip the region without advancing, then retry the step from here
            sys.set_region(signs);
            dp.init(sys, x, t);
            st.rhs_evaluations += 1;
            continue;
          }
          h *= theta_first;
          dp.try_step(sys, x, t, h, x1, err);  // same locked branch, now ends on the surface
          st.rhs_evaluations += DormandPrince54<Vec>::stages;
          last = false;
          factor /= theta_first;  // resume with the step size the controller chose
        }
      }
    }

    dp.accept();
    ++st.accepted;
    x = x1;
    t = last ? t1 : t + h;
    st.t = t;
    if (!x.allFinite()) {
      st.stop = Stop::NonFinite;
      break;
    }
    const bool go_on = obs(dp);
    if constexpr (switched) {
      if (crossed) {
        sys.set_region(signs);
        dp.init(sys, x, t);  // the right-hand side changed branch: FSAL stage is stale
        st.rhs_evaluations += 1;
      }
    }
    if (!go_on) {
      st.stop = Stop::Observer;
      break;
    }
    if (opt.adaptive) {
      h = std::min(h * factor, opt.h_max);
    } else {
      h = opt.h_initial;
    }
  }
  return st;
}

}  // namespace wheelset::integrate
