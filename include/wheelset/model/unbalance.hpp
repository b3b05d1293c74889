#pragma once
// Rotating unbalance of an eccentric wheel (docs/model.md §5, paper eq. 9 corrected).
// A wheel whose gravity point sits e [m] off the axle, spinning at Omega [rad/s], carries
// a centrifugal force of magnitude F_c = m_w * e * Omega^2 [N] that turns with it.

namespace wheelset {

template <class Real>
struct UnbalanceForceOf {
  Real Fcx;  // longitudinal component on the wheelset [N]
  Real dN;   // change of the normal load [N] (positive: mass pointing down)
};
using UnbalanceForce = UnbalanceForceOf<double>;

// F_c: magnitude [N]; sin/cos of the mass angle vartheta = theta + sigma_e [-]. Generic over
// the number type (model/number.hpp).
template <class Real>
inline UnbalanceForceOf<Real> unbalance_force(Real F_c, Real sin_vartheta, Real cos_vartheta) noexcept {
  return {-F_c * sin_vartheta, F_c * cos_vartheta};
}

inline double unbalance_magnitude(double m_w, double e, double Omega) noexcept {
  return m_w * e * Omega * Omega;
}

}  // namespace wheelset
