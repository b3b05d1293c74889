#pragma once
// Explicit Euler, fixed step (first order; one of the paper's two methods).

#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

template <class Vec>
class Euler {
 public:
  static constexpr int order = 1;
  static constexpr int stages = 1;

  // Advances x from t to t + h [s] in place.
  template <System<Vec> Sys>
  void do_step(Sys& sys, Vec& x, double t, double h) {
    sys(x, k_, t);
    x += h * k_;
  }

 private:
  Vec k_;
};

}  // namespace wheelset::integrate
