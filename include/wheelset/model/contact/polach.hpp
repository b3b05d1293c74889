#pragma once
// Polach's creep force model with falling friction (docs/model.md §13.4; Polach, O. 2005,
// "Creep forces in simulations of traction vehicles running on adhesion limit"; the spin
// term of Polach's earlier fast creep-force method, 1999/2000).

#include <cmath>
#include <numbers>

#include "wheelset/geometry/kalker_table.hpp"
#include "wheelset/model/contact/patch.hpp"

namespace wheelset {

// Parameters of the model and their ranges (docs/model.md §13.4):
struct PolachParameters {
  double mu0;  // friction coefficient at zero slip velocity [-], (0, 1]
  double kA;   // reduction of Kalker's coefficient in the area of adhesion [-], (0, 1]
  double kS;   // reduction of Kalker's coefficient in the area of slip [-], (0, kA]
  double A;    // ratio of the friction at infinite slip velocity to mu0 [-], (0, 1]
  double B;    // exponential decrease of the friction with the slip velocity [s/m], >= 0
};

// Polach 2005's parameter sets for dry and wet rails (docs/model.md §13.4).
inline constexpr PolachParameters polach_dry() noexcept { return {0.55, 1.00, 0.40, 0.40, 0.60}; }
inline constexpr PolachParameters polach_wet() noexcept { return {0.30, 0.30, 0.10, 0.40, 0.20}; }

namespace detail {
// atan(x)/x, with its series near 0 (relative error of the series below 1e-16 there)
inline double atan_over_x(double x) noexcept {
  return std::fabs(x) < 1e-4 ? 1.0 - x * x / 3.0 : std::atan(x) / x;
}
}  // namespace detail

// Creep forces of one patch (Mz = 0: the model has no spin moment).
//   w   = |speed| |(xi_x, xi_y)|                      slip velocity [m/s]
//   mu  = mu0 ((1 - A) exp(-B w) + A)                 falling friction
//   eps = G pi a b C_jj |xi| / (4 N mu)               gradient of the tangential stress,
//         C_jj = |(C11 xi_x, C22 xi_y)| / |xi|        Kalker's coefficient of the direction
//   F   = 2 N mu / pi (kA eps / (1 + (kA eps)^2) + atan(kS eps)),   along -(xi_x, xi_y)
// plus the lateral force of the spin (Polach's extension, docs/model.md §13.4).
// N: normal load [N]; speed: rolling speed [m/s], >= 0.
inline PatchForce polach(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                         const PatchCreepage& xi, double N, double speed,
                         const PolachParameters& p) noexcept {
  PatchForce f;
  if (!(N > 0.0)) return f;
  const double a = patch.a, b = patch.b;
  const double s = std::hypot(xi.xi_x, xi.xi_y);
  const double mu = p.mu0 * ((1.0 - p.A) * std::exp(-p.B * std::fabs(speed) * s) + p.A);
  const double muN = mu * N;
  // direction-weighted Kalker coefficient; any value will do at s = 0 (the force is 0)
  const double C_jj = s > 0.0 ? std::hypot(C.C11 * xi.xi_x, C.C22 * xi.xi_y) / s : C.C11;
  const double eps_per_s = G * std::numbers::pi * a * b * C_jj / (4.0 * muN);  // [-]
  const double eps = eps_per_s * s;
  // F / s, written without 0/0 at zero creepage
  const double kAe = p.kA * eps;
  const double F_per_s = 2.0 * muN / std::numbers::pi * eps_per_s *
                         (p.kA / (1.0 + kAe * kAe) + p.kS * detail::atan_over_x(p.kS * eps));
  f.Fx = -F_per_s * xi.xi_x;
  f.Fy = -F_per_s * xi.xi_y;
  if (xi.phi != 0.0) {
    // spin: the lateral creepage seen by the spin, s_yC = xi_y + phi a where that grows it
    const double syC = std::fabs(xi.xi_y + xi.phi * a) > std::fabs(xi.xi_y) ? xi.xi_y + xi.phi * a
                                                                          : xi.xi_y;
    const double sC = std::hypot(xi.xi_x, syC);
    const double shape = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
    const double epsM = 8.0 / 3.0 * G * b * std::sqrt(a * b) * C.C23 * sC / (muN * shape);
    const double delta = (epsM * epsM - 1.0) / (epsM * epsM + 1.0);
    // K_M / eps_M, with sqrt((1 - delta^2)^3) = 8 eps_M^3 / (1 + eps_M^2)^3
    const double q = 1.0 + epsM * epsM;
    const double KM_per_epsM = delta * delta * delta / 3.0 - delta * delta / 2.0 + 1.0 / 6.0 -
                               8.0 / 3.0 * epsM * epsM / (q * q * q);
    // F_yS = -(9/16) a N mu K_M shape phi / s_C on Polach's sign (force along the creepage)
    f.Fy += 1.5 * G * std::pow(a * b, 1.5) * C.C23 * KM_per_epsM * xi.phi;
  }
  return f;
}

}  // namespace wheelset
