#pragma once
// Vermeulen-Johnson creep law (docs/model.md §4, paper eqs. 3-7).
//
// Inputs are the creepages of one wheel (dimensionless), its normal load N [N] and the
// contact constants; the result is the creep force acting on the wheelset [N].
// The law is written in the form  F = -G*pi*a*b * g(u) * (xi_x/h1, xi_y/h2)
// with g(u) = 1 - u/3 + u^2/27 below saturation, which equals
// F_R * (xi/h) / xi_R of docs/model.md §4 but has no 0/0 at zero creepage.

#include <numbers>
#include <cmath>

namespace wheelset {

struct CreepForce {
  double Fx = 0.0;  // longitudinal creep force on the wheelset [N]
  double Fy = 0.0;  // lateral creep force on the wheelset [N]
  double u = 0.0;   // normalised resultant creepage u (saturation for u >= 3) [-]
};

// Constants of the creep law that do not change during a run.
struct CreepConstants {
  double Gpiab;  // G*pi*a*b [N]: the linear creep coefficient times h (f_x = Gpiab/h1)
  double inv_h1; // 1/h1 [-]
  double inv_h2; // 1/h2 [-]
  double mu;     // friction coefficient [-]
  double Gpiab_over_mu;  // G*pi*a*b / mu [N]: u = (Gpiab_over_mu / N) * xi_R
  double Gpiab_third;    // G*pi*a*b / 3 [N]
  double Gpiab_27th;     // G*pi*a*b / 27 [N]
};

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
inline CreepForce creep_force(const CreepConstants& c, double xi_x, double xi_y,
                              double N) noexcept {
  CreepForce f;
  if (!(N > 0.0)) return f;
  // Why this form: in a right-hand side the creep law sits on the path from the state to
  // its derivative, and the integrator's stages wait for it. Everything that depends on the
  // load only (one division) is computed beside that path, and g(u) is expanded so that
  // after the square root only one multiply and one add remain:
  //   G pi a b g(u) = G pi a b + (G pi a b/27) c_u^2 xi_R^2 - (G pi a b/3) c_u xi_R,
  // with u = c_u xi_R, c_u = G pi a b / (mu N) (docs/model.md §4).
  const double c_u = c.Gpiab_over_mu / N;                       // [-]
  const double k_linear_c = c.Gpiab_third * c_u;                // [N]
  const double k_quadratic_c = c.Gpiab_27th * c_u * c_u;        // [N]
  const double qx = xi_x * c.inv_h1;
  const double qy = xi_y * c.inv_h2;
  const double xi_R2 = qx * qx + qy * qy;
  const double xi_R = std::sqrt(xi_R2);
  f.u = c_u * xi_R;
  // coefficient F_R / xi_R [N]
  double k;
  if (f.u < 3.0) {
    k = (c.Gpiab + k_quadratic_c * xi_R2) - k_linear_c * xi_R;
  } else {
    k = c.mu * N / xi_R;  // saturated: F_R = mu N
  }
  f.Fx = -k * qx;
  f.Fy = -k * qy;
  return f;
}

}  // namespace wheelset
