// The wheelset with its frictional work (docs/model.md §8) in the SIMD lanes
// (lanes/work_lanes.hpp) against its scalar path (FrictionalWorkSystem, DormandPrince54,
// simulate_segment_work, the life map with --scalar). The claim is bitwise equality
// (docs/performance.md, "SIMD lanes"), so every comparison is of the bits: no tolerance.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/work_lanes.hpp"
#include "wheelset/results/life_csv.hpp"
#include "wheelset/wear/frictional_work_system.hpp"
#include "wheelset/wear/life_lanes.hpp"
#include "wheelset/wear/segment_work_run.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::targets, wheelset::lanes_test::ForcedTarget;

// A worn wheel: r0 less a few um of wear per segment, its pattern set by `seed` (the
// harmonics of an out-of-round wheel, docs/model.md §3), round for seed 0.
WheelProfile worn(const Parameters& p, int seed) {
  if (seed == 0) return WheelProfile(p.r0, p.n_seg);
  std::vector<double> r(static_cast<std::size_t>(p.n_seg));
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double s = 2.0 * std::numbers::pi * (static_cast<double>(k) + 0.5) / static_cast<double>(r.size());
    r[k] = p.r0 - 1e-6 * (3.0 + std::sin(seed * s) + 0.5 * std::cos((seed + 2) * s + seed));
  }
  return WheelProfile(std::move(r));
}

// One trial step of 8 lanes, each on its own worn (or round) wheels, speed, GPE and flange
// branch, against DormandPrince54<WorkState>::try_step on FrictionalWorkSystem locked to the
// same branch: every stage the stepper keeps (k7 for the next step), x1 and err.
TEST(WorkLanes, TrialStepEqualsScalarOnWornWheelsOnEveryTarget) {
  struct Case {
    Model model;
    wear::WorkState z;
    FlangeBranch branch;
    double t0, h;
  };
  std::vector<Case> cases;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p;
    p.e_L = p.e_R = 1e-4 * i;
    p.beta = 0.2 * i;
    const double speed = 20.0 + 15.0 * i;
    wear::WorkState z;
    z << 1e-4 * i, 2e-3 * (i - 3), 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i), 0.5 * i, 0.25 * i;
    FlangeBranch branch = FlangeBranch::Free;
    if (i == 2) {
      z[Y] = 9.5e-3;
      branch = FlangeBranch::Left;
    }
    if (i == 5) {
      z[Y] = -9.4e-3;
      branch = FlangeBranch::Right;
    }
    cases.push_back({make_model(p, speed, worn(p, i % 4), worn(p, (i + 1) % 5)), z, branch, 0.37 * i + 0.01,
                     2e-5 * (1 + i)});
  }
  ASSERT_FALSE(cases[1].model.round_wheels);
  ASSERT_TRUE(cases[4].model.round_wheels);  // round wheels beside worn ones (the first wear step)
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    lanes::LaneConstants consts{};
    lanes::WorkLaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i) lanes::set_lane_model(consts, i, cases[i].model);
    for (double n : {0.0, 1.0, -2.0}) {  // t0 + n h: the wheel angle's cache hit and missed
      std::vector<integrate::DormandPrince54<wear::WorkState>> scalar(cases.size());
      std::vector<wear::WorkState> x1(cases.size()), err(cases.size());
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const Case& c = cases[i];
        wear::FrictionalWorkSystem sys(c.model);
        sys.set_region({c.branch == FlangeBranch::Left ? 1 : -1, c.branch == FlangeBranch::Right ? -1 : 1});
        const double t0 = c.t0 + n * c.h;
        scalar[i].init(sys, c.z, t0);
        lanes::set_work_lane_step(batch, i, c.model, c.z.data(), scalar[i].derivative_begin().data(), t0, c.h,
                                  c.branch);
        scalar[i].try_step(sys, c.z, t0, c.h, x1[i], err[i]);
      }
      lanes::try_work_steps(consts, batch);
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const std::string lane = name + ", t0 + " + std::to_string(n) + " h, lane " + std::to_string(i);
        for (int r = 0; r < lanes::n_work_state; ++r) {
          EXPECT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << lane << " x1 " << r;
          EXPECT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << lane << " err " << r;
          for (int s = 3; s <= 7; ++s)
            EXPECT_EQ(bits(batch.k[s][r][i]), bits(scalar[i].stage(s)[r])) << lane << " k" << s << " " << r;
        }
      }
      // the work integrals advanced: the comparison is not of zeros
      EXPECT_GT(batch.k[7][lanes::n_work_state - 2][3], 0.0) << name;
    }
  }
}

// The paper's wheelset at 25 m/s from y = 1 mm, the wear loop shortened (20 revolutions
// settled, 5 resettled, 2 averaged) and the steps coarse (4 um), with a 10 um OOR limit that
// the largest GPE reaches in a few steps: a point is a handful of wear steps.
WearSpec life_spec(bool newton) {
  WearSpec s;
  s.speed = 25.0;
  s.initial[Y] = 1e-3;
  s.integrator.rtol = 1e-9;
  s.integrator.atol = 1e-13;
  s.wear.settle_revolutions = 20;
  s.wear.resettle_revolutions = 5;
  s.wear.n_rev = newton ? 1 : 2;
  s.wear.newton_resettle = newton;
  s.wear.max_depth = 4e-6;
  s.wear.limits.oor = 10e-6;
  s.wear.distance = 2e7;
  return s;
}

std::string life_csv(const std::vector<wear::LifePoint>& points) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("wheelset_work_lanes_" + std::to_string(::getpid()) + ".csv");
  results::write_life_csv(path.string(), points);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  return text.str();
}

// One simulation of the first wear step and of a later one on the worn profile (the state
// and the profile the scalar wear loop leaves after two steps), run by SegmentWorkRun with
// the trials scalar (AdaptiveRun::trial, its own error norm) against simulate_segment_work:
// the resumable run's pieces, observer, carried step and averaging are the scalar ones.
TEST(WorkLanes, SegmentWorkRunEqualsSimulateSegmentWork) {
  WearSpec s = life_spec(false);
  s.parameters.e_L = s.parameters.e_R = 4e-4;
  wear::WearState st = wear::initial_wear_state(s);
  for (int step = 0; step < 3; ++step) {
    const Model m = make_model(s.parameters, s.speed, WheelProfile(st.radius[LEFT]), WheelProfile(st.radius[RIGHT]));
    ASSERT_EQ(m.round_wheels, step == 0);
    wear::SegmentWorkRequest rq;
    rq.settle = step == 0 ? 3 : 1;
    rq.n_rev = 2;
    State x_scalar = st.x, x_run = st.x;
    std::vector<double> w_scalar[2], w_run[2];
    wear::SegmentWorkStatistics st_scalar, st_run;
    const wear::SimulationStatus a = wear::simulate_segment_work(m, s.integrator, rq, x_scalar, w_scalar, st_scalar);
    const integrate::AdaptiveOptions opt = integrate::adaptive_options(s.integrator);
    wear::SegmentWorkRun run(m, s.integrator, rq, x_run, w_run, st_run);
    while (run.next_trial()) {
      // the trial with try_step's arithmetic (dormand_prince_trial) computed outside the
      // run, as the lanes compute it, loaded as they load it
      auto& r = run.run();
      const integrate::DormandPrinceTrial<wear::WorkState> t =
          integrate::dormand_prince_trial(r.system(), r.state(), r.t(), r.h(), r.stepper().derivative_begin());
      r.trial_end() = t.x1;
      run.after_trial(integrate::detail::error_mean_square(t.err, r.state(), t.x1, opt.rtol, opt.atol), [&] {
        const wear::WorkState* const k[] = {&t.k3, &t.k4, &t.k5, &t.k6, &t.k7};
        for (int i = 3; i <= 7; ++i) r.stepper().stage(i) = *k[i - 3];
        r.stepper().loaded_trial(r.state(), r.t(), r.h(), t.x1);
      });
    }
    EXPECT_EQ(run.status(), a);
    for (int i = 0; i < state_size; ++i) EXPECT_EQ(bits(x_run[i]), bits(x_scalar[i])) << "step " << step << " x " << i;
    for (int j = 0; j < 2; ++j) {
      ASSERT_EQ(w_run[j].size(), w_scalar[j].size());
      for (std::size_t k = 0; k < w_run[j].size(); ++k)
        EXPECT_EQ(bits(w_run[j][k]), bits(w_scalar[j][k])) << "step " << step << " wheel " << j << " segment " << k;
    }
    EXPECT_EQ(st_run.steps, st_scalar.steps);
    EXPECT_EQ(st_run.rejected_steps, st_scalar.rejected_steps);
    EXPECT_EQ(st_run.revolutions, st_scalar.revolutions);
    EXPECT_EQ(bits(st_run.max_abs_y), bits(st_scalar.max_abs_y));
    wear::wear_step(s, st);
  }
}

// A 3 x 2 life map (GPE 0.1-0.4 mm, the largest reaching the OOR limit in a few steps, the
// others the distance) in lanes, on every compiled target, against the scalar path:
// life.csv byte for byte, with the revolutions' resettling and with the Newton start (its
// monodromy, probe and average runs, §23). About 2 s in all.
TEST(WorkLanes, LifeMapIsByteIdenticalToTheScalarPathOnEveryTarget) {
  for (bool newton : {false, true}) {
    const WearSpec s = life_spec(newton);
    ASSERT_TRUE(wear::life_lanes_apply(s));
    wear::LifeMapOptions o;
    o.gpes = {1e-4, 2.5e-4, 4e-4};
    o.betas = {0.0, 1.5};
    o.threads = 2;
    o.simd_lanes = false;
    const std::vector<wear::LifePoint> scalar = wear::life_map(s, o);
    const std::string expected = life_csv(scalar);
    int reached = 0;
    for (const wear::LifePoint& q : scalar) reached += q.end == wear::WearEnd::LimitOor;
    EXPECT_EQ(reached, 2) << "the largest GPE reaches the OOR limit, the others the distance";
    o.simd_lanes = true;
    for (std::int64_t target : targets()) {
      ForcedTarget forced(target);
      for (int threads : {1, 2}) {
        o.threads = threads;
        EXPECT_EQ(life_csv(wear::life_map(s, o)), expected)
            << lanes::target_name(target) << (newton ? ", Newton start" : "") << ", " << threads << " threads";
      }
    }
  }
}

// The lanes take the single wheelset's map on the paper's contact; a bogie, the track model,
// fixed steps or no event location keep the scalar path.
TEST(WorkLanes, ApplyToTheSingleWheelsetsPaperModelOnly) {
  const WearSpec s = life_spec(false);
  EXPECT_TRUE(wear::life_lanes_apply(s));
  WearSpec t = s;
  t.parameters.vertical.model = VerticalModel::Track;
  EXPECT_FALSE(wear::life_lanes_apply(t));
  t = s;
  t.parameters.vehicle.vehicle = Vehicle::bogie;
  EXPECT_FALSE(wear::life_lanes_apply(t));
  t = s;
  t.integrator.method = Method::RK4;
  EXPECT_FALSE(wear::life_lanes_apply(t));
  t = s;
  t.integrator.locate_events = false;
  EXPECT_FALSE(wear::life_lanes_apply(t));
}

}  // namespace
}  // namespace wheelset
