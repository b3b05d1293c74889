#pragma once
// Fixed-step driver for any stepper with do_step(sys, x, t, h). Times are computed as
// t0 + i*h (no accumulated round-off), the last step ends exactly on t1.

#include <cmath>

#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

// Observer: bool obs(double t, const Vec& x) called after every step (and once at t0);
// returning false stops the integration with Stop::Observer.
template <class Stepper, class Sys, class Vec, class Observer>
Statistics integrate_fixed(Stepper& stepper, Sys& sys, Vec& x, double t0, double t1, double h,
                           Observer&& obs) {
  Statistics st;
  st.t = t0;
  if (!obs(t0, x)) {
    st.stop = Stop::Observer;
    return st;
  }
  const long n = static_cast<long>(std::ceil((t1 - t0) / h - 1e-9));
  for (long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    const double t_next = (i + 1 == n) ? t1 : t0 + static_cast<double>(i + 1) * h;
    stepper.do_step(sys, x, t, t_next - t);
    st.rhs_evaluations += Stepper::stages;
    ++st.accepted;
    st.t = t_next;
    if (!x.allFinite()) {
      st.stop = Stop::NonFinite;
      return st;
    }
    if (!obs(t_next, x)) {
      st.stop = Stop::Observer;
      return st;
    }
  }
  return st;
}

}  // namespace wheelset::integrate
