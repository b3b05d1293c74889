#pragma once
// Error-controlled integration with the Dormand-Prince 5(4) pair and dense output; the
// switching events of a SwitchedSystem are located by integrate/event_location.hpp.

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/integrate/event_location.hpp"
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

// e^(-1/5) for the step-size controller, via log2/exp2 (cheaper than pow; the factor is
// a heuristic, and this is still accurate to a few ulp).
inline double inverse_fifth_root(double e) { return std::exp2(-0.2 * std::log2(e)); }

struct NoEvents {};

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

  const bool events = switched && opt.locate_events;
  std::conditional_t<switched, EventLocator<Sys, Vec>, detail::NoEvents> locator;
  if constexpr (switched) {
    if (events) locator.start(sys, x, t0, t1);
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
        double theta = 1.0;
        const EventOutcome ev = locator.check(sys, dp, x, t, h, x1, err, theta, st);
        if (ev == EventOutcome::Retry) continue;
        if (ev == EventOutcome::Retaken) {
          crossed = true;
          last = false;
          factor /= theta;  // resume with the step size the controller chose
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
      if (crossed) locator.apply(sys, dp, x, t, st);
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
