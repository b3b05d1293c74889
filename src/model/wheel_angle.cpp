#include "wheelset/model/wheel_angle.hpp"

#include <cmath>

namespace wheelset {

namespace {

struct GridPoint {
  double a, sin_a, cos_a;  // a = k cell [rad]
};

// The grid points of WheelAngle::grid_point's table, in static storage (built in place on
// first use, thread-safe; no allocation, so a run's first step allocates nothing either).
struct GridTable {
  GridPoint point[WheelAngle::tabulated_points];
  GridTable() noexcept {
    for (long i = 0; i < WheelAngle::tabulated_points; ++i) {
      GridPoint& g = point[i];
      g.a = static_cast<double>(WheelAngle::first_tabulated + i) * WheelAngle::cell;
      g.sin_a = std::sin(g.a);
      g.cos_a = std::cos(g.a);
    }
  }
};

const GridTable& grid_table() noexcept {
  static const GridTable table;
  return table;
}

}  // namespace

void WheelAngle::grid_point(double k, double& a, double& sin_a, double& cos_a) noexcept {
  // k is an integer (or NaN, which takes the library's path)
  if (k >= static_cast<double>(first_tabulated) && k < static_cast<double>(first_tabulated + tabulated_points)) {
    const GridPoint& g = grid_table().point[static_cast<long>(k) - first_tabulated];
    a = g.a;
    sin_a = g.sin_a;
    cos_a = g.cos_a;
    return;
  }
  a = k * cell;
  sin_a = std::sin(a);
  cos_a = std::cos(a);
}

}  // namespace wheelset
