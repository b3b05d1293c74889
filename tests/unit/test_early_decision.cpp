// Early decisions of the stability map (docs/model.md §20): the state machine on its own, and
// a subset of the 32 x 32 map of examples/stability_gpe_map.toml (every third speed and GPE)
// run with and without early decisions: every point must get the same class and flags, with
// runs decided "decayed" and "hunting" among them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/analysis/early_decision.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {
namespace {

TEST(EarlyDecision, DecaysAfterTheStatedNumberOfConvergedPeriods) {
  const EarlyDecisionRules rules;  // 1e-9 m for 8 periods
  EarlyDecision d(0.1, rules);
  // y_k = 1e-3 + 1e-6 * 0.5^k: the step 1e-6 * 0.5^k first falls below 1e-9 at k = 10
  // (0.5^10 = 9.8e-4), so the 8th converged step is the one to k = 17
  int k = 0;
  while (d.add_strobe(1e-3 + 1e-6 * std::pow(0.5, k)) == EarlyClass::undecided) ++k;
  EXPECT_EQ(k, 17);
  EXPECT_DOUBLE_EQ(d.decided_at(), 17 * 0.1);
  EXPECT_EQ(d.decision(), EarlyClass::decayed);
}

TEST(EarlyDecision, OscillationAndNaNAreNeverDecided) {
  EarlyDecision hunting(0.1, EarlyDecisionRules{});
  EarlyDecision nan(0.1, EarlyDecisionRules{});
  for (int k = 0; k < 1000; ++k) {
    // a stroboscopic sequence of a hunting motion: steps of 2 mm
    EXPECT_EQ(hunting.add_strobe(k % 2 == 0 ? 1e-3 : -1e-3), EarlyClass::undecided);
    EXPECT_EQ(nan.add_strobe(std::numeric_limits<double>::quiet_NaN()), EarlyClass::undecided);
  }
  // a run of converged steps shorter than decayed_periods, then a jump: counting starts again
  EarlyDecision interrupted(0.1, EarlyDecisionRules{});
  for (int k = 0; k < 8; ++k) EXPECT_EQ(interrupted.add_strobe(0.0), EarlyClass::undecided);
  EXPECT_EQ(interrupted.add_strobe(1e-6), EarlyClass::undecided);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(interrupted.add_strobe(1e-6), EarlyClass::undecided);
  EXPECT_EQ(interrupted.add_strobe(1e-6), EarlyClass::decayed);
}

// A synthetic run: y(t) = amplitude(t) sin(2 pi f t), its step ends every 0.5 ms and its
// stroboscopic points every T = 14 ms (the rotation period at ~200 m/s) fed as the observer
// feeds them; returns the decision and its time (or the end time).
struct Synthetic {
  EarlyClass decision;
  double at;
};
template <class Amplitude>
Synthetic feed(EarlyDecision& d, double f, Amplitude amplitude, double t_end) {
  const double h = 0.5e-3;
  auto y = [&](double t) { return amplitude(t) * std::sin(2.0 * std::numbers::pi * f * t); };
  for (long i = 1; double(i) * h <= t_end; ++i) {
    const double t1 = double(i) * h;
    while (d.decision() == EarlyClass::undecided && d.next_strobe_time() <= t1) d.add_strobe(y(d.next_strobe_time()));
    if (d.add_step_end(t1, y(t1)) != EarlyClass::undecided) return {d.decision(), d.decided_at()};
  }
  return {d.decision(), t_end};
}

HuntingDecisionBounds bounds_of(const AttractorOptions& o) {
  return {o.window, 2.0 * o.hunting_spread, 1.0 - 0.5 * (1.0 - o.decay_ratio)};
}

TEST(EarlyDecision, SettledLimitCycleIsHuntingAfterOneWindow) {
  AttractorOptions o;  // window 1 s, hunting_spread 0.1 mm, decay_ratio 0.95
  EarlyDecision d(0.014, EarlyDecisionRules{}, bounds_of(o));
  const Synthetic r = feed(d, 10.0, [](double) { return 5e-3; }, 5.0);
  EXPECT_EQ(r.decision, EarlyClass::hunting);
  // the cycles kept must reach back over one window before the cycle that decides (the first
  // cycle begins at the first step): at the end of the 11th cycle, 1.1 s
  EXPECT_GE(r.at, 1.1);
  EXPECT_LE(r.at, 1.21);
  // 4 cycles of 0.1 s, each measured between step ends (0.5 ms apart)
  EXPECT_NEAR(d.record_after(), 0.4, 4 * 0.5e-3);
}

TEST(EarlyDecision, HuntingNeedsTheCriterionsMarginsOverTheLastWindow) {
  AttractorOptions o;
  o.window = 2.0;
  const EarlyDecisionRules rules;
  // a flat envelope after a step down of 4 % at 0.7 s: at 2 s, the first chance, the halves of
  // the last window would keep hunting (0.96 > 0.95), but the rule's margin (0.975) waits
  // until the higher cycles have left the window looked back over, 2 s after the step
  EarlyDecision step_down(0.014, rules, bounds_of(o));
  const Synthetic a = feed(step_down, 10.0, [](double t) { return t < 0.7 ? 5e-3 : 4.8e-3; }, 6.0);
  EXPECT_EQ(a.decision, EarlyClass::hunting);
  EXPECT_GE(a.at, 0.7 + o.window);
  EXPECT_LE(a.at, 0.7 + o.window + 0.2);
  // an envelope decaying by 2 % per 8 cycles is never settled
  EarlyDecision decaying(0.014, rules, bounds_of(o));
  EXPECT_EQ(feed(decaying, 10.0, [](double t) { return 5e-3 * std::exp(-0.025 * t); }, 6.0).decision,
            EarlyClass::undecided);
  // a cycle whose stroboscopic steps (2 A sin(pi f T) = 0.17 mm) are below twice
  // hunting_spread is left to the whole window
  EarlyDecision small(0.014, rules, bounds_of(o));
  EXPECT_EQ(feed(small, 10.0, [](double) { return 0.2e-3; }, 6.0).decision, EarlyClass::undecided);
  // and so is one whose last window holds more cycles than the machine keeps (40 Hz x 2 s)
  EarlyDecision fast(0.014, rules, bounds_of(o));
  EXPECT_EQ(feed(fast, 40.0, [](double) { return 5e-3; }, 6.0).decision, EarlyClass::undecided);
}

DecayingDecisionBounds decaying_bounds_of(const AttractorOptions& o) {
  return {o.window, o.settle + 0.25 * o.window, 0.5 * o.hunting_spread, 1.0 / (1.0 + 2.0 * (o.growth_ratio - 1.0))};
}

// The map's runs: settle 3 s, window 2 s; hunting_spread 0.1 mm, growth_ratio 1.1.
AttractorOptions map_run_options() {
  AttractorOptions o;
  o.settle = 3.0;
  o.window = 2.0;
  return o;
}

TEST(EarlyDecision, SteadyDecayIsDecidedAQuarterWindowIntoTheWindow) {
  const AttractorOptions o = map_run_options();
  // a 7 Hz oscillation of 0.1 mm decaying at 0.3 /s (its envelope falls by e^-0.3 = 0.74 per
  // half window, within the rule's 1/1.2 = 0.83): stroboscopic steps of 2 A sin(pi f T) =
  // 0.6 A, below spread_max (0.05 mm) over the whole look back; decided at the first
  // stroboscopic point a quarter window into the window (3.5 s), not before
  EarlyDecision d(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  const Synthetic r = feed(d, 7.0, [](double t) { return 1e-4 * std::exp(-0.3 * t); }, 5.0);
  EXPECT_EQ(r.decision, EarlyClass::decaying);
  EXPECT_GE(r.at, o.settle + 0.25 * o.window);
  EXPECT_LE(r.at, o.settle + 0.25 * o.window + 0.014);
  EXPECT_EQ(d.record_after(), 0.0);
  // off, or with steps above spread_max (1 mm: the window's criterion (a) could still hold
  // on its spread), or decaying more slowly than the margin (e^-0.1 = 0.90 per half
  // window), the run is left to the whole window
  EarlyDecisionRules off;
  off.decide_decaying = false;
  EarlyDecision d_off(0.014, off, bounds_of(o), decaying_bounds_of(o));
  EXPECT_EQ(feed(d_off, 7.0, [](double t) { return 1e-4 * std::exp(-0.3 * t); }, 5.0).decision,
            EarlyClass::undecided);
  EarlyDecision large(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  EXPECT_EQ(feed(large, 7.0, [](double t) { return 1e-3 * std::exp(-0.3 * t); }, 5.0).decision,
            EarlyClass::undecided);
  EarlyDecision slow(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  EXPECT_EQ(feed(slow, 7.0, [](double t) { return 1e-4 * std::exp(-0.1 * t); }, 5.0).decision,
            EarlyClass::undecided);
}

TEST(EarlyDecision, BeatsAndDecayOntoAHuntingCycleAreNotDecaying) {
  const AttractorOptions o = map_run_options();
  // beats of period 1 s (below a half window): every quarter of the look back holds a peak
  // of the beat, so the late half's steps are not below the early half's by the margin
  EarlyDecision beats(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  EXPECT_EQ(feed(beats, 7.0, [](double t) { return 5e-5 * (1.0 + 0.5 * std::cos(2.0 * std::numbers::pi * t)); },
                 5.0)
                .decision,
            EarlyClass::undecided);
  // a decay from 2.3 mm onto a 0.3 mm cycle (steps 0.18 mm: hunting by criterion (a)):
  // the steps never fall below spread_max
  EarlyDecision onto_cycle(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  const Synthetic c = feed(onto_cycle, 7.0, [](double t) { return 3e-4 + 2e-3 * std::exp(-1.5 * t); }, 5.0);
  EXPECT_NE(c.decision, EarlyClass::decaying);
  // stroboscopic points 1e-5 e^(-0.01 k) m, fed at T = 14 ms: decided once 3.5 s are reached
  // (k = 250); with a NaN every 50 points the look back always holds one and nothing decides
  EarlyDecision clean(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  EarlyDecision nan(0.014, EarlyDecisionRules{}, bounds_of(o), decaying_bounds_of(o));
  for (int k = 0; k < 400; ++k) {
    const double y = 1e-5 * std::exp(-0.01 * k);
    clean.add_strobe(y);
    EXPECT_EQ(nan.add_strobe(k % 50 == 0 ? std::numeric_limits<double>::quiet_NaN() : y), EarlyClass::undecided);
  }
  EXPECT_EQ(clean.decision(), EarlyClass::decaying);
  EXPECT_NEAR(clean.decided_at(), o.settle + 0.25 * o.window, 0.014);
}

// A point of the map's hunting region (225.8 m/s, e = 0: a limit cycle with flange contact from
// both starts) with the map's runs (settle 3 s, window 2 s): both runs are decided hunting before
// the end, with the whole window's class and flags and its max |y| to the envelope tolerance.
TEST(EarlyDecision, HuntingRunsStopEarlyWithTheWholeWindowsClassAndFlags) {
  const Parameters p;
  const Model m = make_model(p, 20.0 + 220.0 * 29 / 31);
  AttractorOptions o;
  o.settle = 3.0;
  o.window = 2.0;
  for (const State& x0 : {rest_state(), hunting_state(p)}) {
    o.early_decisions = false;
    const AttractorResult whole = run_attractor(m, x0, o);
    o.early_decisions = true;
    const AttractorResult early = run_attractor(m, x0, o);
    EXPECT_EQ(early.early, EarlyClass::hunting);
    EXPECT_LT(early.t_end, 0.8 * (o.settle + o.window));
    EXPECT_TRUE(whole.hunting);
    EXPECT_TRUE(early.hunting);
    EXPECT_FALSE(early.derailed);
    EXPECT_EQ(early.envelope.max_YQ > sweeps::yq_limit, whole.envelope.max_YQ > sweeps::yq_limit);
    EXPECT_EQ(early.envelope.max_SumY > sweeps::sumy_limit(p), whole.envelope.max_SumY > sweeps::sumy_limit(p));
    EXPECT_EQ(early.envelope.wheel_lift, whole.envelope.wheel_lift);
    EXPECT_GT(early.envelope.flange_contact_fraction, 0.0);
    EXPECT_NEAR(early.envelope.max_abs_y, whole.envelope.max_abs_y, o.early_rules.hunting_envelope_tol * whole.envelope.max_abs_y);
  }
}

// A point of the map above v_cr where the GPE suppresses hunting (204.5 m/s, 0.55 mm, from the
// hunting state: the oscillation's stroboscopic steps fall from 5e-5 to 1.3e-5 m between the
// window's halves): decided decaying 1 s into the window (steps below 0.05 mm, falling
// steadily over the look back from 2 s on), not hunting like the
// whole window, with the whole window's maxima, which a falling envelope reaches in the part
// recorded before the decision (the same trajectory up to there).
TEST(EarlyDecision, DecayingRunStopsEarlyWithTheWholeWindowsMaxima) {
  Parameters p;
  p.e_L = p.e_R = 1e-3 * 17 / 31;
  p.beta = std::numbers::pi / 4;
  const Model m = make_model(p, 20.0 + 220.0 * 26 / 31);
  AttractorOptions o = map_run_options();
  const AttractorResult whole = run_attractor(m, hunting_state(p), o);
  o.early_decisions = true;
  const AttractorResult early = run_attractor(m, hunting_state(p), o);
  EXPECT_EQ(early.early, EarlyClass::decaying);
  EXPECT_LT(early.t_end, 0.85 * (o.settle + o.window));
  EXPECT_FALSE(whole.hunting);
  EXPECT_FALSE(early.hunting);
  EXPECT_EQ(early.envelope.max_abs_y, whole.envelope.max_abs_y);
  EXPECT_EQ(early.envelope.max_YQ, whole.envelope.max_YQ);
  EXPECT_EQ(early.envelope.max_SumY, whole.envelope.max_SumY);
  EXPECT_EQ(early.envelope.wheel_lift, whole.envelope.wheel_lift);
  EXPECT_EQ(early.envelope.flange_contact_fraction > 0.0, whole.envelope.flange_contact_fraction > 0.0);
}

// examples/stability_gpe_map.toml with the CLI's point runs (settle 3 s, window 2 s): 20-240
// m/s x 0-1 mm in 32 x 32, beta = 45 deg; here the points (3i, 3j), 11 x 11 of them, which
// cross every class of that map (stable, forced_flange, bistable, hunting, derailed).
sweeps::MapOptions map_subset(bool early) {
  sweeps::MapOptions o;
  for (int i = 0; i < 32; i += 3) o.speeds.push_back(20.0 + 220.0 * i / 31);
  for (int j = 0; j < 32; j += 3) o.gpes.push_back(1e-3 * j / 31);
  o.beta = 45.0 * std::numbers::pi / 180.0;
  o.attractor.settle = 3.0;
  o.attractor.window = 2.0;
  o.attractor.early_decisions = early;
  o.threads = 2;
  return o;
}

TEST(EarlyDecision, MapClassesAndFlagsAreUnchanged) {
  const sweeps::MapOptions o = map_subset(false);
  const auto full = sweeps::stability_map(Parameters{}, o);
  const auto early = sweeps::stability_map(Parameters{}, map_subset(true));
  ASSERT_EQ(full.size(), early.size());
  std::size_t stable = 0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    const sweeps::MapPoint &a = full[i], &b = early[i];
    SCOPED_TRACE("v = " + std::to_string(a.speed) + " m/s, e = " + std::to_string(a.gpe * 1e3) + " mm");
    EXPECT_EQ(a.map_class, b.map_class);
    EXPECT_EQ(a.flag_YQ, b.flag_YQ);
    EXPECT_EQ(a.flag_SumY, b.flag_SumY);
    EXPECT_EQ(a.flag_lift, b.flag_lift);
    EXPECT_EQ(a.hunting_from_hunting_state, b.hunting_from_hunting_state);
    EXPECT_EQ(a.admissible, b.admissible);
    EXPECT_EQ(a.from_rest.flange_contact_fraction > 0.0, b.from_rest.flange_contact_fraction > 0.0);
    EXPECT_EQ(a.from_hunting_state.flange_contact_fraction > 0.0, b.from_hunting_state.flange_contact_fraction > 0.0);
    if (a.map_class != sweeps::MapClass::stable) continue;
    ++stable;
    // a decided run reports the maxima of one period of its periodic response: the whole
    // window's up to the transient left at the decision, whose steps were below
    // decayed_step per period, so at most decayed_step per period of the whole run
    const EarlyDecisionRules rules;
    const double periods = (o.attractor.settle + o.attractor.window) / rotation_period(make_model(Parameters{}, a.speed));
    EXPECT_NEAR(b.from_rest.max_abs_y, a.from_rest.max_abs_y, periods * rules.decayed_step);
    EXPECT_NEAR(b.from_hunting_state.max_abs_y, a.from_hunting_state.max_abs_y, periods * rules.decayed_step);
  }
  EXPECT_GT(stable, 10u);  // the subset has decided points to compare
}

}  // namespace
}  // namespace wheelset
