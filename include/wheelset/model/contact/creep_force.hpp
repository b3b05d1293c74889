#pragma once
// Vermeulen-Johnson creep law (docs/model.md §4, paper eqs. 3-7).
//
// Inputs are the creepages of one wheel (dimensionless), its normal load N [N] and the
// contact constants; the result is the creep force acting on the wheelset [N].
// The law is written in the form  F = -G*pi*a*b * g(u) * (xi_x/h1, xi_y/h2)
// with g(u) = 1 - u/3 + u^2/27 below saturation, which equals
// F_R * (xi/h) / xi_R of docs/model.md §4 but has no 0/0 at zero creepage.
//
// Generic over the number type Real (model/number.hpp): double, or the SIMD lanes' type.

#include <cmath>
#include <numbers>

#include "wheelset/model/number.hpp"

namespace wheelset {

template <class Real>
struct CreepForceOf {
  Real Fx = 0.0;  // longitudinal creep force on the wheelset [N]
  Real Fy = 0.0;  // lateral creep force on the wheelset [N]
  Real u = 0.0;   // normalised resultant creepage u (saturation for u >= 3) [-]
};
using CreepForce = CreepForceOf<double>;

// Constants of the creep law that do not change during a run.
template <class Real>
struct CreepConstantsOf {
  Real Gpiab;  // G*pi*a*b [N]: the linear creep coefficient times h (f_x = Gpiab/h1)
  Real inv_h1; // 1/h1 [-]
  Real inv_h2; // 1/h2 [-]
  Real mu;     // friction coefficient [-]
  Real Gpiab_over_mu;  // G*pi*a*b / mu [N]: u = (Gpiab_over_mu / N) * xi_R
  Real Gpiab_third;    // G*pi*a*b / 3 [N]
  Real Gpiab_27th;     // G*pi*a*b / 27 [N]
};
using CreepConstants = CreepConstantsOf<double>;

inline CreepConstants make_creep_constants(double G, double a, double b, double h1, double h2,
                                           double mu) noexcept {
  const double Gpiab = G * std::numbers::pi * a * b;
  return {Gpiab, 1.0 / h1, 1.0 / h2, mu, Gpiab / mu, Gpiab / 3.0, Gpiab / 27.0};
}

// The same constants for a patch whose G*pi*a*b is `scale` times that of c (the Hertz patch,
// docs/model.md §14): h1, h2 depend on a/b only, which the scaling keeps.
inline CreepConstants scaled_creep_constants(const CreepConstants& c, double scale) noexcept {
  CreepConstants s = c;
  s.Gpiab *= scale;
  s.Gpiab_over_mu *= scale;
  s.Gpiab_third *= scale;
  s.Gpiab_27th *= scale;
  return s;
}

// Creep force of one wheel. A lifted wheel (N <= 0) transmits no creep force.
template <class Real>
[[gnu::always_inline]] inline CreepForceOf<Real> creep_force(const CreepConstantsOf<Real>& c, Real xi_x, Real xi_y,
                                                             Real N) noexcept {
  using std::sqrt;
  // Why this form: in a right-hand side the creep law sits on the path from the state to
  // its derivative, and the integrator's stages wait for it. Everything that depends on the
  // load only (one division) is computed beside that path, and g(u) is expanded so that
  // after the square root only one multiply and one add remain:
  //   G pi a b g(u) = G pi a b + (G pi a b/27) c_u^2 xi_R^2 - (G pi a b/3) c_u xi_R,
  // with u = c_u xi_R, c_u = G pi a b / (mu N) (docs/model.md §4).
  const Real c_u = c.Gpiab_over_mu / N;                       // [-]
  const Real k_linear_c = c.Gpiab_third * c_u;                // [N]
  const Real k_quadratic_c = c.Gpiab_27th * c_u * c_u;        // [N]
  const Real qx = xi_x * c.inv_h1;
  const Real qy = xi_y * c.inv_h2;
  const Real xi_R2 = qx * qx + qy * qy;
  const Real xi_R = sqrt(xi_R2);
  const Real u = c_u * xi_R;
  // coefficient F_R / xi_R [N]; saturated (u >= 3): F_R = mu N
  const Real k = choose(
      u < 3.0, [&] { return (c.Gpiab + k_quadratic_c * xi_R2) - k_linear_c * xi_R; },
      [&] { return c.mu * N / xi_R; });
  // a lifted wheel's (N <= 0) values above are meaningless and replaced by zeros
  const auto loaded = N > 0.0;
  return {select(loaded, -k * qx, 0.0), select(loaded, -k * qy, 0.0), select(loaded, u, 0.0)};
}

}  // namespace wheelset
