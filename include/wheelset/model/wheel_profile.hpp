#pragma once
// The rolling radius of one wheel as a function of the wheel-fixed angle sigma
// (docs/model.md §1 and §3). A new wheel is round (radius r0 everywhere); a worn one
// carries one radius per wear segment, given at the segment centres
// sigma_k = (k + 1/2) * 2*pi/n, and is interpolated between them by a periodic cubic
// spline so that the creepage, and with it the right-hand side, stays smooth (C2) in
// time: the adaptive integrator keeps its order on a worn wheel.

#include <cmath>
#include <numbers>
#include <vector>

namespace wheelset {

class WheelProfile {
 public:
  // A round wheel of the given radius [m] with n segments.
  WheelProfile(double radius, int n_segments);
  // A wheel with the given radius per segment centre [m] (at least 3 values).
  explicit WheelProfile(std::vector<double> segment_radii);

  // Radius [m] at the wheel-fixed angle sigma [rad], any real sigma (taken mod 2*pi).
  double radius_at(double sigma) const noexcept {
    if (round_) return mean_;
    const int n = static_cast<int>(radii_.size());
    // position in units of segments, measured from the centre of segment 0
    double s = sigma * inv_alpha_ - 0.5;
    s -= n * std::floor(s / n);
    int k = static_cast<int>(s);
    if (k >= n) k = n - 1;  // s == n after round-off
    const double t = s - k;
    const int k1 = (k + 1 == n) ? 0 : k + 1;
    // cubic Hermite form of the spline on [sigma_k, sigma_k+1] in the local coordinate t
    const double u = 1.0 - t;
    return u * radii_[k] + t * radii_[k1] +
           ((u * u * u - u) * curvature_[k] + (t * t * t - t) * curvature_[k1]) *
               (1.0 / 6.0);
  }

  bool is_round() const noexcept { return round_; }
  int segments() const noexcept { return static_cast<int>(radii_.size()); }
  const std::vector<double>& segment_radii() const noexcept { return radii_; }
  // radius_at's spline: its second derivative per segment^2 at each segment centre [m], and
  // n / (2 pi) [1/rad] (the lanes evaluate it in their vectors, lanes/work_lanes.hpp)
  const std::vector<double>& segment_curvatures() const noexcept { return curvature_; }
  double inverse_segment_angle() const noexcept { return inv_alpha_; }
  // Mean radius over the circumference [m] (equals the mean of the segment radii,
  // which is also the mean of the periodic spline).
  double mean_radius() const noexcept { return mean_; }

 private:
  void build();
  std::vector<double> radii_;
  std::vector<double> curvature_;  // spline second derivative per segment^2 [m]
  double mean_ = 0.0;
  double inv_alpha_ = 0.0;         // n / (2*pi) [1/rad]
  bool round_ = true;
};

}  // namespace wheelset
