// Shen-Hedrick-Elkins saturation over Kalker's linear theory (docs/model.md §13.3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "contact_law_checks.hpp"
#include "wheelset/model/contact/shen_hedrick_elkins.hpp"

using namespace wheelset;

namespace {
const Patch patch{6.578e-3, 3.934e-3};  // the paper's patch (docs/model.md §2) [m]
constexpr double G = 8.08e10, mu = 0.15, N = 66.67e3;  // [Pa], [-], [N]
const geometry::KalkerCoefficients C = geometry::kalker_coefficients(patch.a / patch.b, 0.28);
const double Gab = G * patch.a * patch.b;
const double c = std::sqrt(patch.a * patch.b);

PatchForce law(const PatchCreepage& xi, double n = N) {
  return shen_hedrick_elkins(patch, G, C, xi, mu, n);
}
// creepage that gives a chosen u for a pure longitudinal creepage
double xi_x_for_u(double u) { return u * mu * N / (Gab * C.C11); }
}  // namespace

TEST(ShenHedrickElkins, SmallCreepageSlopesAreKalkers) {
  // at u ~ 1e-7 the first neglected term, u/3, is below 1e-7 relative
  const double xi = 1e-10, phi = 1e-8;
  EXPECT_NEAR(law({xi, 0, 0}).Fx / (-Gab * C.C11 * xi), 1.0, 1e-6);
  EXPECT_NEAR(law({0, xi, 0}).Fy / (-Gab * C.C22 * xi), 1.0, 1e-6);
  EXPECT_NEAR(law({0, 0, phi}).Fy / (-Gab * c * C.C23 * phi), 1.0, 1e-6);
  EXPECT_NEAR(law({0, 0, phi}).Mz / (-Gab * c * c * C.C33 * phi), 1.0, 1e-6);
}

TEST(ShenHedrickElkins, SaturatesAtMuNInTheLinearDirection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const PatchCreepage xi{0.05 * d(rng), 0.05 * d(rng), 20.0 * d(rng)};
    const PatchForce lin = kalker_linear(patch, G, C, xi);
    if (std::hypot(lin.Fx, lin.Fy) < 3.0 * mu * N) continue;
    const PatchForce f = law(xi);
    EXPECT_NEAR(std::hypot(f.Fx, f.Fy), mu * N, 1e-12 * mu * N);
    // same direction as the linear force
    EXPECT_NEAR(f.Fx * lin.Fy - f.Fy * lin.Fx, 0.0, 1e-9 * mu * N * std::hypot(lin.Fx, lin.Fy));
  }
}

TEST(ShenHedrickElkins, PublishedCubicAndC2AtSaturation) {
  auto F = [](double u) { return -law({xi_x_for_u(u), 0, 0}).Fx / (mu * N); };
  // F(1.5) = 1.5 - 0.75 + 0.125
  EXPECT_NEAR(F(1.5), 0.875, 1e-12);
  EXPECT_NEAR(F(3.0 - 1e-9), 1.0, 1e-12);
  EXPECT_NEAR(F(3.0 + 1e-9), 1.0, 1e-12);
  // zero slope on both sides of u = 3 (the cubic meets mu N with zero first derivative)
  const double h = 1e-4;
  EXPECT_NEAR((F(3.0) - F(3.0 - h)) / h, 0.0, 1e-4);
  EXPECT_NEAR((F(3.0 + h) - F(3.0)) / h, 0.0, 1e-12);
}

TEST(ShenHedrickElkins, OddContinuousAndLifted) {
  const PatchCreepage xi{2e-3, -1e-3, 0.4};
  law_checks::expect_odd([](const PatchCreepage& x) { return law(x); }, xi);
  // dense sweep of the lateral creepage through zero and saturation: the force moves by at
  // most its largest slope (Kalker's, G a b C22) times the step
  law_checks::expect_lipschitz_sweep([](double y) { return law({0, y, 0.4}).Fy; }, -0.01, 0.01, 1e-7,
                                  Gab * C.C22);
  const PatchForce lifted = law(xi, 0.0), negative = law(xi, -5.0);
  EXPECT_EQ(lifted.Fx, 0.0);
  EXPECT_EQ(lifted.Fy, 0.0);
  EXPECT_EQ(lifted.Mz, 0.0);
  EXPECT_EQ(negative.Fy, 0.0);
}
