// The integrator dispatcher (integrate/dispatch.hpp): each method run through it gives the
// same result, bit for bit, as its stepper driven directly; its step views report every
// step; the settings' conversion to the adaptive controls.
#include <gtest/gtest.h>

#include <vector>

#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/equations_of_motion.hpp"

using namespace wheelset;
using namespace wheelset::integrate;

namespace {

// Eccentric wheels started into flange contact: smooth stretches and switching events.
Model test_model() {
  Parameters p;
  p.e_L = 0.5e-3;
  p.e_R = 0.3e-3;
  p.beta = 0.7;
  return make_model(p, 40.0);
}
State start() {
  State x = State::Zero();
  x[Y] = 8e-3;
  x[YDOT] = 1.0;
  return x;
}

IntegratorSettings with_method(Method m) {
  IntegratorSettings s;
  s.method = m;
  s.dt = 2e-4;
  return s;
}

template <class Stepper>
void expect_fixed_identical(Method method) {
  const Model m = test_model();
  const IntegratorSettings s = with_method(method);
  State direct = start(), through = start();
  WheelsetSystem sys_a(m), sys_b(m);
  Stepper stepper;
  std::vector<double> t_direct, t_through;
  const Statistics a = integrate_fixed(stepper, sys_a, direct, 0.0, 0.3, s.dt, [&](double t, const State&) {
    t_direct.push_back(t);
    return true;
  });
  t_through.push_back(0.0);
  const Statistics b = integrate_with(s, sys_b, through, 0.0, 0.3, [&](const auto& step) {
    EXPECT_FALSE(has_dense_output<decltype(step)>);
    EXPECT_EQ(step.t_begin(), t_through.back());
    t_through.push_back(step.t_end());
    return true;
  });
  for (int i = 0; i < state_size; ++i) EXPECT_EQ(direct[i], through[i]) << to_string(method) << " component " << i;
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
  EXPECT_EQ(t_direct, t_through);
}

}  // namespace

TEST(Dispatch, EulerThroughDispatcherIsBitwiseTheStepper) { expect_fixed_identical<Euler<State>>(Method::Euler); }

TEST(Dispatch, Rk4ThroughDispatcherIsBitwiseTheStepper) { expect_fixed_identical<RungeKutta4<State>>(Method::RK4); }

TEST(Dispatch, Dopri5ThroughDispatcherIsBitwiseTheStepper) {
  const Model m = test_model();
  IntegratorSettings s = with_method(Method::DormandPrince);
  s.rtol = 1e-9;
  s.atol = 1e-12;
  State direct = start(), through = start();
  WheelsetSystem sys_a(m), sys_b(m);
  DormandPrince54<State> dp;
  AdaptiveOptions o;
  o.rtol = s.rtol;
  o.atol = s.atol;
  o.h_max = s.max_step;
  std::vector<double> h_direct, h_through;
  const Statistics a = integrate_adaptive(dp, sys_a, direct, 0.0, 0.5, o, [&](const DormandPrince54<State>& step) {
    h_direct.push_back(step.step_size());
    return true;
  });
  const Statistics b = integrate_with(s, sys_b, through, 0.0, 0.5, [&](const auto& step) {
    EXPECT_TRUE(has_dense_output<decltype(step)>);
    h_through.push_back(step.step_size());
    return true;
  });
  for (int i = 0; i < state_size; ++i) EXPECT_EQ(direct[i], through[i]) << "component " << i;
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.rejected, b.rejected);
  EXPECT_EQ(a.events, b.events);
  EXPECT_GT(b.events, 0);  // the run does cross the flange surfaces
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
  EXPECT_EQ(h_direct, h_through);
}

TEST(Dispatch, AdaptiveOptionsFromSettings) {
  IntegratorSettings s = dopri5_settings(1e-7, 1e-11, 1e-3);
  AdaptiveOptions a = adaptive_options(s);
  EXPECT_EQ(a.rtol, 1e-7);
  EXPECT_EQ(a.atol, 1e-11);
  EXPECT_EQ(a.h_max, 1e-3);
  EXPECT_EQ(a.h_initial, 0.0);  // chosen by the driver
  EXPECT_TRUE(a.adaptive);
  EXPECT_TRUE(a.locate_events);
  s.dt = 5e-5;
  s.dt_given = true;
  EXPECT_EQ(adaptive_options(s).h_initial, 5e-5);
  s.dt_given = false;
  s.adaptive = false;
  a = adaptive_options(s);
  EXPECT_EQ(a.h_initial, 5e-5);  // a constant step is dt
  EXPECT_FALSE(a.adaptive);
}

TEST(Dispatch, ObserverStopsTheRunWithEveryMethod) {
  const Model m = test_model();
  for (Method method : {Method::Euler, Method::RK4, Method::DormandPrince}) {
    WheelsetSystem sys(m);
    State x = start();
    int n = 0;
    const Statistics st = integrate_with(with_method(method), sys, x, 0.0, 1.0, [&](const auto&) { return ++n < 5; });
    EXPECT_EQ(st.stop, Stop::Observer) << to_string(method);
    EXPECT_EQ(n, 5);
    EXPECT_EQ(st.accepted, 5);
  }
}

TEST(Dispatch, FixedStepViewInterpolatesBetweenItsEnds) {
  Eigen::Vector2d a(1.0, -2.0), b(3.0, 2.0), out;
  const FixedStep<Eigen::Vector2d> step(1.0, 1.5, a, b);
  EXPECT_EQ(step.step_size(), 0.5);
  step.dense(1.25, out);
  EXPECT_EQ(out[0], 2.0);
  EXPECT_EQ(out[1], 0.0);
}
