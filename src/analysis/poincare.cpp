#include "wheelset/analysis/poincare.hpp"

#include <algorithm>
#include <cmath>

namespace wheelset {

std::vector<SectionPoint> stroboscopic_section(const std::vector<double>& t, const std::vector<State>& x,
                                               double period, double t_from) {
  std::vector<SectionPoint> out;
  if (t.size() < 2 || !(period > 0.0)) return out;
  double k = std::ceil(std::max(t_from, t.front()) / period - 1e-12);
  std::size_t i = 1;
  for (;; k += 1.0) {
    const double ts = k * period;
    if (ts > t.back()) break;
    while (i < t.size() && t[i] < ts) ++i;
    if (i >= t.size()) break;
    const double a = (t[i] - t[i - 1]) > 0.0 ? (ts - t[i - 1]) / (t[i] - t[i - 1]) : 1.0;
    out.push_back({ts, x[i - 1] + std::clamp(a, 0.0, 1.0) * (x[i] - x[i - 1])});
  }
  return out;
}

std::vector<SectionPoint> plane_section(const std::vector<double>& t, const std::vector<State>& x, double t_from) {
  std::vector<SectionPoint> out;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < t_from) continue;
    const double g0 = x[i - 1][YDOT], g1 = x[i][YDOT];
    if (g0 > 0.0 && g1 <= 0.0) {
      const double a = g0 / (g0 - g1);
      const State xs = x[i - 1] + a * (x[i] - x[i - 1]);
      if (xs[Y] > 0.0) out.push_back({t[i - 1] + a * (t[i] - t[i - 1]), xs});
    }
  }
  return out;
}

double section_spread_y(const std::vector<SectionPoint>& pts, std::size_t from, std::size_t to) {
  to = std::min(to, pts.size());
  double s = 0.0;
  for (std::size_t i = from + 1; i < to; ++i) s = std::max(s, std::abs(pts[i].x[Y] - pts[i - 1].x[Y]));
  return s;
}

}  // namespace wheelset
