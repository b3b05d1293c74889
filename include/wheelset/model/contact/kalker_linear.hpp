#pragma once
// Kalker's linear theory of one elliptical patch (docs/model.md §13.2): the creep forces
// and spin moment of vanishing creepage, valid while the whole patch sticks. No
// saturation: use it for small creepages or as the base of a saturating law.

#include <cmath>

#include "wheelset/geometry/kalker_table.hpp"
#include "wheelset/model/contact/patch.hpp"

namespace wheelset {

// G: shear modulus [Pa]. The linear theory knows no normal load; the laws built on it
// return zero force for a lifted wheel (N <= 0).
inline PatchForce kalker_linear(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                                const PatchCreepage& xi) noexcept {
  const double c2 = patch.a * patch.b;  // c^2 = a b [m^2]
  const double c = std::sqrt(c2);       // [m]
  const double Gc2 = G * c2;            // [N]
  PatchForce f;
  f.Fx = -Gc2 * C.C11 * xi.xi_x;
  f.Fy = -Gc2 * (C.C22 * xi.xi_y + c * C.C23 * xi.phi);
  f.Mz = Gc2 * c * (C.C23 * xi.xi_y - c * C.C33 * xi.phi);
  return f;
}

}  // namespace wheelset
