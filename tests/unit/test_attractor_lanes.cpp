// The SIMD lanes of the map path (lanes/lane_step.hpp, lanes/attractor_lanes.hpp)
// against the scalar path. The claim is bitwise equality (docs/performance.md, "SIMD
// lanes"), so every comparison here is of the bits: no tolerance.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>
#include <unistd.h>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/wheel_angle.hpp"
#include "wheelset/results/map_csv.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::targets, wheelset::lanes_test::ForcedTarget;

void expect_same_bits(const State& a, const State& b, const std::string& what) {
  for (int i = 0; i < state_size; ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << what << " component " << i;
}

void expect_same_result(const AttractorResult& a, const AttractorResult& b, const std::string& what) {
  expect_same_bits(a.end_state, b.end_state, what + " end state");
  EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
  EXPECT_EQ(a.derailed, b.derailed) << what;
  EXPECT_EQ(a.blow_up, b.blow_up) << what;
  EXPECT_EQ(a.hunting, b.hunting) << what;
  EXPECT_EQ(a.envelope.wheel_lift, b.envelope.wheel_lift) << what;
  const SafetyEnvelope &e = a.envelope, &f = b.envelope;
  for (auto [x, y] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                      {e.max_YQ, f.max_YQ}, {e.max_SumY, f.max_SumY}, {a.spread_early, b.spread_early},
                      {a.spread_late, b.spread_late}, {a.max_abs_y_early, b.max_abs_y_early},
                      {a.max_abs_y_late, b.max_abs_y_late}})
    EXPECT_EQ(bits(x), bits(y)) << what;
  ASSERT_EQ(a.strobe.size(), b.strobe.size()) << what;
  for (std::size_t k = 0; k < a.strobe.size(); ++k) {
    EXPECT_EQ(bits(a.strobe[k].t), bits(b.strobe[k].t)) << what;
    expect_same_bits(a.strobe[k].x, b.strobe[k].x, what + " strobe point");
  }
  ASSERT_EQ(a.plane.size(), b.plane.size()) << what;
  for (std::size_t k = 0; k < a.plane.size(); ++k) expect_same_bits(a.plane[k].x, b.plane[k].x, what + " section point");
}

Parameters point(double gpe, double beta_deg) {
  Parameters p;
  p.e_L = p.e_R = gpe;
  p.beta = beta_deg * std::numbers::pi / 180.0;
  return p;
}

// One trial step of 8 different lanes (speeds, GPEs up to a lifted wheel, both flange
// branches, a yaw angle above sin_yaw's polynomial range) against try_step.
TEST(AttractorLanes, TrialStepEqualsScalarOnEveryTarget) {
  struct Case {
    double speed, gpe, beta_deg, t0, h;
    State x;
    FlangeBranch branch;
  };
  std::vector<Case> cases;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    State x;
    x << 1e-4 * i, 2e-3 * (i - 3), 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    FlangeBranch br = FlangeBranch::Free;
    if (i == 2) { x[Y] = 9.5e-3; br = FlangeBranch::Left; }
    if (i == 5) { x[Y] = -9.4e-3; br = FlangeBranch::Right; }
    if (i == 6) x[PSI] = 0.02;  // std::sin lane by lane
    cases.push_back({30.0 + 30.0 * i, i == 7 ? 3e-3 : 2.5e-4 * i, 15.0 * i, 0.37 * i + 0.01, 1e-4 * (1 + i), x, br});
  }
  std::vector<Model> models;
  for (const Case& c : cases) models.push_back(make_model(point(c.gpe, c.beta_deg), c.speed));
  // the lifted wheel is exercised: the normal load of case 7 is negative somewhere in its step
  bool lifted = false;
  for (double t = cases[7].t0; t <= cases[7].t0 + cases[7].h; t += cases[7].h / 8)
    lifted = lifted || normal_loads(models[7], t)[0] <= 0.0 || normal_loads(models[7], t)[1] <= 0.0;
  ASSERT_TRUE(lifted);
  const auto all = targets();
  ASSERT_FALSE(all.empty());
  for (std::int64_t target : all) std::printf("Highway target: %s\n", lanes::target_name(target));
  // Three trial steps on one batch: the lanes' cached wheel-angle cells are hit, missed in
  // the middle of a step (a stage in the next grid cell) and missed going back in time (a
  // retried step), as in a run.
  const double starts[] = {0.0, 1.0, -2.0};  // t0 + starts[n] h
  bool crossed = false;
  for (int i = 0; i < lanes::max_lanes; ++i)
    for (double n : starts) {
      const Case& c = cases[i];
      const auto cell = [&](double t) {
        return std::lround((models[i].Omega * t + models[i].p.sigma_L) * WheelAngle::inv_cell);
      };
      crossed = crossed || cell(c.t0 + n * c.h + 0.2 * c.h) != cell(c.t0 + n * c.h + c.h);
    }
  EXPECT_TRUE(crossed);
  bool rejected = false, accepted = false;  // both outcomes of the error norm occurred
  for (std::int64_t target : all) {
    ForcedTarget forced(target);
    lanes::LaneConstants consts{};
    lanes::LaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    // the map's tolerances, and ones under which some of the trial steps are rejected
    const integrate::AdaptiveOptions tolerances[] = {integrate::adaptive_options(AttractorOptions{}.flow),
                                                     integrate::AdaptiveOptions{1e-13, 1e-16}};
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i) lanes::set_lane_model(consts, i, models[i]);
    for (double n : starts) {
      std::vector<integrate::DormandPrince54<State>> scalar(cases.size());
      std::vector<State> x1(cases.size()), err(cases.size());
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const Case& c = cases[i];
        WheelsetSystem sys(models[i]);
        const int left = c.branch == FlangeBranch::Left ? 1 : -1, right = c.branch == FlangeBranch::Right ? -1 : 1;
        sys.set_region({left, right});
        ASSERT_EQ(sys.branch(), c.branch);
        const double t0 = c.t0 + n * c.h;
        scalar[i].init(sys, c.x, t0);
        lanes::set_lane_step(batch, i, c.x, scalar[i].derivative_begin(), t0, c.h, c.branch, models[i].p.delta);
        scalar[i].try_step(sys, c.x, t0, c.h, x1[i], err[i]);
      }
      lanes::try_steps(consts, batch);
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const std::string lane = name + ", trial from t0 + " + std::to_string(n) + " h, lane " + std::to_string(i);
        State lx1, lerr, k7;
        for (int r = 0; r < state_size; ++r) {
          lx1[r] = batch.x1[r][i];
          lerr[r] = batch.err[r][i];
          k7[r] = batch.k[7][r][i];
        }
        expect_same_bits(lx1, x1[i], lane + " x1");
        expect_same_bits(lerr, err[i], lane + " err");
        expect_same_bits(k7, scalar[i].derivative_end(), lane + " k7");
      }
      // the error's mean square the run's after_trial decides on, bit for bit error_mean_square's
      for (const integrate::AdaptiveOptions& tol : tolerances) {
        batch.rtol = tol.rtol;
        batch.atol = tol.atol;
        lanes::try_steps(consts, batch);
        for (int i = 0; i < lanes::max_lanes; ++i) {
          const double e = integrate::detail::error_mean_square(err[i], cases[i].x, x1[i], tol.rtol, tol.atol);
          EXPECT_EQ(bits(batch.err_mean_square[i]), bits(e)) << name << " lane " << i << " rtol " << tol.rtol;
          rejected = rejected || !(e <= 1.0);
          accepted = accepted || e <= 1.0;
        }
      }
    }
  }
  EXPECT_TRUE(rejected);
  EXPECT_TRUE(accepted);
}

AttractorOptions short_runs() {
  AttractorOptions o;
  o.settle = 0.4;
  o.window = 0.4;
  return o;
}

// Runs of the map (rest and hunting state) at points with flange contact, hunting and
// a derailment (the derail limit just above the clearance), and lifting a wheel once per
// revolution (their steps land on the lift times, docs/model.md §25), in 3 lanes for 10
// jobs: lanes finish at different times and are refilled.
struct JobSet {
  std::vector<Model> models;
  std::vector<lanes::AttractorJob> jobs;
};
JobSet map_jobs() {
  JobSet s;
  const double speeds[] = {60.0, 120.0, 180.0, 220.0, 240.0};
  const double gpes[] = {0.0, 1e-3, 2e-3, 0.5e-3, 0.0};
  s.models.reserve(5);
  for (int k = 0; k < 5; ++k) s.models.push_back(make_model(point(gpes[k], 45.0), speeds[k]));
  for (const Model& m : s.models) {
    s.jobs.push_back({&m, rest_state()});
    s.jobs.push_back({&m, hunting_state(m.p)});
  }
  return s;
}

TEST(AttractorLanes, RunsEqualScalarRunsWithRefills) {
  const JobSet s = map_jobs();
  bool derailed = false, flange = false, full_length = false, lift = false;
  // the map's derail limit (30 mm), then one just above the flange clearance (9.1 mm)
  for (double derail_limit : {30e-3, 9.6e-3}) {
    AttractorOptions o = short_runs();
    o.derail_limit = derail_limit;
    for (const lanes::AttractorJob& j : s.jobs) ASSERT_TRUE(lanes::lanes_apply(*j.model, o));
    const std::vector<AttractorResult> lane = lanes::run_attractors_in_lanes(s.jobs, o, 3);
    for (std::size_t i = 0; i < s.jobs.size(); ++i) {
      const AttractorResult scalar = run_attractor(*s.jobs[i].model, s.jobs[i].x0, o);
      expect_same_result(lane[i], scalar, "job " + std::to_string(i));
      derailed = derailed || scalar.derailed;
      flange = flange || (!scalar.derailed && scalar.envelope.flange_contact_fraction > 0.0);
      full_length = full_length || scalar.t_end == o.settle + o.window;
      lift = lift || (scalar.envelope.wheel_lift && WheelsetSystem(*s.jobs[i].model).next_breakpoint(0.0) < o.settle);
    }
  }
  // the cases the test is meant to cover did occur
  EXPECT_TRUE(derailed);
  EXPECT_TRUE(flange);
  EXPECT_TRUE(full_length);
  EXPECT_TRUE(lift);
}

// With early decisions (docs/model.md §20) a run stops at a step that depends on its own
// trajectory only: in lanes as alone, with runs decided "decayed", "hunting" and "decaying"
// among them.
TEST(AttractorLanes, EarlyDecisionsEqualScalarRuns) {
  const JobSet s = map_jobs();
  AttractorOptions o;
  o.settle = 1.0;
  o.window = 0.6;
  o.early_decisions = true;
  const std::vector<AttractorResult> lane = lanes::run_attractors_in_lanes(s.jobs, o, 3);
  bool decayed = false, hunting = false, decaying = false;
  for (std::size_t i = 0; i < s.jobs.size(); ++i) {
    const AttractorResult scalar = run_attractor(*s.jobs[i].model, s.jobs[i].x0, o);
    expect_same_result(lane[i], scalar, "job " + std::to_string(i));
    EXPECT_EQ(lane[i].early, scalar.early) << i;
    decayed = decayed || scalar.early == EarlyClass::decayed;
    hunting = hunting || scalar.early == EarlyClass::hunting;
    decaying = decaying || scalar.early == EarlyClass::decaying;
  }
  EXPECT_TRUE(decayed);
  EXPECT_TRUE(hunting);
  EXPECT_TRUE(decaying);
}

// Every lane width stops the runs at the same steps too: with whole windows and with the
// early decisions of docs/model.md §20 (the options of EarlyDecisionsEqualScalarRuns).
TEST(AttractorLanes, EveryTargetGivesTheSameRuns) {
  const JobSet s = map_jobs();
  AttractorOptions early;
  early.settle = 1.0;
  early.window = 0.6;
  early.early_decisions = true;
  for (const AttractorOptions& o : {short_runs(), early}) {
    std::vector<AttractorResult> first;
    for (std::int64_t target : targets()) {
      ForcedTarget forced(target);
      const std::vector<AttractorResult> r = lanes::run_attractors_in_lanes(s.jobs, o, lanes::max_lanes);
      if (first.empty()) {
        first = r;
        continue;
      }
      const std::string what = std::string(lanes::target_name(target)) + (o.early_decisions ? " early" : "");
      for (std::size_t i = 0; i < r.size(); ++i) {
        expect_same_result(r[i], first[i], what + " job " + std::to_string(i));
        EXPECT_EQ(r[i].early, first[i].early) << what << " job " << i;
      }
    }
  }
}

std::string map_csv_text(const std::vector<sweeps::MapPoint>& map, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  results::write_map_csv(path.string(), map);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  return text.str();
}

TEST(AttractorLanes, SmallMapIsByteIdenticalToTheScalarMap) {
  sweeps::MapOptions o;
  for (int i = 0; i < 6; ++i) o.speeds.push_back(20.0 + 44.0 * i);
  for (int j = 0; j < 5; ++j) o.gpes.push_back(0.5e-3 * j);
  o.beta = std::numbers::pi / 4;
  o.attractor = short_runs();
  o.threads = 2;
  const std::vector<sweeps::MapPoint> lanes_map = sweeps::stability_map(Parameters{}, o);
  o.simd_lanes = false;
  const std::vector<sweeps::MapPoint> scalar_map = sweeps::stability_map(Parameters{}, o);
  const std::string a = map_csv_text(lanes_map, "wheelset_lanes_map.csv");
  const std::string b = map_csv_text(scalar_map, "wheelset_scalar_map.csv");
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 100u);
}

}  // namespace
}  // namespace wheelset

// The lanes hold the paper's contact model only: a general contact model takes the scalar
// path (the track model's runs in lanes: tests/unit/test_track_lanes.cpp).
TEST(AttractorLanes, ApplyOnlyToThePaperContact) {
  wheelset::Parameters p;
  p.e_L = p.e_R = 0.2e-3;
  const wheelset::AttractorOptions o;
  EXPECT_TRUE(wheelset::lanes::lanes_apply(wheelset::make_model(p, 90.0), o));
  wheelset::AttractorOptions fixed_step = o;
  fixed_step.flow.adaptive = false;
  EXPECT_FALSE(wheelset::lanes::lanes_apply(wheelset::make_model(p, 90.0), fixed_step));
}
