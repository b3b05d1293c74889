// WheelAngle (model/wheel_angle.hpp): sin/cos of Omega*t by angle addition from a cached
// grid must equal the library's to a few ulp, and depend on t only.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wheelset/model/wheel_angle.hpp"

using wheelset::WheelAngle;

TEST(WheelAngle, MatchesTheLibraryToAFewUlp) {
  const double Omega = 25.0 / 0.4572;
  WheelAngle a(Omega);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> T(0.0, 5000.0);  // up to 2.7e5 rad
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double t = (i < 1000) ? i * 1e-4 : T(rng);
    double s, c;
    a.sincos(t, s, c);
    const double th = Omega * t;
    worst = std::max({worst, std::abs(s - std::sin(th)), std::abs(c - std::cos(th))});
  }
  // the grid angle and the remainder are split exactly; what is left is the rounding of
  // four products and two sums: a few ulp of 1
  EXPECT_LT(worst, 8 * 2.2e-16);
}

TEST(WheelAngle, DependsOnTimeOnlyNotOnCallHistory) {
  const double Omega = 91.3;
  WheelAngle fresh(Omega), used(Omega);
  double s0, c0;
  for (int i = 0; i < 1000; ++i) used.sincos(0.37 * i, s0, c0);  // wander around
  for (double t : {0.0, 0.001, 1.2345, 77.7, 1e4}) {
    double s1, c1, s2, c2;
    WheelAngle(Omega).sincos(t, s1, c1);
    used.sincos(t, s2, c2);
    fresh.sincos(t, s0, c0);
    EXPECT_EQ(s1, s2);
    EXPECT_EQ(c1, c2);
    EXPECT_EQ(s1, s0);
  }
}

// The grid points come from a table inside its range and from the library outside it: both
// must give the library's values bit for bit (the SIMD lanes and the scalar path take them
// from grid_point, and map.csv is compared byte for byte between them).
TEST(WheelAngle, GridPointsAreTheLibrarysValues) {
  const long first = WheelAngle::first_tabulated, end = first + WheelAngle::tabulated_points;
  for (long k : {first - 3, first - 1, first, first + 1, -1L, 0L, 1L, 7L, 1000L, 6789L, end - 1, end, end + 5, 100000L}) {
    double a, s, c;
    WheelAngle::grid_point(static_cast<double>(k), a, s, c);
    const double a_ref = static_cast<double>(k) * WheelAngle::cell;
    EXPECT_EQ(a, a_ref) << k;
    EXPECT_EQ(s, std::sin(a_ref)) << k;
    EXPECT_EQ(c, std::cos(a_ref)) << k;
  }
}
