#include "wheelset/model/wheel_profile.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace wheelset {

WheelProfile::WheelProfile(double radius, int n_segments)
    : radii_(static_cast<std::size_t>(std::max(n_segments, 0)), radius) {
  if (n_segments < 3) throw std::invalid_argument("a wheel profile needs at least 3 segments");
  build();
}

WheelProfile::WheelProfile(std::vector<double> segment_radii) : radii_(std::move(segment_radii)) {
  if (radii_.size() < 3) throw std::invalid_argument("a wheel profile needs at least 3 segments");
  for (double r : radii_)
    if (!std::isfinite(r) || r <= 0.0) throw std::invalid_argument("wheel radii must be finite and > 0");
  build();
}

void WheelProfile::build() {
  const int n = static_cast<int>(radii_.size());
  inv_alpha_ = n / (2.0 * std::numbers::pi);
  round_ = std::all_of(radii_.begin(), radii_.end(), [&](double r) { return r == radii_[0]; });
  // a round wheel's mean is its radius exactly (rbar = r0 for new wheels, docs/model.md §1)
  mean_ = round_ ? radii_[0] : std::accumulate(radii_.begin(), radii_.end(), 0.0) / n;
  curvature_.assign(radii_.size(), 0.0);
  if (round_) return;
  // Periodic cubic spline on a uniform grid (unit spacing in segment coordinates):
  // M_{k-1} + 4 M_k + M_{k+1} = 6 (r_{k-1} - 2 r_k + r_{k+1}), cyclic.
  // Solved once per profile change (a wear step), never in the step loop. The matrix
  // depends on n only, so its factorization is kept per thread for the last n: a wear step
  // then costs two triangular solves instead of a factorization (the same numbers).
  thread_local int factored_n = 0;
  thread_local Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  if (factored_n != n) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) {
      A(k, (k + n - 1) % n) += 1.0;
      A(k, k) += 4.0;
      A(k, (k + 1) % n) += 1.0;
    }
    lu.compute(A);
    factored_n = n;
  }
  Eigen::VectorXd rhs(n);
  for (int k = 0; k < n; ++k) {
    const int km = (k + n - 1) % n, kp = (k + 1) % n;
    rhs(k) = 6.0 * (radii_[km] - 2.0 * radii_[k] + radii_[kp]);
  }
  const Eigen::VectorXd M = lu.solve(rhs);
  for (int k = 0; k < n; ++k) curvature_[k] = M(k);
}

}  // namespace wheelset
