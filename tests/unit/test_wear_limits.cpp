// Reprofiling limits and the validity guard (docs/model.md §15): the crossing within a
// step is exact for profiles whose limit measure is known in closed form; a run ends on
// its limit with the measure equal to the limit; the limit distance converges in the
// wear step; the step-floor guard ends a run in at most wear.max_steps steps.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/profile_analysis.hpp"
#include "wheelset/wear/wear_end.hpp"
#include "wheelset/wear/wear_loop.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

constexpr double pi = std::numbers::pi;
constexpr int n_seg = 60;
constexpr double r0 = 0.4572;

using Profiles = std::array<std::vector<double>, 2>;

Profiles round_wheels() { return {std::vector<double>(n_seg, r0), std::vector<double>(n_seg, r0)}; }

// removal u * f(sigma_k) on the left wheel, none on the right
Profiles removal_of(double u, double (*f)(double)) {
  Profiles r = {std::vector<double>(n_seg), std::vector<double>(n_seg, 0.0)};
  for (int k = 0; k < n_seg; ++k) r[0][static_cast<std::size_t>(k)] = u * f(segment_centre(k, n_seg));
  return r;
}

WearLimits only(WearEnd which, double value) {
  WearLimits l;
  l.oor = l.harmonic = l.radius_loss = 1.0;  // out of reach
  (which == WearEnd::LimitOor ? l.oor : which == WearEnd::LimitHarmonic ? l.harmonic : l.radius_loss) = value;
  return l;
}

Scenario egg(const std::string& wear) {
  return input::parse_scenario("[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n"
                        "[run]\nspeed = \"25 m/s\"\n[integrator]\nrtol = 1e-9\natol = 1e-13\n[wear]\n" + wear,
                        "test.toml");
}

WearState run(const Scenario& s) {
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  return st;
}

}  // namespace

TEST(WearLimits, CrossingWithinAStepIsExact) {
  // Measures linear in the step fraction t with a closed-form crossing: a uniform removal u
  // loses u t of mean radius on one wheel, the other none (the measure is the larger);
  // u (1 + cos sigma) gives an OOR of t u (max - min of cos over the segment centres);
  // u cos(2 sigma) a harmonic-2 amplitude t u. Bisection goes to 1e-15 of the step; the
  // measures are differences of radii r0 = 0.457 m, whose round-off r0 * eps = 1e-16 m is
  // 3e-10 of L = 0.37 um, and the harmonic's DFT sums 60 such terms: 1e-9 of the fraction.
  const Profiles start = round_wheels();
  const double u = 1e-6, L = 0.37e-6;
  const double guard = 1.0;
  {
    const LimitCrossing c =
        first_limit_crossing(only(WearEnd::LimitRadiusLoss, L), guard, start, start, removal_of(u, [](double) { return 1.0; }));
    EXPECT_EQ(c.end, WearEnd::LimitRadiusLoss);
    EXPECT_NEAR(c.fraction, L / u, 1e-9);
  }
  {
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < n_seg; ++k) {
      lo = std::min(lo, std::cos(segment_centre(k, n_seg)));
      hi = std::max(hi, std::cos(segment_centre(k, n_seg)));
    }
    const LimitCrossing c = first_limit_crossing(only(WearEnd::LimitOor, L), guard, start, start,
                                                 removal_of(u, [](double s) { return 1.0 + std::cos(s); }));
    EXPECT_EQ(c.end, WearEnd::LimitOor);
    EXPECT_NEAR(c.fraction, L / (u * (hi - lo)), 1e-9);
  }
  {
    const LimitCrossing c = first_limit_crossing(only(WearEnd::LimitHarmonic, L), guard, start, start,
                                                 removal_of(u, [](double s) { return std::cos(2.0 * s); }));
    EXPECT_EQ(c.end, WearEnd::LimitHarmonic);
    EXPECT_NEAR(c.fraction, L / u, 1e-9);
  }
  // not reached within the step: the full step
  const LimitCrossing none = first_limit_crossing(only(WearEnd::LimitRadiusLoss, 2 * u), guard, start, start,
                                                  removal_of(u, [](double) { return 1.0; }));
  EXPECT_EQ(none.end, WearEnd::Running);
  EXPECT_EQ(none.fraction, 1.0);
}

TEST(WearLimits, GuardActsWithLimitsOffAndLimitsWinTies) {
  const Profiles start = round_wheels();
  const auto ramp = [](double s) { return 1.0 + std::cos(s); };
  WearLimits off;
  off.enabled = false;
  const LimitCrossing g = first_limit_crossing(off, 0.5e-6, start, start, removal_of(1e-6, ramp));
  EXPECT_EQ(g.end, WearEnd::GuardOor);
  EXPECT_LT(g.fraction, 1.0);
  // a limit equal to the guard names the end
  const LimitCrossing t = first_limit_crossing(only(WearEnd::LimitOor, 0.5e-6), 0.5e-6, start, start, removal_of(1e-6, ramp));
  EXPECT_EQ(t.end, WearEnd::LimitOor);
}

TEST(WearLimits, EndNamesRoundTrip) {
  for (WearEnd e : {WearEnd::Running, WearEnd::DistanceReached, WearEnd::LimitOor, WearEnd::LimitHarmonic,
                    WearEnd::LimitRadiusLoss, WearEnd::GuardOor, WearEnd::GuardStepFloor, WearEnd::SimulationFailed}) {
    WearEnd back = WearEnd::Running;
    ASSERT_TRUE(parse_wear_end(to_string(e), back)) << to_string(e);
    EXPECT_EQ(back, e);
  }
  WearEnd x;
  EXPECT_FALSE(parse_wear_end("reprofiling", x));
}

TEST(WearLimits, RunEndsOnTheLimitAndItsDistanceConvergesInTheStep) {
  // The paper's egg case with a small OOR limit (5 um, reached near 9,000 km) at three wear
  // steps. The loop is explicit in distance (first order), so the limit distance moves by
  // half as much each time the step is halved; observed: 9003.47, 9001.14, 8999.75 km
  // (differences 2.33 and 1.40 km, ratio 1.7). Bounds: the finer difference is below
  // 3e-4 of the distance (observed 1.6e-4) and at most 0.8 of the coarser (observed 0.6).
  double d[3];
  const char* depth[3] = {"2 um", "1 um", "0.5 um"};
  for (int i = 0; i < 3; ++i) {
    const Scenario s = egg("distance = \"100000 km\"\nlimit_oor = \"5 um\"\nmax_depth_per_step = \"" +
                           std::string(depth[i]) + "\"\n");
    const WearState st = run(s);
    ASSERT_EQ(st.end, WearEnd::LimitOor);
    EXPECT_EQ(st.distance, st.limit_distance);
    // the run ends on the limit: the step is cut where the measure reaches it (bisection
    // to 1e-15 of the step; round-off of radii differences 1e-16 m is 2e-11 of 5 um)
    EXPECT_NEAR(limit_measure(WearEnd::LimitOor, st.initial_radius, st.radius), 5e-6, 1e-9 * 5e-6);
    d[i] = st.limit_distance;
    std::printf("max_depth_per_step %s: limit distance %.6f km in %ld steps\n", depth[i], d[i] / 1e3, st.step);
  }
  EXPECT_LT(std::abs(d[2] - d[1]), 3e-4 * d[2]);
  EXPECT_LT(std::abs(d[2] - d[1]), 0.8 * std::abs(d[1] - d[0]));
}

TEST(WearLimits, StepFloorGuardEndsTheRunWithinTheBudget) {
  // 100,000 km at ~1,800 km per step needs ~56 steps; a budget of 10 cannot reach it, so
  // the guard ends the run as soon as the projection says so, never after the budget.
  const Scenario s = egg("distance = \"100000 km\"\nmax_steps = 10\n");
  const WearState st = run(s);
  EXPECT_EQ(st.end, WearEnd::GuardStepFloor);
  EXPECT_LE(st.step, 10);
  EXPECT_LT(st.distance, s.wear.distance);
}
