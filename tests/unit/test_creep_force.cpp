// Vermeulen-Johnson creep law (docs/model.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/parameters.hpp"

using namespace wheelset;

namespace {
const Parameters P;
const CreepConstants C = make_creep_constants(P.G, P.a, P.b, P.h1, P.h2, P.mu);
const double f_x = P.G * M_PI * P.a * P.b / P.h1;  // linear coefficients of docs/model.md §4
const double f_y = P.G * M_PI * P.a * P.b / P.h2;

// creepage magnitude that gives a chosen u for a pure longitudinal creepage
double xi_for_u(double u, double N) { return u * P.mu * N * P.h1 / (P.G * M_PI * P.a * P.b); }
}  // namespace

TEST(CreepForce, LinearSlopesAtSmallCreepage) {
  // At xi = 1e-9, u ~ 1e-6: the first neglected term of the cubic is u/3 ~ 4e-7 relative.
  const double xi = 1e-9;
  const CreepForce fx = creep_force(C, xi, 0.0, P.N0);
  const CreepForce fy = creep_force(C, 0.0, xi, P.N0);
  EXPECT_NEAR(fx.Fx / (-f_x * xi), 1.0, 1e-5);
  EXPECT_NEAR(fy.Fy / (-f_y * xi), 1.0, 1e-5);
  EXPECT_EQ(fx.Fy, 0.0);
  EXPECT_EQ(fy.Fx, 0.0);
  // the ratio of the slopes is h2/h1 (the coefficients differ only through h)
  EXPECT_NEAR((fx.Fx / xi) / (fy.Fy / xi), P.h2 / P.h1, 1e-5);
}

TEST(CreepForce, SaturatesAtMuN) {
  for (double N : {P.N0, 0.5 * P.N0, 2.0 * P.N0}) {
    for (double u : {3.0, 3.5, 10.0, 1e6}) {
      const double xi = xi_for_u(u, N);
      for (double angle : {0.0, 0.7, 2.0, 4.0}) {
        const CreepForce f = creep_force(C, xi * std::cos(angle), xi * std::sin(angle) * P.h2 / P.h1, N);
        EXPECT_NEAR(std::hypot(f.Fx, f.Fy), P.mu * N, 1e-12 * P.mu * N) << "u=" << u;
      }
    }
  }
}

TEST(CreepForce, ForceAndSlopeContinuousAtSaturation) {
  // The cubic meets mu*N with zero first and second derivative at u = 3 (C2), so the
  // jump over +-eps is O(eps^3) and the one-sided slopes agree to O(eps^2).
  const double N = P.N0;
  const double eps = 1e-4;
  auto F = [&](double u) { return -creep_force(C, xi_for_u(u, N), 0.0, N).Fx; };
  EXPECT_NEAR(F(3.0 - 1e-12), P.mu * N, 1e-9 * P.mu * N);
  EXPECT_NEAR(F(3.0 + 1e-12), P.mu * N, 1e-9 * P.mu * N);
  const double slope_left = (F(3.0) - F(3.0 - eps)) / eps;
  const double slope_right = (F(3.0 + eps) - F(3.0)) / eps;
  EXPECT_NEAR(slope_left, 0.0, 1e-6 * P.mu * N);
  // F(3) itself may fall on the cubic side by round-off in u: ~1e-15 muN / eps
  EXPECT_NEAR(slope_right, 0.0, 1e-10 * P.mu * N);
  // and the cubic is the published one: F(1.5)/muN = 1.5 - 0.75 + 0.125
  EXPECT_NEAR(F(1.5) / (P.mu * N), 0.875, 1e-12);
}

TEST(CreepForce, ZeroAtZeroCreepageAndOpposesCreepage) {
  const CreepForce f0 = creep_force(C, 0.0, 0.0, P.N0);
  EXPECT_EQ(f0.Fx, 0.0);
  EXPECT_EQ(f0.Fy, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.01, 0.01);
  for (int i = 0; i < 1000; ++i) {
    const double xx = d(rng), xy = d(rng);
    const CreepForce f = creep_force(C, xx, xy, P.N0);
    // power F . xi < 0: friction dissipates
    EXPECT_LT(f.Fx * xx + f.Fy * xy, 0.0);
    EXPECT_LE(xx * f.Fx, 0.0);
    EXPECT_LE(xy * f.Fy, 0.0);
  }
}

TEST(CreepForce, LiftedWheelCarriesNoForce) {
  for (double N : {0.0, -1.0, -P.N0}) {
    const CreepForce f = creep_force(C, 1e-3, 1e-3, N);
    EXPECT_EQ(f.Fx, 0.0);
    EXPECT_EQ(f.Fy, 0.0);
  }
}

TEST(CreepForce, DirectionFollowsNormalisedCreepage) {
  // docs/model.md §4: F_x : F_y = (xi_x/h1) : (xi_y/h2) in both regimes
  for (double scale : {1e-6, 1e-2}) {
    const double xx = 2.0 * scale, xy = -1.0 * scale;
    const CreepForce f = creep_force(C, xx, xy, P.N0);
    EXPECT_NEAR(f.Fx / f.Fy, (xx / P.h1) / (xy / P.h2), 1e-12);
  }
}
