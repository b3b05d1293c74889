// The variational equations (analysis/variational.hpp: x, Phi = dx/dx0, s = dx/dv) in the SIMD
// lanes (lanes/variational_lanes.hpp) against their scalar path (VariationalSystem,
// DormandPrince54), and whole flow maps through the lanes' batcher against
// flow_with_sensitivity. The claim is bitwise equality (docs/performance.md, "SIMD lanes"), so
// every comparison is of the bits: no tolerance.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "wheelset/analysis/variational.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/variational_batcher.hpp"
#include "wheelset/lanes/variational_lanes.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using lanes_test::bits, lanes_test::targets, lanes_test::ForcedTarget;

// One trial step of 8 lanes, each on its own speed, GPE, phase and flange branch, against
// DormandPrince54<VariationalState>::try_step on VariationalSystem locked to the same branch:
// every stage the stepper keeps, x1 and err. The lanes cover the creep law's three cases
// (model/jacobian.hpp: zero creepage at the centred state, below saturation, saturated at a
// large lateral velocity) and both flange branches.
TEST(VariationalLanes, TrialStepEqualsScalarOnEveryTarget) {
  struct Case {
    Model model;
    VariationalState z;
    FlangeBranch branch;
    double t0, h;
  };
  std::vector<Case> cases;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p;
    p.e_L = p.e_R = i == 0 ? 0.0 : 1e-4 * i;
    p.beta = 0.3 * i;
    p.sigma_L = 0.1 * i;
    const double speed = 30.0 + 20.0 * i;
    State x;
    x << 1e-4 * i, 2e-3 * (i - 3), 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    if (i == 0) x.setZero();          // zero creepage (the law's limit)
    if (i == 6) x[YDOT] = 5.0;        // saturated
    FlangeBranch branch = FlangeBranch::Free;
    if (i == 2) {
      x[Y] = 9.5e-3;
      branch = FlangeBranch::Left;
    }
    if (i == 5) {
      x[Y] = -9.4e-3;
      branch = FlangeBranch::Right;
    }
    VariationalState z = VariationalSystem::initial(x);
    // a Phi and s away from (I, 0), as after some steps
    for (int r = state_size; r < variational_size; ++r) z[r] += 1e-3 * ((r * (i + 3)) % 7 - 3);
    cases.push_back({make_model(p, speed), z, branch, i == 0 ? 0.0 : 0.37 * i + 0.01, 2e-5 * (1 + i)});
  }
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    const std::string name = lanes::target_name(target);
    for (bool with_speed : {true, false}) {
      lanes::LaneConstants consts{};
      lanes::VariationalLaneBatch batch{};
      batch.lanes = lanes::max_lanes;
      batch.with_speed = with_speed;
      for (int i = 0; i < lanes::max_lanes; ++i) lanes::set_lane_model(consts, i, cases[i].model);
      std::vector<integrate::DormandPrince54<VariationalState>> scalar(cases.size());
      std::vector<VariationalState> x1(cases.size()), err(cases.size());
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const Case& c = cases[i];
        VariationalSystem sys(c.model, with_speed);
        sys.set_region({c.branch == FlangeBranch::Left ? 1 : -1, c.branch == FlangeBranch::Right ? -1 : 1});
        scalar[i].init(sys, c.z, c.t0);
        lanes::set_variational_lane_step(batch, i, c.z.data(), scalar[i].derivative_begin().data(), c.t0, c.h,
                                         c.branch, c.model.p.delta);
        scalar[i].try_step(sys, c.z, c.t0, c.h, x1[i], err[i]);
      }
      lanes::try_variational_steps(consts, batch);
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const std::string lane = name + (with_speed ? ", with s" : ", without s") + ", lane " + std::to_string(i);
        for (int r = 0; r < lanes::n_variational_state; ++r) {
          ASSERT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << lane << " x1 " << r;
          ASSERT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << lane << " err " << r;
          for (int s = 2; s <= 7; ++s)
            ASSERT_EQ(bits(batch.k[s][r][i]), bits(scalar[i].stage(s)[r])) << lane << " k" << s << " " << r;
        }
      }
      // the sensitivities moved: the comparison is not of zeros
      EXPECT_NE(batch.k[7][VariationalSystem::phi_offset + 4][3], 0.0) << name;
      if (with_speed) {
        EXPECT_NE(batch.k[7][VariationalSystem::speed_offset + 4][3], 0.0) << name;
      }
    }
  }
}

// The continuation's flow maps through the batcher (lanes/variational_batcher.hpp) from 12
// threads at once against flow_with_sensitivity on this thread: x, Phi, dx/dv and the step
// counts, bit for bit, on every target where the lanes apply (variational_lanes_apply; on the
// others the batcher is the scalar path itself). The runs differ in speed, start and length, so
// they end at different steps and the drivers refill their lanes; the largest starts reach the
// flange (delta = 9.1 mm), so event location inside a lane's run is covered.
TEST(VariationalLanes, BatcherGivesFlowWithSensitivityBitForBit) {
  constexpr int runs = 12;
  std::vector<Model> models;
  std::vector<State> starts;
  for (int i = 0; i < runs; ++i) {
    models.push_back(make_model(Parameters{}, 40.0 + 10.0 * i));
    State x;
    x << 0.0, 1e-3 * (i + 1), -2e-4 * i, 0.0, 0.02 * (i - 5), 0.0;
    starts.push_back(x);
  }
  auto duration = [](int i) { return 0.1 + 0.03 * i; };  // [s]
  std::vector<FlowSensitivity> scalar;
  long events = 0;
  for (int i = 0; i < runs; ++i) {
    scalar.push_back(flow_with_sensitivity(models[i], starts[i], 0.0, duration(i), flow_settings, true));
    events += scalar.back().stats.events;
  }
  EXPECT_GT(events, 0) << "no run reached the flange";
  int checked = 0;
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    if (!lanes::variational_lanes_apply(models[0], flow_settings, true)) continue;
    ++checked;
    for (int drivers : {1, 2}) {
      const std::string where = std::string(lanes::target_name(target)) + ", " + std::to_string(drivers) + " driver(s)";
      std::vector<FlowSensitivity> in_lanes(runs);
      {
        lanes::VariationalBatcher batcher(drivers);
        std::vector<std::thread> clients;
        for (int i = 0; i < runs; ++i)
          clients.emplace_back([&, i] {
            in_lanes[i] = batcher.flow(models[i], starts[i], 0.0, duration(i), flow_settings, true);
          });
        for (std::thread& c : clients) c.join();
      }
      for (int i = 0; i < runs; ++i) {
        const FlowSensitivity &a = in_lanes[i], &b = scalar[i];
        const std::string run = where + ", run " + std::to_string(i);
        ASSERT_TRUE(a.ok && b.ok) << run;
        EXPECT_EQ(a.stats.accepted, b.stats.accepted) << run;
        EXPECT_EQ(a.stats.rejected, b.stats.rejected) << run;
        EXPECT_EQ(a.stats.events, b.stats.events) << run;
        for (int r = 0; r < state_size; ++r) {
          ASSERT_EQ(bits(a.x[r]), bits(b.x[r])) << run << " x " << r;
          ASSERT_EQ(bits(a.dx_dv[r]), bits(b.dx_dv[r])) << run << " dx/dv " << r;
          for (int c = 0; c < state_size; ++c) ASSERT_EQ(bits(a.Phi(r, c)), bits(b.Phi(r, c))) << run << " Phi " << r;
        }
      }
    }
  }
  if (checked == 0) GTEST_SKIP() << "no target of lanes::variational_lanes_min_width doubles on this CPU";
}

}  // namespace
}  // namespace wheelset
