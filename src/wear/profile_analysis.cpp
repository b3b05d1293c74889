#include "wheelset/wear/profile_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wheelset::wear {

double segment_centre(int k, int n_seg) noexcept {
  return (k + 0.5) * (2.0 * std::numbers::pi / n_seg);
}

ProfileStats analyse_profile(const std::vector<double>& radii) {
  const int n = static_cast<int>(radii.size());
  if (n < 2 * harmonic_orders + 1)
    throw std::invalid_argument("harmonic analysis needs at least 17 segments");
  ProfileStats s;
  double sum = 0.0;
  for (double r : radii) sum += r;
  s.mean = sum / n;
  const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
  s.oor_pp = *hi - *lo;
  // plain DFT: O(n * 8), fine for a few hundred segments once per wear step
  for (int order = 1; order <= harmonic_orders; ++order) {
    double re = 0.0, im = 0.0;
    for (int k = 0; k < n; ++k) {
      const double d = radii[static_cast<std::size_t>(k)] - s.mean;
      const double a = order * segment_centre(k, n);
      re += d * std::cos(a);
      im -= d * std::sin(a);
    }
    s.amplitude[order] = 2.0 * std::hypot(re, im) / n;
    s.phase[order] = -std::atan2(im, re);
  }
  return s;
}

}  // namespace wheelset::wear
