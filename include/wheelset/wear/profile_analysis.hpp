#pragma once
// Out-of-roundness of a worn wheel (docs/model.md §8): mean radius, peak-to-peak
// out-of-roundness and the harmonic orders of the radius deviation.
//
// Harmonics: with d_k = R_k - mean over the n_seg segment radii at the segment centres
// sigma_k = (k + 1/2) * 2*pi/n_seg, c_n = sum_k d_k exp(-i n sigma_k); the amplitude of
// order n is 2|c_n|/n_seg [m] and its phase -arg(c_n) [rad], so that a deviation
// A cos(n sigma - phi) is reported as amplitude A, phase phi (exact for n < n_seg/2).
// Order 1 is a geometric eccentricity, order 2 ovality (the paper's "egg" form).

#include <array>
#include <vector>

namespace wheelset::wear {

inline constexpr int harmonic_orders = 8;  // orders 1..8 are reported

struct ProfileStats {
  double mean = 0.0;    // mean radius [m]
  double oor_pp = 0.0;  // max - min of the segment radii [m]
  std::array<double, harmonic_orders + 1> amplitude{};  // index n = order (0 unused) [m]
  std::array<double, harmonic_orders + 1> phase{};      // [rad], in (-pi, pi]
};

// radii: one value per segment [m], at least 2*harmonic_orders + 1 of them.
ProfileStats analyse_profile(const std::vector<double>& radii);

// Segment centre angle (k + 1/2) * 2*pi/n [rad].
double segment_centre(int k, int n_seg) noexcept;

}  // namespace wheelset::wear
