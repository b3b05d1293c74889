#include "wheelset/analysis/vertical_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "wheelset/model/track/linear.hpp"

namespace wheelset {

VerticalModes vertical_modes(const Parameters& p, int max_harmonic, double v_max) {
  const TrackConstants c = make_track_constants(p);
  const double rest[vertical_dofs] = {};
  const bool contact[2] = {true, true};
  const Eigen::EigenSolver<VerticalJacobian> es(vertical_jacobian(vertical_matrices(c, rest, contact)), false);
  VerticalModes out;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> lambda = es.eigenvalues()[i];
    if (!(lambda.imag() > 0.0)) continue;  // one of each conjugate pair; overdamped ones do not oscillate
    VerticalMode m;
    m.frequency_hz = lambda.imag() / two_pi;
    m.natural_frequency_hz = std::abs(lambda) / two_pi;
    m.damping_ratio = -lambda.real() / std::abs(lambda);
    out.modes.push_back(m);
  }
  std::sort(out.modes.begin(), out.modes.end(),
            [](const VerticalMode& a, const VerticalMode& b) { return a.frequency_hz < b.frequency_hz; });
  for (int k = 0; k < static_cast<int>(out.modes.size()); ++k)
    for (int n = 1; n <= max_harmonic; ++n) {
      const double v = two_pi * p.r0 * out.modes[k].frequency_hz / n;
      if (v <= v_max) out.crossings.push_back({k, n, v});
    }
  std::sort(out.crossings.begin(), out.crossings.end(),
            [](const ModeCrossing& a, const ModeCrossing& b) { return a.speed < b.speed; });
  return out;
}

}  // namespace wheelset
