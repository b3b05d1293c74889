#pragma once
// Shen-Hedrick-Elkins saturation over Kalker's linear theory (docs/model.md §13.3;
// Shen, Hedrick & Elkins 1983).

#include <cmath>

#include "wheelset/model/contact/kalker_linear.hpp"

namespace wheelset {

// The resultant F_lin = |(Fx, Fy)| of the linear law, with spin, is saturated as
//   F_R = mu N (u - u^2/3 + u^3/27)  for u = F_lin / (mu N) < 3,   F_R = mu N  otherwise,
// and Fx, Fy are scaled by F_R / F_lin (the direction of the linear force is kept). The
// spin moment of the linear law is scaled by the same factor.
// mu: friction coefficient [-], > 0; N: normal load [N].
inline PatchForce shen_hedrick_elkins(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                                      const PatchCreepage& xi, double mu, double N) noexcept {
  if (!(N > 0.0)) return {};
  PatchForce f = kalker_linear(patch, G, C, xi);
  const double muN = mu * N;
  const double u = std::hypot(f.Fx, f.Fy) / muN;
  // F_R / F_lin, written without 0/0 at zero creepage
  const double ratio = u < 3.0 ? 1.0 + u * (-1.0 / 3.0 + u * (1.0 / 27.0)) : 1.0 / u;
  f.Fx *= ratio;
  f.Fy *= ratio;
  f.Mz *= ratio;
  return f;
}

}  // namespace wheelset
