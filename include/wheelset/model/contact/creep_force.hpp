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
};

inline CreepConstants make_creep_constants(double G, double a, double b, double h1, double h2,
                                           double mu) noexcept {
  return {G * std::numbers::pi * a * b, 1.0 / h1, 1.0 / h2, mu};
}

// Creep force of one wheel. A lifted wheel (N <= 0) transmits no creep force.
inline CreepForce creep_force(const CreepConstants& c, double xi_x, double xi_y,
                              double N) noexcept {
  CreepForce f;
  if (!(N > 0.0)) return f;
  const double qx = xi_x * c.inv_h1;
  const double qy = xi_y * c.inv_h2;
  const double xi_R = std::sqrt(qx * qx + qy * qy);
  const double muN = c.mu * N;
  f.u = c.Gpiab * xi_R / muN;
  // coefficient F_R / xi_R [N]
  double k;
  if (f.u < 3.0) {
    k = c.Gpiab * (1.0 + f.u * (-1.0 / 3.0 + f.u * (1.0 / 27.0)));
  } else {
    k = muN / xi_R;
  }
  f.Fx = -k * qx;
  f.Fy = -k * qy;
  return f;
}

}  // namespace wheelset
