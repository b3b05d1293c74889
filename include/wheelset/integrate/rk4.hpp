#pragma once
// Classic fourth-order Runge-Kutta, fixed step (the paper's main method).

#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

template <class Vec>
class RungeKutta4 {
 public:
  static constexpr int order = 4;
  static constexpr int stages = 4;

  // Advances x from t to t + h [s] in place.
  template <System<Vec> Sys>
  void do_step(Sys& sys, Vec& x, double t, double h) {
    const double h2 = 0.5 * h;
    sys(x, k1_, t);
    tmp_ = x + h2 * k1_;
    sys(tmp_, k2_, t + h2);
    tmp_ = x + h2 * k2_;
    sys(tmp_, k3_, t + h2);
    tmp_ = x + h * k3_;
    sys(tmp_, k4_, t + h);
    x += (h / 6.0) * (k1_ + 2.0 * (k2_ + k3_) + k4_);
  }

 private:
  Vec k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace wheelset::integrate
