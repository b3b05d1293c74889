// Equations of motion (docs/model.md §7): equilibrium, symmetry, analytic limits.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/config/scenario.hpp"

using namespace wheelset;

namespace {

struct Trajectory {
  std::vector<double> t;
  std::vector<State> x;
};

Trajectory run(const Scenario& s) {
  Trajectory tr;
  const RunSummary r = simulate(s, [&](double t, const State& x, const Outputs&) {
    tr.t.push_back(t);
    tr.x.push_back(x);
  });
  EXPECT_EQ(r.status, RunStatus::Completed);
  return tr;
}

Scenario tight_dopri(double duration) {
  Scenario s;
  s.duration = duration;
  s.integrator.method = Method::DormandPrince;
  s.integrator.rtol = 1e-10;
  s.integrator.atol = 1e-14;
  s.output_interval = 1e-3;
  return s;
}

}  // namespace

TEST(EquationsOfMotion, RestIsAnEquilibriumWithoutEccentricity) {
  const Model m = make_model(Parameters{}, 40.0);
  State dxdt;
  for (double t : {0.0, 0.3, 12.0}) {
    rhs(m, State::Zero(), t, FlangeBranch::Free, dxdt);
    EXPECT_EQ(dxdt.norm(), 0.0);
  }
  Scenario s = tight_dopri(2.0);
  s.speed = 40.0;
  const Trajectory tr = run(s);
  for (const State& x : tr.x) EXPECT_EQ(x.norm(), 0.0);
}

TEST(EquationsOfMotion, MirrorSymmetryWithoutEccentricity) {
  // y -> -y, psi -> -psi (and their rates) is a symmetry of the e = 0 model: the mirrored
  // start must give the mirrored trajectory to round-off, also through flange contact.
  Scenario a = tight_dopri(1.0);
  a.speed = 30.0;
  a.initial << 1e-5, 0.012, 1e-3, 0.0, 0.05, -0.02;
  Scenario b = a;
  b.initial[Y] = -a.initial[Y];
  b.initial[PSI] = -a.initial[PSI];
  b.initial[YDOT] = -a.initial[YDOT];
  b.initial[PSIDOT] = -a.initial[PSIDOT];
  const Trajectory ta = run(a), tb = run(b);
  ASSERT_EQ(ta.x.size(), tb.x.size());
  const double mirror[state_size] = {1, -1, -1, 1, -1, -1};
  State scale = State::Zero();
  for (const State& x : ta.x) scale = scale.cwiseMax(x.cwiseAbs());
  for (std::size_t k = 0; k < ta.x.size(); ++k)
    for (int i = 0; i < state_size; ++i)
      EXPECT_NEAR(tb.x[k][i], mirror[i] * ta.x[k][i], 1e-13 * scale[i]) << "t=" << ta.t[k] << " i=" << i;
}

TEST(EquationsOfMotion, InPhaseEccentricityExcitesOnlyTheLongitudinalMotion) {
  // e_L = e_R, beta = 0: both wheels see identical forces, so lateral and yaw stay exactly 0.
  Scenario s = tight_dopri(1.0);
  s.parameters.e_L = s.parameters.e_R = 0.5e-3;
  const Trajectory tr = run(s);
  for (const State& x : tr.x) {
    EXPECT_EQ(x[Y], 0.0);
    EXPECT_EQ(x[PSI], 0.0);
    EXPECT_EQ(x[YDOT], 0.0);
    EXPECT_EQ(x[PSIDOT], 0.0);
  }
}

TEST(EquationsOfMotion, LongitudinalAmplitudeMatchesLinearFrequencyResponse) {
  // Small in-phase GPE: m x'' + (2 k_x + 2 f_x / v) x' + 2 s_x x = -2 F_c sin(Omega t),
  // with f_x = G pi a b / h1 (creep law linearised, docs/model.md §4). The nonlinear
  // creep term is u/3 ~ 2e-4 relative here, inside the 0.5 %.
  Parameters p;
  p.e_L = p.e_R = 0.01e-3;
  const double v = 25.0;
  const Model m = make_model(p, v);
  const double f_x = p.G * M_PI * p.a * p.b / p.h1;
  const double W = m.Omega;
  const std::complex<double> H(2 * p.s_x - m.m * W * W, W * (2 * p.k_x + 2 * f_x / v));
  const double X_linear = 2 * m.F_c[LEFT] / std::abs(H);

  // RK4 with a step dividing the rotation period; Fourier coefficient at Omega over the
  // last 10 periods (trapezoid rule: exact for a periodic band-limited signal).
  const int per_period = 2000;
  const double T = 2 * M_PI / W, h = T / per_period;
  integrate::RungeKutta4<State> rk4;
  WheelsetSystem sys(m);
  State x = State::Zero();
  std::complex<double> c(0, 0);
  long i = 0;
  integrate::integrate_fixed(rk4, sys, x, 0.0, 30 * T, h, [&](double t, const State& xs) {
    if (i >= 20L * per_period && i < 30L * per_period) c += xs[X] * std::exp(std::complex<double>(0, -W * t));
    ++i;
    return true;
  });
  const double X_sim = 2.0 * std::abs(c) / (10.0 * per_period);
  EXPECT_NEAR(X_sim / X_linear, 1.0, 5e-3) << "X_sim=" << X_sim << " X_linear=" << X_linear;
}

TEST(EquationsOfMotion, KinematicHuntingWavelengthIsKlingels) {
  // No suspension (1e-9 N/m, 0 damping: zero to the force resolution) and creep
  // coefficients 1000x the default: the wheelset rolls without slip and its lateral motion
  // has Klingel's wavelength 2 pi sqrt(b0 r0 / lambda) = 16.08 m. Inertia corrections are
  // O(m v^2 / f) ~ 1e-5 relative here; the issue asks for 1 %.
  Scenario s;
  s.parameters.s_x = s.parameters.s_y = 1e-9;
  s.parameters.k_x = s.parameters.k_y = 0.0;
  s.parameters.G *= 1000.0;
  s.parameters.mu = 100.0;
  s.speed = 20.0;
  s.duration = 3.0;
  s.initial[Y] = 1e-3;
  s.integrator.rtol = 1e-9;
  s.integrator.atol = 1e-14;
  s.output_interval = 1e-4;
  std::vector<double> up;  // upward zero crossings of y
  double t_prev = 0, y_prev = 0;
  bool first = true;
  const RunSummary r = simulate(s, [&](double t, const State& x, const Outputs&) {
    if (!first && y_prev < 0 && x[Y] >= 0) up.push_back(t_prev + (t - t_prev) * (-y_prev) / (x[Y] - y_prev));
    first = false;
    t_prev = t;
    y_prev = x[Y];
  });
  ASSERT_EQ(r.status, RunStatus::Completed);
  ASSERT_GE(up.size(), 3u);
  ASSERT_LT(r.envelope.max_abs_y, s.parameters.delta);  // stayed clear of the flange (linear regime)
  const double period = (up.back() - up.front()) / double(up.size() - 1);
  const double wavelength = s.speed * period;
  const Parameters& p = s.parameters;
  const double klingel = 2 * M_PI * std::sqrt(p.b0 * p.r0 / p.lambda);
  EXPECT_NEAR(wavelength / klingel, 1.0, 0.01) << "wavelength " << wavelength << " m, Klingel " << klingel;
  RecordProperty("wavelength_m", std::to_string(wavelength));
}

TEST(EquationsOfMotion, DerivedOutputsAreConsistent) {
  Parameters p;
  p.e_L = 0.4e-3;
  p.e_R = 0.1e-3;
  p.beta = 1.0;
  const Model m = make_model(p, 30.0);
  State x;
  x << 1e-5, 0.0105, 2e-3, 1e-3, 0.03, -0.01;  // in left flange contact
  const Outputs o = evaluate_outputs(m, x, 0.37);
  EXPECT_DOUBLE_EQ(o.F_flange, -p.k0 * (x[Y] - p.delta));
  EXPECT_DOUBLE_EQ(o.Y[LEFT], o.Fy[LEFT] + o.F_flange);
  EXPECT_DOUBLE_EQ(o.Y[RIGHT], o.Fy[RIGHT]);
  EXPECT_DOUBLE_EQ(o.SumY, o.Y[LEFT] + o.Y[RIGHT]);
  EXPECT_DOUBLE_EQ(o.YQ[LEFT], o.Y[LEFT] / o.N[LEFT]);
  for (int j = 0; j < 2; ++j) EXPECT_GE(o.P[j], 0.0);  // friction only dissipates
  State dxdt;
  rhs(m, x, 0.37, FlangeBranch::Left, dxdt);
  EXPECT_DOUBLE_EQ(o.yddot, dxdt[YDOT]);
}

TEST(EquationsOfMotion, LeftMassPhaseIsATimeShiftOfTheUnbalance) {
  // sigma_L turns both masses on the wheel (docs/model.md §5): on round wheels, where the
  // contact angle plays no part, the right-hand side with sigma_L at time t equals the one
  // with sigma_L = 0 at t + sigma_L / Omega (to round-off of the shifted angle), and the
  // wheelset system's cached sin/cos agree with std::sin/cos to a few ulp.
  Parameters p;
  p.e_L = 0.4e-3;
  p.e_R = 0.3e-3;
  p.beta = 0.8;
  const Model m0 = make_model(p, 30.0);
  p.sigma_L = 1.3;
  const Model ms = make_model(p, 30.0);
  State x;
  x << 1e-4, 2e-3, -1e-4, 1e-3, -2e-3, 5e-3;
  WheelsetSystem sys(ms);
  for (double t : {0.0, 0.011, 0.3}) {
    State a, b, c;
    rhs(ms, x, t, FlangeBranch::Free, a);
    rhs(m0, x, t + 1.3 / m0.Omega, FlangeBranch::Free, b);
    sys(x, c, t);
    for (int i = 0; i < state_size; ++i) {
      EXPECT_NEAR(a[i], b[i], 1e-9 * (std::abs(a[i]) + 1.0)) << "component " << i << " t " << t;
      EXPECT_NEAR(a[i], c[i], 1e-12 * (std::abs(a[i]) + 1.0)) << "component " << i << " t " << t;
    }
  }
}
