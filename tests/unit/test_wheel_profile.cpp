// Wheel radius profiles (docs/model.md §1 and §3): periodic interpolation between
// segment centres.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wheelset/model/wheel_profile.hpp"

using namespace wheelset;

TEST(WheelProfile, RoundWheelIsConstant) {
  const WheelProfile w(0.4572, 60);
  EXPECT_TRUE(w.is_round());
  for (double s : {-7.0, 0.0, 1.0, 6.2, 100.0}) EXPECT_EQ(w.radius_at(s), 0.4572);
  EXPECT_EQ(w.mean_radius(), 0.4572);
}

TEST(WheelProfile, InterpolatesSegmentCentresPeriodically) {
  const int n = 60;
  const double alpha = 2 * M_PI / n;
  std::vector<double> r(n);
  for (int k = 0; k < n; ++k) r[k] = 0.45 + 1e-4 * std::cos(2 * (k + 0.5) * alpha) + 3e-5 * (k % 7);
  const WheelProfile w(r);
  EXPECT_FALSE(w.is_round());
  for (int k = 0; k < n; ++k) {
    const double sc = (k + 0.5) * alpha;
    EXPECT_NEAR(w.radius_at(sc), r[k], 1e-15);
    EXPECT_NEAR(w.radius_at(sc + 2 * M_PI), r[k], 1e-15);
    EXPECT_NEAR(w.radius_at(sc - 4 * M_PI), r[k], 1e-15);
  }
  // continuity across sigma = 0 (between the last and the first segment centre)
  EXPECT_NEAR(w.radius_at(-1e-12), w.radius_at(1e-12), 1e-14);  // ~40 ulp of 0.45 m
}

TEST(WheelProfile, SplineReproducesASmoothHarmonic) {
  // A cubic spline's error for a smooth function is O(h^4 f''''): for order 2 with
  // amplitude A on 60 segments, h*n_order = 0.21 rad, so about A*0.21^4/384 ~ 5e-6 A.
  const int n = 60;
  const double A = 1e-4, alpha = 2 * M_PI / n;
  std::vector<double> r(n);
  for (int k = 0; k < n; ++k) r[k] = 0.4572 + A * std::cos(2 * (k + 0.5) * alpha);
  const WheelProfile w(r);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double s = 2 * M_PI * i / 1000.0;
    worst = std::max(worst, std::abs(w.radius_at(s) - (0.4572 + A * std::cos(2 * s))));
  }
  EXPECT_LT(worst, 2e-5 * A);
  EXPECT_NEAR(w.mean_radius(), 0.4572, 1e-15);
}

TEST(WheelProfile, RejectsBadInput) {
  EXPECT_THROW(WheelProfile(0.45, 2), std::invalid_argument);
  EXPECT_THROW(WheelProfile(std::vector<double>{0.4, 0.4}), std::invalid_argument);
  EXPECT_THROW(WheelProfile(std::vector<double>{0.4, -0.1, 0.4}), std::invalid_argument);
  EXPECT_THROW(WheelProfile(std::vector<double>{0.4, NAN, 0.4}), std::invalid_argument);
}
