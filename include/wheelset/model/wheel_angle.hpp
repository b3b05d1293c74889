#pragma once
// sin and cos of a wheel angle theta = Omega * t + phase [rad], cheaply and reproducibly.
//
// theta is split as theta = a_k + d with a_k = k * (2*pi/16) on a fixed grid and
// |d| <= pi/16; sin/cos(a_k) come from the library once per grid cell (cached), and
// sin/cos(d) from Taylor polynomials that are exact to round-off for |d| < 0.2.
// The result depends only on t, never on the order of calls, so runs stay bitwise
// reproducible (resume, thread counts); it differs from std::sin(Omega*t) by a few ulp.

#include <cmath>
#include <limits>
#include <numbers>

#include "wheelset/model/number.hpp"

namespace wheelset {

class WheelAngle {
 public:
  static constexpr double cell = 2.0 * std::numbers::pi / 16.0;      // grid spacing [rad]
  static constexpr double inv_cell = 16.0 / (2.0 * std::numbers::pi);  // [1/rad]

  explicit WheelAngle(double Omega = 0.0, double phase = 0.0) noexcept : Omega_(Omega), phase_(phase) {}

  // The grid point a = k cell of index k and its sin/cos from the library (also the SIMD
  // lanes' cache, lanes/lane_step.cpp, so both take them from one place). The grid
  // points first_tabulated <= k < first_tabulated + tabulated_points come from a table of
  // the same library values, computed once per process: a fast run crosses several cells
  // per step (at 240 m/s about 3), and the library's sin/cos per cell cost more than the
  // polynomials (src/model/wheel_angle.cpp).
  static void grid_point(double k, double& a, double& sin_a, double& cos_a) noexcept;
  static constexpr long first_tabulated = -64;
  static constexpr long tabulated_points = 16448;  // up to theta = 16383 cell = 6433 rad

  // Always inlined: the right-hand side calls it once per stage, and out of line (where the
  // compiler left it once the polynomials below became templates) s and c go through memory
  // on the way from the stage's time to the normal loads, and its two branches share one
  // predictor entry for all seven stages instead of one each.
  [[gnu::always_inline]] void sincos(double t, double& s, double& c) noexcept {
    // the last two stages of a Dormand-Prince step (and the next step's first, FSAL) are
    // at one time: the same t gives the same values, so they are reused
    if (t == t_) {
      s = s_;
      c = c_;
      return;
    }
    const double theta = Omega_ * t + phase_;
    const double kf = nearest_grid_index(theta);
    if (kf != k_) {
      k_ = kf;
      grid_point(kf, a_, sa_, ca_);
    }
    sincos_near(theta - a_, sa_, ca_, s, c);  // theta - a_ exact (Sterbenz) for |theta| >= cell/2
    t_ = t;
    s_ = s;
    c_ = c;
  }

  // The steps of sincos, generic over the number type (model/number.hpp) for the SIMD lanes,
  // which keep a grid cell per lane (lanes/lane_step.cpp).
  //
  // The nearest grid index of theta [rad]; an integer cast instead of nearbyint() keeps it
  // inline (|theta| < 2^62).
  template <class Real>
  [[gnu::always_inline]] static Real nearest_grid_index(Real theta) noexcept {
    const Real q = theta * inv_cell;
    return integer_part(q + select(q >= 0.0, 0.5, -0.5));
  }

  // sin and cos of a + d from those of the grid point a, for |d| <= pi/16 + round-off: the
  // first omitted terms are d^13/13! < 2e-19 and d^14/14! < 2e-21, below one ulp of 1. The
  // polynomials in z = d^2 by Estrin's scheme: a stage's time is known only once the step
  // size is, and this lies on the way from it to the normal load, so a short chain of
  // operations beats Horner's long one (docs/performance.md).
  template <class Real>
  [[gnu::always_inline]] static void sincos_near(Real d, Real sin_a, Real cos_a, Real& s, Real& c) noexcept {
    const Real z = d * d, z2 = z * z, z4 = z2 * z2;
    const Real sd = d * (((1.0 - z * (1.0 / 6)) + z2 * (1.0 / 120 - z * (1.0 / 5040))) +
                         z4 * (1.0 / 362880 - z * (1.0 / 39916800)));
    const Real cd = ((1.0 - z * 0.5) + z2 * (1.0 / 24 - z * (1.0 / 720))) +
                    z4 * ((1.0 / 40320 - z * (1.0 / 3628800)) + z2 * (1.0 / 479001600));
    s = sin_a * cd + cos_a * sd;
    c = cos_a * cd - sin_a * sd;
  }

 private:
  double Omega_;  // [rad/s]
  double phase_;  // [rad]
  double k_ = std::numeric_limits<double>::quiet_NaN();  // NaN: nothing cached yet
  double a_ = 0.0, sa_ = 0.0, ca_ = 1.0;
  double t_ = std::numeric_limits<double>::quiet_NaN();  // time of the last call [s] (NaN: none)
  double s_ = 0.0, c_ = 1.0;                              // its sin and cos
};

}  // namespace wheelset
