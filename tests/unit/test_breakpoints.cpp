// Time breakpoints of the adaptive integrator (integrate/adaptive.hpp, docs/model.md §25):
// steps land exactly on them, resume with the controller's step, work with located events
// and with a breakpoint at the end time, and a right-hand side with kinks in t integrates
// to its tolerance with far fewer rejections than without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "wheelset/integrate/adaptive.hpp"

using namespace wheelset::integrate;

namespace {

constexpr double pi = std::numbers::pi;

using Vec1 = Eigen::Matrix<double, 1, 1>;

// x' = max(0, cos t): kinks at t = pi/2 + k pi, where cos t crosses 0.
struct ClippedCosine {
  void operator()(const Vec1&, Vec1& dxdt, double t) const { dxdt[0] = std::max(0.0, std::cos(t)); }
};
struct ClippedCosineWithBreakpoints : ClippedCosine {
  // pi/2 + k pi from the integer k alone, so that each breakpoint has one value
  double next_breakpoint(double t) const {
    double k = std::floor((t - pi / 2) / pi);
    while (!(pi / 2 + pi * k > t)) k += 1;
    return pi / 2 + pi * k;
  }
};
static_assert(!TimeBreakpoints<ClippedCosine>);
static_assert(TimeBreakpoints<ClippedCosineWithBreakpoints>);

// x(t) = int_0^t max(0, cos s) ds: 2 per revolution of 2 pi, sin over the first quarter,
// flat while cos < 0, 2 + sin over the last quarter.
double clipped_cosine_integral(double t) {
  const double k = std::floor(t / (2 * pi));
  const double u = t - 2 * pi * k;
  const double part = u <= pi / 2 ? std::sin(u) : (u <= 3 * pi / 2 ? 1.0 : 2.0 + std::sin(u));
  return 2 * k + part;
}

struct KinkRun {
  Statistics st;
  double x = 0;
  std::vector<double> t_accepted;
};

template <class Sys>
KinkRun integrate_clipped_cosine(double t1, const AdaptiveOptions& o) {
  Sys sys;
  Vec1 x = Vec1::Zero();
  DormandPrince54<Vec1> dp;
  KinkRun r;
  AdaptiveRun<Vec1, Sys> run(dp, sys, x, o);
  run.start(0.0, t1);
  auto obs = [&](const DormandPrince54<Vec1>&) { return true; };
  while (run.next_trial()) {
    run.trial();
    const long accepted = run.statistics().accepted;
    if (!run.after_trial(obs)) break;
    if (run.statistics().accepted > accepted) r.t_accepted.push_back(run.t());
  }
  r.st = run.statistics();
  r.x = x[0];
  return r;
}

// the map's tolerances, over 30 s: ten kinks
AdaptiveOptions kink_options() {
  AdaptiveOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-12;
  return o;
}
constexpr double kink_t1 = 30.0;

TEST(Breakpoints, StepsLandExactlyOnEachBreakpoint) {
  const AdaptiveOptions o = kink_options();
  const double t1 = kink_t1;
  const KinkRun r = integrate_clipped_cosine<ClippedCosineWithBreakpoints>(t1, o);
  ASSERT_EQ(r.st.stop, Stop::Completed);
  const ClippedCosineWithBreakpoints sys;
  int kinks = 0;
  for (double b = sys.next_breakpoint(0.0); b < t1; b = sys.next_breakpoint(b), ++kinks) {
    bool landed = false;
    for (double t : r.t_accepted) landed = landed || t == b;  // bit for bit
    EXPECT_TRUE(landed) << "breakpoint " << b;
  }
  EXPECT_EQ(kinks, 10);  // pi/2 + k pi < 30 for k = 0..9
  EXPECT_EQ(r.t_accepted.back(), t1);
}

// The same kinks found by the step-size control alone cost rejections around each; on the
// breakpoints they cost none of the kind. Both runs meet the tolerance against the exact
// integral: a quadrature's global error is the sum of its local errors, each at most
// atol + rtol |x| by the error control (the 4th-order estimate bounds the 5th-order
// solution's error), so |error| <= accepted steps * (atol + rtol max|x|).
TEST(Breakpoints, KinkInTimeCostsNoRejectionsAndMeetsTheTolerance) {
  const AdaptiveOptions o = kink_options();
  const double t1 = kink_t1;
  const KinkRun plain = integrate_clipped_cosine<ClippedCosine>(t1, o);
  const KinkRun broken = integrate_clipped_cosine<ClippedCosineWithBreakpoints>(t1, o);
  const double exact = clipped_cosine_integral(t1);
  for (const KinkRun* r : {&plain, &broken}) {
    ASSERT_EQ(r->st.stop, Stop::Completed);
    const double bound = static_cast<double>(r->st.accepted) * (o.atol + o.rtol * std::abs(exact));
    EXPECT_LT(std::abs(r->x - exact), bound) << "x " << r->x << " exact " << exact;
    std::printf("%s: %ld accepted, %ld rejected, error %.3g (bound %.3g)\n", r == &plain ? "plain" : "breakpoints",
                r->st.accepted, r->st.rejected, r->x - exact, bound);
  }
  // the kinks are what the plain run rejects steps at: at least one per kink (10)
  EXPECT_GE(plain.st.rejected, 10);
  // with breakpoints the rejections left are those after a flat stretch, where the resumed
  // step (as long as the stretch) is too long for the next lobe: about 2 per revolution,
  // against about 2 at each of the 10 kinks and more
  EXPECT_LE(broken.st.rejected * 4, plain.st.rejected) << broken.st.rejected << " vs " << plain.st.rejected;
  EXPECT_LT(broken.st.accepted + broken.st.rejected, plain.st.accepted + plain.st.rejected);
}

// A switched system with a kink in t at 1 and a breakpoint at the end time 3: x0' =
// max(0, t - 1), x1' = 1 above the switching surface x2 = 0.7 and 0 below, x2' = 1 (the
// time). Every piece is a polynomial of degree <= 1, which Dormand-Prince integrates
// exactly, so the error estimate is round-off and each step grows to h_max: the steps are
// known in advance. From h = 0.5 at 0.5 the trial [0.5, 2.5] is shortened to the
// breakpoint, the event at 0.7 inside the shortened step retakes it to end at 0.7; the
// next trial is shortened to end on 1, and from there the run resumes with the step the
// controller chose (h_max = 2, reaching t1 = 3 in one step) instead of 5 x 0.3.
using Vec3 = Eigen::Vector3d;
struct RampWithSwitch {
  static constexpr int n_switching = 1;
  bool above = false;
  void operator()(const Vec3& x, Vec3& dxdt, double t) const {
    (void)x;
    dxdt[0] = std::max(0.0, t - 1.0);
    dxdt[1] = above ? 1.0 : 0.0;
    dxdt[2] = 1.0;
  }
  std::array<double, 1> switching_functions(const Vec3& x, double) const { return {x[2] - 0.7}; }
  void set_region(const std::array<int, 1>& s) { above = s[0] > 0; }
  double next_breakpoint(double t) const {
    return t < 1.0 ? 1.0 : (t < 3.0 ? 3.0 : std::numeric_limits<double>::infinity());
  }
};
static_assert(SwitchedSystem<RampWithSwitch, Vec3> && TimeBreakpoints<RampWithSwitch>);

TEST(Breakpoints, EventInsideAShortenedStepAndABreakpointAtTheEnd) {
  AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  o.h_initial = 0.5;
  o.h_max = 2.0;
  RampWithSwitch sys;
  Vec3 x = Vec3::Zero();
  DormandPrince54<Vec3> dp;
  AdaptiveRun<Vec3, RampWithSwitch> run(dp, sys, x, o);
  run.start(0.0, 3.0);
  std::vector<double> t_accepted;
  auto obs = [&](const DormandPrince54<Vec3>&) { return true; };
  while (run.next_trial()) {
    run.trial();
    ASSERT_TRUE(run.after_trial(obs));
    t_accepted.push_back(run.t());
  }
  const Statistics& st = run.statistics();
  EXPECT_EQ(st.stop, Stop::Completed);
  EXPECT_EQ(st.rejected, 0);
  EXPECT_EQ(st.events, 1);
  ASSERT_EQ(t_accepted.size(), 4u);
  EXPECT_EQ(t_accepted[0], 0.5);
  EXPECT_NEAR(t_accepted[1], 0.7, 1e-12);  // the event, located on the dense output
  EXPECT_EQ(t_accepted[2], 1.0);            // the breakpoint, bit for bit
  EXPECT_EQ(t_accepted[3], 3.0);            // the end, itself a breakpoint
  // exact solution: x0 = (t - 1)^2 / 2, x1 = t - 0.7, x2 = t at t = 3; round-off only
  EXPECT_NEAR(x[0], 2.0, 1e-12);
  EXPECT_NEAR(x[1], 2.3, 1e-12);
  EXPECT_NEAR(x[2], 3.0, 1e-12);
}

// A constant-step run (convergence studies) keeps its steps: breakpoints apply only to
// the adaptive control.
TEST(Breakpoints, ConstantStepRunsIgnoreThem) {
  AdaptiveOptions o;
  o.adaptive = false;
  o.h_initial = 0.25;
  const KinkRun r = integrate_clipped_cosine<ClippedCosineWithBreakpoints>(3.0, o);
  ASSERT_EQ(r.t_accepted.size(), 12u);
  for (std::size_t i = 0; i < r.t_accepted.size(); ++i) EXPECT_DOUBLE_EQ(r.t_accepted[i], 0.25 * double(i + 1));
}

}  // namespace
