#pragma once
// The one entry point that runs a system with the method of an IntegratorSettings:
// Euler or RK4 with the fixed step dt, or Dormand-Prince 5(4) with error control, dense
// output and event location (docs/integrators.md). Every analysis integrates through it.
//
// The observer is called after every step with a view of that step:
//   bool obs(const Step& step)
// with step.t_begin(), t_end(), step_size() [s], state_begin(), state_end() and
// dense(t, out). For dopri5 the view is the stepper itself (dense output of order 4); for
// the fixed-step methods it is a FixedStep, whose dense() interpolates linearly between
// the step ends. has_dense_output<Step> tells them apart. Returning false stops the run
// with Stop::Observer.

#include <type_traits>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/euler.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/integrate/settings.hpp"

namespace wheelset::integrate {

// The adaptive driver's controls from the settings (the only conversion of them).
inline AdaptiveOptions adaptive_options(const IntegratorSettings& s) noexcept {
  AdaptiveOptions a;
  a.rtol = s.rtol;
  a.atol = s.atol;
  a.h_max = s.max_step;
  a.adaptive = s.adaptive;
  a.locate_events = s.locate_events;
  a.h_initial = (s.dt_given || !s.adaptive) ? s.dt : 0.0;
  return a;
}

// One step of a fixed-step method, as seen by an observer.
template <class Vec>
class FixedStep {
 public:
  FixedStep(double t0, double t1, const Vec& x0, const Vec& x1) noexcept : t0_(t0), t1_(t1), x0_(x0), x1_(x1) {}
  double t_begin() const noexcept { return t0_; }
  double t_end() const noexcept { return t1_; }
  double step_size() const noexcept { return t1_ - t0_; }
  const Vec& state_begin() const noexcept { return x0_; }
  const Vec& state_end() const noexcept { return x1_; }
  // First-order interpolant: a fixed-step method has no dense output of its own order.
  void dense(double t, Vec& out) const {
    const double s = (t - t0_) / (t1_ - t0_);
    out = x0_ + s * (x1_ - x0_);
  }

 private:
  double t0_, t1_;
  const Vec& x0_;
  const Vec& x1_;
};

template <class Step>
struct is_fixed_step : std::false_type {};
template <class Vec>
struct is_fixed_step<FixedStep<Vec>> : std::true_type {};
// true for a step view with a dense output of the method's order (dopri5)
template <class Step>
inline constexpr bool has_dense_output = !is_fixed_step<std::remove_cvref_t<Step>>::value;

namespace detail {

template <class Stepper, class Sys, class Vec, class Observer>
Statistics run_fixed_steps(Sys& sys, Vec& x, double t0, double t1, double h, Observer& obs) {
  Stepper stepper;
  Vec x_prev = x;
  double t_prev = t0;
  bool first = true;
  return integrate_fixed(stepper, sys, x, t0, t1, h, [&](double t, const Vec& xs) {
    if (first) {  // the driver's call at t0 is no step
      first = false;
      return true;
    }
    const bool go_on = obs(FixedStep<Vec>(t_prev, t, x_prev, xs));
    t_prev = t;
    x_prev = xs;
    return go_on;
  });
}

}  // namespace detail

// Integrates x from t0 to t1 [s] with s.method; x holds the final state.
template <class Sys, class Vec, class Observer>
Statistics integrate_with(const IntegratorSettings& s, Sys& sys, Vec& x, double t0, double t1, Observer&& obs) {
  switch (s.method) {
    case Method::Euler: return detail::run_fixed_steps<Euler<Vec>>(sys, x, t0, t1, s.dt, obs);
    case Method::RK4: return detail::run_fixed_steps<RungeKutta4<Vec>>(sys, x, t0, t1, s.dt, obs);
    case Method::DormandPrince: break;
  }
  DormandPrince54<Vec> dp;
  return integrate_adaptive(dp, sys, x, t0, t1, adaptive_options(s), obs);
}

// Without an observer.
template <class Sys, class Vec>
Statistics integrate_with(const IntegratorSettings& s, Sys& sys, Vec& x, double t0, double t1) {
  return integrate_with(s, sys, x, t0, t1, [](const auto&) { return true; });
}

}  // namespace wheelset::integrate
