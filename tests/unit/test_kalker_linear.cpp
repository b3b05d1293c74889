// Kalker's linear theory of one patch (docs/model.md §13.2).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wheelset/model/contact/kalker_linear.hpp"

using namespace wheelset;

namespace {
const Patch patch{6.578e-3, 3.934e-3};  // the paper's patch (docs/model.md §2) [m]
constexpr double G = 8.08e10;           // [Pa]
const geometry::KalkerCoefficients C = geometry::kalker_coefficients(patch.a / patch.b, 0.28);
const double Gab = G * patch.a * patch.b;
const double c = std::sqrt(patch.a * patch.b);
}  // namespace

TEST(KalkerLinear, CoefficientsOfEachCreepage) {
  const double xi = 1e-3, phi = 0.2;
  const PatchForce fx = kalker_linear(patch, G, C, {xi, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(fx.Fx, -Gab * C.C11 * xi);
  EXPECT_EQ(fx.Fy, 0.0);
  EXPECT_EQ(fx.Mz, 0.0);
  const PatchForce fy = kalker_linear(patch, G, C, {0.0, xi, 0.0});
  EXPECT_DOUBLE_EQ(fy.Fy, -Gab * C.C22 * xi);
  EXPECT_DOUBLE_EQ(fy.Mz, Gab * c * C.C23 * xi);
  const PatchForce fs = kalker_linear(patch, G, C, {0.0, 0.0, phi});
  EXPECT_DOUBLE_EQ(fs.Fy, -Gab * c * C.C23 * phi);
  EXPECT_DOUBLE_EQ(fs.Mz, -Gab * c * c * C.C33 * phi);
  EXPECT_EQ(fs.Fx, 0.0);
}

TEST(KalkerLinear, CouplingIsAntisymmetricSoTheLawOnlyDissipates) {
  // The lateral-spin coupling enters Fy and Mz with opposite signs (Kalker's C32 = -C23),
  // so the power F . xi = -G c^2 (C11 xi_x^2 + C22 xi_y^2 + c^2 C33 phi^2) is negative for
  // every creepage: the coupling carries no power.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const PatchCreepage xi{1e-3 * d(rng), 1e-3 * d(rng), 0.5 * d(rng)};
    const PatchForce f = kalker_linear(patch, G, C, xi);
    const double power = f.Fx * xi.xi_x + f.Fy * xi.xi_y + f.Mz * xi.phi;
    const double expected = -Gab * (C.C11 * xi.xi_x * xi.xi_x + C.C22 * xi.xi_y * xi.xi_y +
                                    c * c * C.C33 * xi.phi * xi.phi);
    EXPECT_NEAR(power, expected, 1e-12 * std::fabs(expected));
    EXPECT_LT(power, 0.0);
  }
}

TEST(KalkerLinear, OddAndLinear) {
  const PatchCreepage xi{3e-4, -2e-4, 0.3};
  const PatchForce f = kalker_linear(patch, G, C, xi);
  const PatchForce m = kalker_linear(patch, G, C, {-xi.xi_x, -xi.xi_y, -xi.phi});
  EXPECT_EQ(m.Fx, -f.Fx);
  EXPECT_EQ(m.Fy, -f.Fy);
  EXPECT_EQ(m.Mz, -f.Mz);
  const PatchForce d = kalker_linear(patch, G, C, {2 * xi.xi_x, 2 * xi.xi_y, 2 * xi.phi});
  EXPECT_NEAR(d.Fy, 2 * f.Fy, 1e-12 * std::fabs(f.Fy));
  EXPECT_NEAR(d.Mz, 2 * f.Mz, 1e-12 * std::fabs(f.Mz));
}

TEST(KalkerLinear, ScalesWithThePatch) {
  // Fx, Fy from creepage ~ a b; Fy from spin and Mz from xi_y ~ (a b)^(3/2); Mz from spin
  // ~ (a b)^2, at fixed a/b (same coefficients)
  const Patch twice{2 * patch.a, 2 * patch.b};
  const PatchForce f1 = kalker_linear(patch, G, C, {1e-3, 0.0, 0.0});
  const PatchForce f2 = kalker_linear(twice, G, C, {1e-3, 0.0, 0.0});
  EXPECT_NEAR(f2.Fx / f1.Fx, 4.0, 1e-12);
  const PatchForce s1 = kalker_linear(patch, G, C, {0.0, 0.0, 0.1});
  const PatchForce s2 = kalker_linear(twice, G, C, {0.0, 0.0, 0.1});
  EXPECT_NEAR(s2.Fy / s1.Fy, 8.0, 1e-12);
  EXPECT_NEAR(s2.Mz / s1.Mz, 16.0, 1e-12);
}
