// The wheelset with its frictional work (docs/model.md §8) in the SIMD lanes
// (lanes/work_lanes.hpp) against its scalar path (FrictionalWorkSystem, DormandPrince54,
// simulate_segment_work, the life map with --scalar). The claim is bitwise equality
// (docs/performance.md, "SIMD lanes"), so every comparison is of the bits: no tolerance.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/work_lanes.hpp"
#include "wheelset/wear/frictional_work_system.hpp"

namespace wheelset {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

std::vector<std::int64_t> targets() {
  std::vector<std::int64_t> out;
  for (std::int64_t t = lanes::supported_targets(); t != 0; t &= t - 1) out.push_back(t & ~(t - 1));
  return out;
}

struct ForcedTarget {
  explicit ForcedTarget(std::int64_t t) { lanes::force_target(t); }
  ~ForcedTarget() { lanes::force_target(0); }
};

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

}  // namespace
}  // namespace wheelset
