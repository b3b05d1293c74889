#include "wheelset/analysis/floquet.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace wheelset {

FloquetMultipliers floquet_multipliers(const StateMatrix& M, const State* flow_direction, double imag_tol) {
  Eigen::EigenSolver<StateMatrix> es(M, flow_direction != nullptr);
  std::array<int, state_size> order{};
  for (int i = 0; i < state_size; ++i) order[i] = i;
  const auto ev = es.eigenvalues();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (std::abs(ev[a]) != std::abs(ev[b])) return std::abs(ev[a]) > std::abs(ev[b]);
    return ev[a].imag() > ev[b].imag();
  });
  FloquetMultipliers r;
  for (int i = 0; i < state_size; ++i) r.mu[i] = ev[order[i]];
  if (flow_direction != nullptr && flow_direction->norm() > 0.0) {
    // trivial multiplier: eigenvector most parallel to f (scaled per component so that
    // positions and velocities weigh alike)
    const Eigen::Array<double, state_size, 1> w = flow_direction->cwiseAbs().array().max(1e-300);
    const Eigen::Matrix<std::complex<double>, state_size, 1> fw =
        (flow_direction->array() / w).matrix().cast<std::complex<double>>().normalized();
    double best = -1.0;
    for (int i = 0; i < state_size; ++i) {
      Eigen::Matrix<std::complex<double>, state_size, 1> q = es.eigenvectors().col(order[i]);
      q = (q.array() / w.cast<std::complex<double>>()).matrix();
      if (q.norm() == 0.0) continue;
      const double align = std::abs(fw.dot(q.normalized())) - std::abs(r.mu[i] - 1.0);
      if (align > best) {
        best = align;
        r.trivial = i;
      }
    }
  }
  bool have = false;
  for (int i = 0; i < state_size; ++i) {
    if (i == r.trivial) continue;
    const double a = std::abs(r.mu[i]);
    if (!have) {  // mu is sorted by modulus: the first non-trivial one is the critical one
      r.max_modulus = a;
      r.critical = r.mu[i];
      have = true;
    }
    if (a > 1.0) {
      const bool real = std::abs(r.mu[i].imag()) <= imag_tol * std::max(1.0, a);
      if (!real) ++r.n_out_complex;
      else if (r.mu[i].real() > 0.0) ++r.n_out_real_positive;
      else ++r.n_out_real_negative;
    }
  }
  return r;
}

CycleBifurcation multiplier_crossing(const FloquetMultipliers& a, const FloquetMultipliers& b) {
  if (a.n_out_real_positive != b.n_out_real_positive) return CycleBifurcation::fold;
  if (a.n_out_real_negative != b.n_out_real_negative) return CycleBifurcation::period_doubling;
  if (a.n_out_complex != b.n_out_complex) return CycleBifurcation::torus;
  return CycleBifurcation::none;
}

}  // namespace wheelset
