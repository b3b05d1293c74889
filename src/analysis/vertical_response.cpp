#include "wheelset/analysis/vertical_response.hpp"

#include <algorithm>
#include <numbers>

#include <Eigen/Dense>

#include "wheelset/model/track/linear.hpp"

namespace wheelset {

VerticalLoadResponse vertical_load_response(const Parameters& p, double speed) {
  const Model m = make_model(p, speed);
  const TrackConstants c = make_track_constants(p);
  const double rest[vertical_dofs] = {};
  const bool contact[2] = {true, true};
  const VerticalMatrices s = vertical_matrices(c, rest, contact);
  const double Om = m.Omega;
  using ComplexMatrix = Eigen::Matrix<std::complex<double>, vertical_dofs, vertical_dofs>;
  using ComplexVector = Eigen::Matrix<std::complex<double>, vertical_dofs, 1>;
  const std::complex<double> i(0.0, 1.0);
  const ComplexMatrix D = s.K.cast<std::complex<double>>() - Om * Om * s.M.cast<std::complex<double>>() +
                          i * Om * s.C.cast<std::complex<double>>();
  // F_u,j = F_c,j cos(Omega t + phase_j), F_c,j = m_w e_j Omega^2, the mass angles of docs/model.md §5
  const double phase[2] = {p.sigma_L, p.sigma_L + p.beta};
  ComplexVector F = ComplexVector::Zero();
  for (int j = 0; j < 2; ++j) {
    const std::complex<double> Fu = m.F_c[j] * std::exp(i * phase[j]);
    F[VZ] += Fu;
    F[VPHI] += wheel_sign[j] * p.b0 * Fu;
  }
  const ComplexVector Q = D.partialPivLu().solve(F);
  const double k_H = hertz_stiffness(c, c.delta0, true);
  VerticalLoadResponse r;
  r.Omega = Om;
  for (int j = 0; j < 2; ++j) r.dN[j] = k_H * (Q[VZ] + wheel_sign[j] * p.b0 * Q[VPHI] - Q[rail_index[j]]);
  return r;
}

std::vector<LoadAmplitudePoint> load_amplitude_per_gpe(const Parameters& p0, const std::vector<double>& speeds) {
  constexpr double e = 1.0;  // the response is linear in e: per metre of GPE
  std::vector<LoadAmplitudePoint> out;
  for (double v : speeds) {
    LoadAmplitudePoint a;
    a.speed = v;
    Parameters p = p0;
    p.e_L = p.e_R = e;
    double* amplitude[2] = {&a.in_phase, &a.anti_phase};
    for (int k = 0; k < 2; ++k) {
      p.beta = k == 0 ? 0.0 : std::numbers::pi;
      const VerticalLoadResponse r = vertical_load_response(p, v);
      *amplitude[k] = std::max(std::abs(r.dN[0]), std::abs(r.dN[1])) / e;
      a.rotation_frequency = r.Omega / (2.0 * std::numbers::pi);
      a.rigid = make_model(p, v).F_c[0] / e;
    }
    out.push_back(a);
  }
  return out;
}

}  // namespace wheelset
