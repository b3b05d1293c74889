#pragma once
// The tangent mass, damping and stiffness matrices of the vertical model of docs/model.md
// §17 at any vertical position (its Jacobian in second-order form), and the vertical
// mechanical energy. Used for the vertical modes (§17.4) and checked against finite
// differences of vertical_accelerations() and against an independent numpy solution.

#include <cmath>

#include <Eigen/Core>

#include "wheelset/model/track/system.hpp"

namespace wheelset {

using VerticalMatrix = Eigen::Matrix<double, vertical_dofs, vertical_dofs>;
using VerticalJacobian = Eigen::Matrix<double, 2 * vertical_dofs, 2 * vertical_dofs>;

// M q'' + C q' + K q = (forcing) about a state: M, C, K in SI.
struct VerticalMatrices {
  VerticalMatrix M = VerticalMatrix::Zero(), C = VerticalMatrix::Zero(), K = VerticalMatrix::Zero();
};

// Tangent stiffness of a Hertz contact at compression pen [m]: dN/dpen = 3/2 C_H |pen|^(1/2)
// on the contact branch (the derivative of hertz_load), 0 when lifted [N/m].
inline double hertz_stiffness(const TrackConstants& c, double pen, bool in_contact) noexcept {
  return in_contact ? 1.5 * c.v.C_H * std::sqrt(std::abs(pen)) : 0.0;
}

inline VerticalMatrices vertical_matrices(const TrackConstants& c, const double* q, const bool in_contact[2]) {
  const VerticalParameters& v = c.v;
  VerticalMatrices s;
  using Vec = Eigen::Matrix<double, vertical_dofs, 1>;
  // adds k g g^T to the stiffness and cd g g^T to the damping: a spring-damper acting
  // on the relative displacement g^T q
  auto element = [&s](const Vec& g, double k, double cd) {
    s.K += k * g * g.transpose();
    s.C += cd * g * g.transpose();
  };
  const double mass[vertical_dofs] = {1.0 / c.inv_mass, v.I_x, v.m_r, v.m_s, v.m_b, v.m_r, v.m_s, v.m_b};
  for (int i = 0; i < vertical_dofs; ++i) s.M(i, i) = mass[i];
  for (int j = 0; j < 2; ++j) {
    const double sj = wheel_sign[j];
    const int r = rail_index[j];
    Vec box = Vec::Zero();  // axle box displacement z + s_j d phi
    box[VZ] = 1.0;
    box[VPHI] = sj * c.d;
    element(box, v.k_pz, v.c_pz);
    Vec hertz = Vec::Zero();  // compression change z + s_j b0 phi - z_r,j
    hertz[VZ] = 1.0;
    hertz[VPHI] = sj * c.b0;
    hertz[r] = -1.0;
    element(hertz, hertz_stiffness(c, hertz_compression(c, q, j), in_contact[j]), 0.0);
    Vec pad = Vec::Zero(), ballast = Vec::Zero(), subgrade = Vec::Zero();
    pad[r] = 1.0;
    pad[r + 1] = -1.0;
    ballast[r + 1] = 1.0;
    ballast[r + 2] = -1.0;
    subgrade[r + 2] = 1.0;
    element(pad, v.k_p, v.c_p);
    element(ballast, v.k_b, v.c_b);
    element(subgrade, v.k_f, v.c_f);
  }
  return s;
}

// The first-order Jacobian d[qdot, qddot]/d[q, qdot] = [[0, I], [-M^-1 K, -M^-1 C]].
inline VerticalJacobian vertical_jacobian(const VerticalMatrices& s) {
  VerticalJacobian A = VerticalJacobian::Zero();
  const VerticalMatrix Minv = s.M.diagonal().cwiseInverse().asDiagonal();
  A.topRightCorner<vertical_dofs, vertical_dofs>().setIdentity();
  A.bottomLeftCorner<vertical_dofs, vertical_dofs>() = -Minv * s.K;
  A.bottomRightCorner<vertical_dofs, vertical_dofs>() = -Minv * s.C;
  return A;
}

// Mechanical energy of the vertical model about the static equilibrium [J]: kinetic
// energy, spring energies, and the Hertz potential C_H (2/5) pen^(5/2) - N0 pen (the
// static load N0 does work as the preload), zero at rest (docs/model.md §17.5).
inline double vertical_energy(const TrackConstants& c, const double* q, const double* qd) {
  const VerticalParameters& v = c.v;
  const double mass[vertical_dofs] = {1.0 / c.inv_mass, v.I_x, v.m_r, v.m_s, v.m_b, v.m_r, v.m_s, v.m_b};
  double E = 0.0;
  for (int i = 0; i < vertical_dofs; ++i) E += 0.5 * mass[i] * qd[i] * qd[i];
  auto potential = [&c](double pen) {
    const double p = std::max(pen, 0.0);
    return 0.4 * c.v.C_H * p * p * std::sqrt(p) - c.N0 * pen;
  };
  for (int j = 0; j < 2; ++j) {
    const double sj = wheel_sign[j];
    const int r = rail_index[j];
    const double box = q[VZ] + sj * c.d * q[VPHI];
    E += 0.5 * v.k_pz * box * box;
    E += potential(hertz_compression(c, q, j)) - potential(c.delta0);
    E += 0.5 * v.k_p * (q[r] - q[r + 1]) * (q[r] - q[r + 1]);
    E += 0.5 * v.k_b * (q[r + 1] - q[r + 2]) * (q[r + 1] - q[r + 2]);
    E += 0.5 * v.k_f * q[r + 2] * q[r + 2];
  }
  return E;
}

}  // namespace wheelset
