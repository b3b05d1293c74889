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
  // plain DFT: O(n * 8), once per limit check of a wear step; the cosines and sines of the
  // segment centres are kept per thread for the last n (the same numbers, no sincos per call)
  thread_local std::vector<double> cos_table, sin_table;
  const std::size_t entries = static_cast<std::size_t>(harmonic_orders) * static_cast<std::size_t>(n);
  if (cos_table.size() != entries) {
    cos_table.resize(entries);
    sin_table.resize(entries);
    for (int order = 1; order <= harmonic_orders; ++order)
      for (int k = 0; k < n; ++k) {
        const double a = order * segment_centre(k, n);
        const std::size_t i = static_cast<std::size_t>((order - 1) * n + k);
        cos_table[i] = std::cos(a);
        sin_table[i] = std::sin(a);
      }
  }
  for (int order = 1; order <= harmonic_orders; ++order) {
    const double* c = &cos_table[static_cast<std::size_t>((order - 1) * n)];
    const double* sn = &sin_table[static_cast<std::size_t>((order - 1) * n)];
    double re = 0.0, im = 0.0;
    for (int k = 0; k < n; ++k) {
      const double d = radii[static_cast<std::size_t>(k)] - s.mean;
      re += d * c[k];
      im -= d * sn[k];
    }
    s.amplitude[order] = 2.0 * std::hypot(re, im) / n;
    s.phase[order] = -std::atan2(im, re);
  }
  return s;
}

}  // namespace wheelset::wear
