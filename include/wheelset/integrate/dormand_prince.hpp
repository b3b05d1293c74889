#pragma once
// Embedded Dormand-Prince 5(4) Runge-Kutta pair (Dormand & Prince 1980; coefficients as
// in Hairer, Norsett & Wanner, Solving ODE I, section II.5) with its FSAL property and the
// fourth-order continuous extension (dense output) of Hairer's DOPRI5. The stepper only
// takes trial steps; error control and event location live in adaptive.hpp.

#include <cmath>

#include "wheelset/integrate/system.hpp"

namespace wheelset::integrate {

// The stages k2..k7 of one trial step, its 5th-order solution x1 and the difference err to
// the embedded 4th-order solution.
template <class Vec>
struct DormandPrinceTrial {
  Vec k2, k3, k4, k5, k6, k7, x1, err;
};

// The trial step from (x0, t0) with step h and first stage k1 = sys(x0, t0), generic over the
// state Vec and its time Real: with Vec an Eigen vector and Real double it is
// DormandPrince54::try_step, with both the SIMD lanes' types several runs' steps at once
// (lanes/lane_step.cpp), with the same operations in the same order.
//
// The stages are locals, returned together at the end: with sys inlined they stay in
// registers, whereas a member written by one stage and read by the next goes through memory,
// and every stage then waits for the store to be forwarded to the load (docs/performance.md).
// Each stage adds its newest slope last, (x0 + h sum_{j < i-1} a_ij k_j) + (h a_i,i-1) k_i-1:
// the rest is ready while the previous stage still runs, so the stage waits for one multiply
// and one add.
template <class Vec, class Real, class Sys>
[[gnu::always_inline]] inline DormandPrinceTrial<Vec> dormand_prince_trial(Sys& sys, const Vec& x0, Real t0, Real h,
                                                                           const Vec& k1) {
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  Vec k2, k3, k4, k5, k6, k7, tmp;
  tmp = x0 + h * a21 * k1;
  sys(tmp, k2, t0 + c2 * h);
  tmp = (x0 + h * (a31 * k1)) + (h * a32) * k2;
  sys(tmp, k3, t0 + c3 * h);
  tmp = (x0 + h * (a41 * k1 + a42 * k2)) + (h * a43) * k3;
  sys(tmp, k4, t0 + c4 * h);
  tmp = (x0 + h * (a51 * k1 + a52 * k2 + a53 * k3)) + (h * a54) * k4;
  sys(tmp, k5, t0 + c5 * h);
  tmp = (x0 + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4)) + (h * a65) * k5;
  sys(tmp, k6, t0 + h);
  const Vec x5 = (x0 + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5)) + (h * b6) * k6;
  sys(x5, k7, t0 + h);
  const Vec err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6) + (h * e7) * k7;
  return {k2, k3, k4, k5, k6, k7, x5, err};
}

template <class Vec>
class DormandPrince54 {
 public:
  static constexpr int order = 5;
  static constexpr int error_order = 4;
  static constexpr int stages = 6;  // new evaluations per step (FSAL)

  // Evaluates the first stage at (x, t); needed at the start and after the right-hand
  // side changed (a switching event).
  template <System<Vec> Sys>
  void init(Sys& sys, const Vec& x, double t) {
    sys(x, k1_, t);
  }

  // Trial step from (x0, t0) with step h: writes the 5th-order solution to x1 and the
  // difference to the embedded 4th-order solution to err. Uses k1 from init()/accept().
  template <System<Vec> Sys>
  void try_step(Sys& sys, const Vec& x0, double t0, double h, Vec& x1, Vec& err) {
    const DormandPrinceTrial<Vec> r = dormand_prince_trial(sys, x0, t0, h, k1_);
    x1 = r.x1;
    err = r.err;
    k2_ = r.k2;
    k3_ = r.k3;
    k4_ = r.k4;
    k5_ = r.k5;
    k6_ = r.k6;
    k7_ = r.k7;
    loaded_trial(x0, t0, h, x1);
  }

  // A trial step computed outside with try_step's arithmetic (several runs in SIMD lanes,
  // lanes/attractor_lanes.hpp): its stages k2..k7 are written to stage(2)..stage(7),
  // then loaded_trial(x0, t0, h, x1) records the step as try_step does.
  Vec& stage(int i) noexcept {
    Vec* const k[] = {&k1_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_};
    return *k[i];
  }
  void loaded_trial(const Vec& x0, double t0, double h, const Vec& x1) {
    x0_ = x0;
    x1_ = x1;
    t0_ = t0;
    h_ = h;
    dense_ready_ = false;
    accepted_ = false;
  }

  // Makes the dense output of the last trial/accepted step available. Called on demand
  // (event location, dense()), so a run that never samples between steps pays nothing.
  void prepare_dense() const {
    if (dense_ready_) return;
    const Vec& k1 = accepted_ ? k1_prev_ : k1_;
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    r1_ = x0_;
    r2_ = x1_ - x0_;
    r3_ = h_ * k1 - r2_;
    r4_ = r2_ - h_ * k7_ - r3_;
    r5_ = h_ * (d1 * k1 + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    dense_ready_ = true;
  }

  // Accepts the last trial step: keeps what its dense output needs and reuses its last
  // stage as the first stage of the next step (FSAL).
  void accept() {
    if (!dense_ready_) k1_prev_ = k1_;
    accepted_ = true;
    k1_ = k7_;
  }

  // State at time t within the last trial/accepted step.
  void dense(double t, Vec& out) const {
    prepare_dense();
    const double s = (t - t0_) / h_;
    const double s1 = 1.0 - s;
    out = r1_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
  }

  double t_begin() const noexcept { return t0_; }
  double t_end() const noexcept { return t0_ + h_; }
  double step_size() const noexcept { return h_; }
  const Vec& state_begin() const noexcept { return x0_; }
  const Vec& state_end() const noexcept { return x1_; }
  // Slopes at the start and end of the last trial step (before accept()).
  const Vec& derivative_begin() const noexcept { return k1_; }
  const Vec& derivative_end() const noexcept { return k7_; }

 private:
  Vec k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  Vec k1_prev_;  // first stage of the accepted step (k1_ already holds the next one)
  Vec x0_, x1_;
  mutable Vec r1_, r2_, r3_, r4_, r5_;
  double t0_ = 0.0, h_ = 0.0;
  mutable bool dense_ready_ = false;
  bool accepted_ = false;
};

}  // namespace wheelset::integrate
