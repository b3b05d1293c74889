// Lyapunov exponents (analysis/lyapunov.hpp, Benettin with the variational equations)
// against the eigenvalues and Floquet multipliers computed independently of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "wheelset/analysis/continuation.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/lyapunov.hpp"
#include "wheelset/model/wheelset_model.hpp"

using namespace wheelset;

// Near the centred equilibrium (e = 0, v below v_cr) the exponents are the real parts of the
// eigenvalues; the motion is classified as an equilibrium.
TEST(StabilityLyapunov, EquilibriumExponentsAreEigenvalueRealParts) {
  const Parameters p;
  const double v = 60.0;
  const auto modes = eigenmodes(equilibrium_jacobian(p, v));
  LyapunovOptions o;
  o.transient = 0.0;
  o.duration = 50.0;
  State x0 = State::Zero();
  x0[Y] = 1e-9;  // linear regime: the creep law's cubic term is ~1e-7 of the linear one
  const LyapunovResult r = lyapunov_exponents(make_model(p, v), x0, o, false);
  ASSERT_TRUE(r.ok);
  // finite-time exponents converge like C/t with C of a few units (the tangent frame's
  // bounded transient): after 50 s 1 % of |Re(lambda)| = 9 /s
  std::printf("  largest %.6g 1/s, max Re(lambda) %.6g 1/s\n", r.largest, modes[0].lambda.real());
  EXPECT_NEAR(r.largest, modes[0].lambda.real(), 0.01 * std::abs(modes[0].lambda.real()));
  EXPECT_EQ(r.motion, MotionType::equilibrium);
}

// On the stable hunting cycle (e = 0, above v_cr) the largest exponent is the neutral one
// along the flow (0 within zero_tol) and the next equals ln|mu|/T of the cycle's largest
// non-trivial Floquet multiplier from the continuation.
TEST(StabilityLyapunov, HuntingCycleExponentsMatchFloquetMultipliers) {
  const Parameters p;
  const LinearCriticalSpeed lin = linear_critical_speed(p, 1.0, 400.0, 400, 1e-6);
  ContinuationOptions co;
  co.v_max = lin.v_cr + 12.0;
  const ContinuationResult c = continue_hunting_cycle(p, lin, co);
  ASSERT_TRUE(c.ok);
  const BranchPoint& b = c.branch.back();
  ASSERT_TRUE(b.stable);
  LyapunovOptions o;
  o.transient = 0.0;  // start on the cycle
  // the C/t convergence (C ~ 6 here, measured) needs 200 s for 1 % of |ln|mu|/T| = 3.2 /s
  o.duration = 200.0;
  const LyapunovResult r = lyapunov_exponents(make_model(p, b.speed), b.x0, o, false);
  ASSERT_TRUE(r.ok);
  const double second = std::log(b.floquet.max_modulus) / b.period;
  std::printf("  v = %.3f m/s: exponents %.4g, %.4g 1/s; Floquet ln|mu|/T = %.4g 1/s\n", b.speed, r.spectrum[0],
              r.spectrum[1], second);
  EXPECT_LT(std::abs(r.spectrum[0]), o.zero_tol);
  EXPECT_NEAR(r.spectrum[1], second, 0.02 * std::abs(second));
  EXPECT_EQ(r.motion, MotionType::periodic);
}
