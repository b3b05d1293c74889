// Polach's creep force model with falling friction (docs/model.md §13.4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_law_checks.hpp"
#include "wheelset/model/contact/kalker_linear.hpp"
#include "wheelset/model/contact/polach.hpp"

using namespace wheelset;

namespace {
// Polach's locomotive case: wheel radius 625 mm, Q = 106.7 kN, V = 10 m/s, a/b = 0.5. The
// patch is the Hertz ellipse of a/b = 0.5 under Q for the wheel's rolling curvature
// 1/(2 R) = 0.8 1/m with G = 81 GPa, nu = 0.28 (docs/model.md §13.4): a = 6.33 mm,
// b = 12.66 mm.
const Patch patch{6.329e-3, 12.66e-3};
constexpr double G = 8.1e10, Q = 106.7e3, V = 10.0;  // [Pa], [N], [m/s]
const geometry::KalkerCoefficients C = geometry::kalker_coefficients(patch.a / patch.b, 0.28);
const double Gab = G * patch.a * patch.b;
const double c = std::sqrt(patch.a * patch.b);
constexpr PolachParameters no_reduction{0.4, 1.0, 1.0, 1.0, 0.0};  // constant mu, kA = kS = 1

PatchForce law(const PatchCreepage& xi, const PolachParameters& p, double speed = V) {
  return polach(patch, G, C, xi, Q, speed, p);
}
}  // namespace

TEST(Polach, ParameterSets) {
  constexpr PolachParameters dry = polach_dry(), wet = polach_wet();
  EXPECT_EQ(dry.mu0, 0.55);
  EXPECT_EQ(dry.kA, 1.00);
  EXPECT_EQ(dry.kS, 0.40);
  EXPECT_EQ(dry.A, 0.40);
  EXPECT_EQ(dry.B, 0.60);
  EXPECT_EQ(wet.mu0, 0.30);
  EXPECT_EQ(wet.kA, 0.30);
  EXPECT_EQ(wet.kS, 0.10);
  EXPECT_EQ(wet.A, 0.40);
  EXPECT_EQ(wet.B, 0.20);
}

TEST(Polach, SmallSlipSlopeIsKalkersScaledByTheMeanReduction) {
  // eps -> 0: F -> 2 Q mu / pi (kA + kS) eps = (kA + kS)/2 G a b C_jj s. Without reduction
  // (kA = kS = 1) that is Kalker's slope; at s = 1e-10 the first neglected term is eps^2
  // ~ 1e-12 and the friction falls by B V s ~ 1e-9, so 1e-6 holds.
  const double s = 1e-10, phi = 1e-8;
  EXPECT_NEAR(law({s, 0, 0}, no_reduction).Fx / (-Gab * C.C11 * s), 1.0, 1e-6);
  EXPECT_NEAR(law({0, s, 0}, no_reduction).Fy / (-Gab * C.C22 * s), 1.0, 1e-6);
  for (const PolachParameters& p : {polach_dry(), polach_wet()}) {
    const double mean = 0.5 * (p.kA + p.kS);
    EXPECT_NEAR(law({s, 0, 0}, p).Fx / (-mean * Gab * C.C11 * s), 1.0, 1e-6);
    EXPECT_NEAR(law({0, s, 0}, p).Fy / (-mean * Gab * C.C22 * s), 1.0, 1e-6);
    // the spin term carries no reduction factor: Kalker's -G c^3 C23 phi
    EXPECT_NEAR(law({0, 0, phi}, p).Fy / (-Gab * c * C.C23 * phi), 1.0, 1e-6);
    EXPECT_EQ(law({0, 0, phi}, p).Mz, 0.0);
  }
}

TEST(Polach, LargeSlipCarriesTheFallenFriction) {
  // w = V s -> infinity: mu -> A mu0, and F -> Q mu as eps -> infinity; at s = 10, V = 10
  // exp(-B w) < 1e-26 and the remainder of the arctangent is 2/(pi kS eps) < 1e-3.
  for (const PolachParameters& p : {polach_dry(), polach_wet()}) {
    const PatchForce f = law({10.0, 0, 0}, p);
    EXPECT_NEAR(-f.Fx / (p.A * p.mu0 * Q), 1.0, 1e-3);
    // at zero speed the friction does not fall: F -> mu0 Q
    const PatchForce still = law({10.0, 0, 0}, p, 0.0);
    EXPECT_NEAR(-still.Fx / (p.mu0 * Q), 1.0, 1e-3);
    // and the force never exceeds mu(w) Q on the way (kS <= kA <= 1)
    for (double s = 1e-4; s < 1.0; s *= 1.1) {
      const double mu = p.mu0 * ((1 - p.A) * std::exp(-p.B * V * s) + p.A);
      EXPECT_LE(-law({s, 0, 0}, p).Fx, mu * Q * (1 + 1e-12)) << s;
    }
  }
}

TEST(Polach, FrictionFallsWithTheSlipVelocity) {
  // Deep in saturation the force follows mu(w) = mu0 ((1-A) exp(-B w) + A). At s = 2 the
  // gradient eps exceeds 1000, so the arctangent's remainder 2/(pi kS eps) is below 1.6e-3
  // at either speed and cancels to below 1e-3 in the ratio; w = 1 and 4 m/s span a fall of
  // the friction by 38 %.
  const PolachParameters p = polach_dry();
  const double s = 2.0;
  auto mu = [&](double speed) { return p.mu0 * ((1 - p.A) * std::exp(-p.B * speed * s) + p.A); };
  const double F_slow = -law({s, 0, 0}, p, 0.5).Fx, F_fast = -law({s, 0, 0}, p, 2.0).Fx;
  EXPECT_NEAR((F_fast / F_slow) / (mu(2.0) / mu(0.5)), 1.0, 1e-3);
  EXPECT_LT(F_fast, 0.7 * F_slow);
}

TEST(Polach, OddContinuousAndLifted) {
  const PatchCreepage xi{0.01, -0.004, 0.3};
  for (const PolachParameters& p : {polach_dry(), polach_wet()}) {
    // hypot and the spin's branch are symmetric, the sums may differ in the last bit
    law_checks::expect_odd([&](const PatchCreepage& x) { return law(x, p); }, xi, 1e-15);
    // dense sweep over the locomotive's creepage range, through zero: the force moves by at
    // most its initial slope (the largest, (kA + kS)/2 G a b C11) times the step
    law_checks::expect_lipschitz_sweep([&](double x) { return law({x, 0, 0}, p).Fx; }, -0.25, 0.25,
                                    2.5e-6, 0.5 * (p.kA + p.kS) * Gab * C.C11);
    const PatchForce lifted = polach(patch, G, C, xi, 0.0, V, p);
    EXPECT_EQ(lifted.Fx, 0.0);
    EXPECT_EQ(lifted.Fy, 0.0);
  }
}

TEST(Polach, LocomotiveCurvePeaksAtLowCreepage) {
  // Polach's locomotive case over creepage 0-25 %: with falling friction the adhesion peaks
  // and falls. The peak values are this tool's (docs/model.md §13.4 lists them); what is
  // checked here is the shape: one maximum inside (0, 25 %), and a fall to the end.
  for (const PolachParameters& p : {polach_dry(), polach_wet()}) {
    double best = 0.0, s_best = 0.0;
    for (double s = 1e-4; s <= 0.25; s += 1e-4) {
      const double f = -law({s, 0, 0}, p).Fx / Q;
      if (f > best) best = f, s_best = s;
    }
    RecordProperty(p.mu0 > 0.5 ? "dry_peak" : "wet_peak", std::to_string(best));
    RecordProperty(p.mu0 > 0.5 ? "dry_peak_creepage" : "wet_peak_creepage", std::to_string(s_best));
    EXPECT_GT(s_best, 1e-3);
    EXPECT_LT(s_best, 0.1);
    EXPECT_LT(best, p.mu0);
    EXPECT_LT(-law({0.25, 0, 0}, p).Fx / Q, 0.9 * best);
  }
}
