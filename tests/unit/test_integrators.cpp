// Integrators (include/wheelset/integrate): convergence order, event location across the
// flange kink, dense output, error control, and an allocation-free step loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <new>
#include <string>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/euler.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/model/equations_of_motion.hpp"

// Counts every heap allocation of this test program, to prove that the step loop makes none.
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace wheelset;
using namespace wheelset::integrate;

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Smooth case: eccentric wheels, small lateral offset (no flange contact).
Model smooth_model() {
  Parameters p;
  p.e_L = 0.3e-3;
  p.e_R = 0.2e-3;
  p.beta = 1.0;
  return make_model(p, 25.0);
}
State smooth_start() {
  State x = State::Zero();
  x[Y] = 1e-3;
  x[PSI] = 1e-4;
  return x;
}

template <class Stepper>
State fixed_run(const Model& m, State x, double t1, double h) {
  Stepper st;
  WheelsetSystem sys(m);
  integrate_fixed(st, sys, x, 0.0, t1, h, [](double, const State&) { return true; });
  return x;
}

State dopri_run(const Model& m, State x, double t1, AdaptiveOptions opt, Statistics* stats = nullptr) {
  DormandPrince54<State> dp;
  WheelsetSystem sys(m);
  const Statistics s = integrate_adaptive(dp, sys, x, 0.0, t1, opt, [](const DormandPrince54<State>&) { return true; });
  if (stats) *stats = s;
  return x;
}

State reference(const Model& m, const State& x0, double t1) {
  AdaptiveOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-17;
  return dopri_run(m, x0, t1, o);
}

// Error in the scaled max norm: each component relative to its size in the reference.
double error(const State& x, const State& ref, const State& scale) {
  return (x - ref).cwiseQuotient(scale).cwiseAbs().maxCoeff();
}

State scale_of(const State& ref) {
  State s = ref.cwiseAbs();
  for (int i = 0; i < state_size; ++i) s[i] = std::max(s[i], 1e-12);
  return s;
}

}  // namespace

TEST(Integrators, RungeKutta4IsFourthOrder) {
  const Model m = smooth_model();
  const double t1 = 0.2;
  const State ref = reference(m, smooth_start(), t1);
  const State sc = scale_of(ref);
  // steps well inside the asymptotic range (|h*lambda| <= 0.1 for the fastest creep mode
  // of ~900 1/s) and far above round-off
  const double e1 = error(fixed_run<RungeKutta4<State>>(m, smooth_start(), t1, 1e-4), ref, sc);
  const double e2 = error(fixed_run<RungeKutta4<State>>(m, smooth_start(), t1, 5e-5), ref, sc);
  const double e3 = error(fixed_run<RungeKutta4<State>>(m, smooth_start(), t1, 2.5e-5), ref, sc);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  RecordProperty("rk4_order", fmt(p2));
  EXPECT_NEAR(p1, 4.0, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(p2, 4.0, 0.3) << e2 << " " << e3;
}

TEST(Integrators, EulerIsFirstOrder) {
  const Model m = smooth_model();
  const double t1 = 0.2;
  const State ref = reference(m, smooth_start(), t1);
  const State sc = scale_of(ref);
  const double e1 = error(fixed_run<Euler<State>>(m, smooth_start(), t1, 2e-5), ref, sc);
  const double e2 = error(fixed_run<Euler<State>>(m, smooth_start(), t1, 1e-5), ref, sc);
  const double e3 = error(fixed_run<Euler<State>>(m, smooth_start(), t1, 5e-6), ref, sc);
  RecordProperty("euler_order", fmt(std::log2(e2 / e3)));
  EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 1.0, 0.1);
}

namespace {
// A release into flange contact: the wheelset starts at 8 mm moving outwards, hits the
// flange (y = delta) and is pushed back out of contact within the interval.
Model flange_model() { return make_model(Parameters{}, 30.0); }
State flange_start() {
  State x = State::Zero();
  x[Y] = 8e-3;
  x[YDOT] = 0.5;
  return x;
}
double dopri_fixed_error(double h, bool events, const State& ref, const State& sc, long* nev = nullptr) {
  AdaptiveOptions o;
  o.adaptive = false;
  o.h_initial = h;
  o.locate_events = events;
  Statistics st;
  const State x = dopri_run(flange_model(), flange_start(), 0.1, o, &st);
  if (nev) *nev = st.events;
  return error(x, ref, sc);
}
}  // namespace

TEST(Integrators, DormandPrinceKeepsItsOrderAcrossFlangeContact) {
  const double t1 = 0.1;
  const State ref = reference(flange_model(), flange_start(), t1);
  const State sc = scale_of(ref);
  long events = 0;
  const double e1 = dopri_fixed_error(4e-4, true, ref, sc, &events);
  const double e2 = dopri_fixed_error(2e-4, true, ref, sc);
  const double e3 = dopri_fixed_error(1e-4, true, ref, sc);
  EXPECT_EQ(events, 2);  // into and out of contact
  const double p = std::log2(e2 / e3);
  RecordProperty("dopri_order_with_events", fmt(p));
  EXPECT_GE(std::log2(e1 / e2), 4.5) << e1 << " " << e2;
  EXPECT_GE(p, 4.5) << e2 << " " << e3;
  // Without event location the kink costs the order (stages straddle y = delta): this is
  // what the test would see if the location were broken.
  const double n1 = dopri_fixed_error(2e-4, false, ref, sc);
  const double n2 = dopri_fixed_error(1e-4, false, ref, sc);
  RecordProperty("dopri_order_without_events", fmt(std::log2(n1 / n2)));
  EXPECT_LT(std::log2(n1 / n2), 3.5);
  EXPECT_GT(n2, 10 * e3);
}

TEST(Integrators, AdaptiveErrorFollowsTheTolerance) {
  const Model m = flange_model();
  const double t1 = 0.3;
  const State ref = reference(m, flange_start(), t1);
  const State sc = scale_of(ref);
  double prev = 1.0;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    AdaptiveOptions o;
    o.rtol = rtol;
    o.atol = rtol * 1e-3;
    const double e = error(dopri_run(m, flange_start(), t1, o), ref, sc);
    // global error stays within a modest multiple of the local tolerance
    EXPECT_LT(e, 100 * rtol) << "rtol " << rtol;
    EXPECT_LT(e, prev);
    prev = e;
  }
}

TEST(Integrators, DenseOutputMatchesDirectIntegration) {
  // The dense output at 70 % of a step, against a tight solve from t = 0 to that time.
  const Model m = smooth_model();
  AdaptiveOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  DormandPrince54<State> dp;
  WheelsetSystem sys(m);
  State x = smooth_start();
  std::vector<std::pair<double, State>> samples;
  integrate_adaptive(dp, sys, x, 0.0, 0.2, o, [&](const DormandPrince54<State>& step) {
    const double t = 0.3 * step.t_begin() + 0.7 * step.t_end();
    State xd;
    step.dense(t, xd);
    if (samples.size() < 40) samples.push_back({t, xd});
    return true;
  });
  double worst = 0;
  for (const auto& [t, xd] : samples) {
    const State xt = reference(m, smooth_start(), t);
    worst = std::max(worst, error(xd, xt, scale_of(xt)));
  }
  // rtol = 1e-10 per step; the global error plus the 4th-order interpolation error stay
  // within a few hundred tolerances
  EXPECT_LT(worst, 1e-7);
  RecordProperty("dense_output_error", fmt(worst));
}

TEST(Integrators, StepLoopAllocatesNothing) {
  const Model m = flange_model();
  WheelsetSystem sys(m);
  AdaptiveOptions o;
  o.rtol = 1e-9;
  {
    DormandPrince54<State> dp;
    State x = flange_start();
    long steps = 0;
    const long before = g_allocations.load();
    const Statistics st = integrate_adaptive(dp, sys, x, 0.0, 0.5, o, [&](const DormandPrince54<State>&) {
      ++steps;
      return true;
    });
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_GT(st.events, 0);
    EXPECT_GT(steps, 100);
  }
  {
    RungeKutta4<State> rk;
    WheelsetSystem s2(m);
    State x = flange_start();
    const long before = g_allocations.load();
    integrate_fixed(rk, s2, x, 0.0, 0.5, 1e-4, [](double, const State&) { return true; });
    EXPECT_EQ(g_allocations.load() - before, 0);
  }
}

TEST(Integrators, ReportsNonFiniteStateAndStepUnderflow) {
  // A system that blows up in finite time: x' = x^2 from x = 1 (x = 1/(1-t)).
  struct Blowup {
    void operator()(const Eigen::Matrix<double, 1, 1>& x, Eigen::Matrix<double, 1, 1>& d, double) const {
      d[0] = x[0] * x[0];
    }
  };
  Blowup sys;
  Eigen::Matrix<double, 1, 1> x;
  x[0] = 1.0;
  DormandPrince54<Eigen::Matrix<double, 1, 1>> dp;
  AdaptiveOptions o;
  const Statistics st = integrate_adaptive(dp, sys, x, 0.0, 2.0, o, [](const auto&) { return true; });
  EXPECT_NE(st.stop, Stop::Completed);
  EXPECT_LT(st.t, 1.0 + 1e-6);
  x[0] = 1.0;
  RungeKutta4<Eigen::Matrix<double, 1, 1>> rk;
  const Statistics s2 = integrate_fixed(rk, sys, x, 0.0, 2.0, 0.01, [](double, const auto&) { return true; });
  EXPECT_EQ(s2.stop, Stop::NonFinite);
}
