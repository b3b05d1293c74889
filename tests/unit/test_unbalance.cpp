// Unbalance forces and normal loads (docs/model.md §1 and §5).
#include <gtest/gtest.h>

#include <cmath>

#include "wheelset/model/equations_of_motion.hpp"

using namespace wheelset;

namespace {
Model eccentric_model(double eL, double eR, double beta, double v = 25.0) {
  Parameters p;
  p.e_L = eL;
  p.e_R = eR;
  p.beta = beta;
  return make_model(p, v);
}
}  // namespace

TEST(Unbalance, MagnitudeIsMassTimesEccentricityTimesOmegaSquared) {
  const Model m = eccentric_model(0.2e-3, 0.4e-3, 0.3);
  const double Omega = 25.0 / 0.4572;
  EXPECT_NEAR(m.Omega, Omega, 1e-14 * Omega);
  EXPECT_NEAR(m.F_c[LEFT], 511.0 * 0.2e-3 * Omega * Omega, 1e-13 * m.F_c[LEFT]);  // about 305.6 N
  EXPECT_NEAR(m.F_c[RIGHT], 2.0 * m.F_c[LEFT], 1e-13 * m.F_c[RIGHT]);
  EXPECT_NEAR(m.F_c[LEFT], 305.6, 0.1);
  const State x = State::Zero();
  for (double t : {0.0, 0.0123, 0.05, 1.7}) {
    Forces f;
    evaluate_forces(m, x, t, FlangeBranch::Free, f);
    for (int j = 0; j < 2; ++j) {
      const double dN = f.wheel[j].N - m.p.N0;
      EXPECT_NEAR(std::hypot(f.wheel[j].Fcx, dN), m.F_c[j], 1e-9 * m.F_c[j]);
    }
  }
}

TEST(Unbalance, PhaseConvention) {
  const double beta = 60.0 * M_PI / 180.0;
  const Model m = eccentric_model(0.3e-3, 0.3e-3, beta);
  const State x = State::Zero();
  const double Fc = m.F_c[LEFT];
  Forces f;
  // t = 0: the left mass points down and presses the wheel on the rail
  evaluate_forces(m, x, 0.0, FlangeBranch::Free, f);
  EXPECT_DOUBLE_EQ(f.wheel[LEFT].N, m.p.N0 + Fc);
  EXPECT_NEAR(f.wheel[LEFT].Fcx, 0.0, 1e-12 * Fc);
  // the right mass lags by beta: N_R = N0 + Fc cos(beta), Fcx_R = -Fc sin(beta)
  EXPECT_NEAR(f.wheel[RIGHT].N, m.p.N0 + Fc * std::cos(beta), 1e-9 * Fc);
  EXPECT_NEAR(f.wheel[RIGHT].Fcx, -Fc * std::sin(beta), 1e-9 * Fc);
  // a quarter turn later (theta = pi/2) the left mass points forward-up in the
  // rotation sense: its force on the wheelset is -Fc longitudinally, N back to N0
  evaluate_forces(m, x, 0.5 * M_PI / m.Omega, FlangeBranch::Free, f);
  EXPECT_NEAR(f.wheel[LEFT].Fcx, -Fc, 1e-9 * Fc);
  EXPECT_NEAR(f.wheel[LEFT].N, m.p.N0, 1e-9 * Fc);
  // half a turn: the mass is on top and unloads the wheel
  evaluate_forces(m, x, M_PI / m.Omega, FlangeBranch::Free, f);
  EXPECT_NEAR(f.wheel[LEFT].N, m.p.N0 - Fc, 1e-9 * Fc);
}

TEST(Unbalance, LargeEccentricityAtHighSpeedLiftsTheWheel) {
  // N0 = m_w e Omega^2 at e = 3 mm needs Omega^2 = 66670/(511*0.003): v ~ 95.3 m/s
  const Model m = eccentric_model(3e-3, 0.0, 0.0, 100.0);
  State x = State::Zero();
  x[XDOT] = 0.01;  // a creepage that would give a creep force on a loaded wheel
  const Outputs o = evaluate_outputs(m, x, M_PI / m.Omega);
  EXPECT_TRUE(o.lifted[LEFT]);
  EXPECT_FALSE(o.lifted[RIGHT]);
  EXPECT_EQ(o.Fx[LEFT], 0.0);
  EXPECT_LT(o.Fx[RIGHT], 0.0);
  EXPECT_EQ(o.YQ[LEFT], 0.0);  // reported as 0 while lifted
}
