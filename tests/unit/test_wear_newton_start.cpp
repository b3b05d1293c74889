// The Newton start of later wear steps (docs/model.md §23, [wear] newton_resettle): it lands
// on the periodic forced response that the resettle revolutions approach geometrically, and
// a run that carries it through a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/results/wear_checkpoint.hpp"
#include "wheelset/wear/wear_loop.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

// e = 0.4 mm, beta = 45 deg (nothing symmetric) from wheels with 20 um of order 2 and 5 um
// of order 3 on the left, so the work changes from step to step and the carried state is
// off the new orbit by a step's move. 0.1 um per step: 10+ steps over 2,000 km.
Scenario fig8(const std::string& wear) {
  return input::parse_scenario(
      "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"45 deg\"\n[run]\nspeed = \"25 m/s\"\n"
      "[integrator]\nrtol = 1e-9\natol = 1e-13\n[wear]\ndistance = \"2000 km\"\noutput_interval = \"2000 km\"\n"
      "max_depth_per_step = \"0.1 um\"\nharmonics_L = \"2: 20 um; 3: 5 um, 40 deg\"\n" + wear,
      "test.toml");
}

WearState run(const Scenario& s) {
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  EXPECT_EQ(st.status, SimulationStatus::Ok);
  return st;
}

// The largest difference of the two runs' wear depth over both wheels, relative to the
// largest depth [-]. Both runs take the same steps (checked), so this is the work's error.
double depth_mismatch(const WearState& a, const WearState& b) {
  double depth = 0.0, diff = 0.0;
  for (int j = 0; j < 2; ++j)
    for (std::size_t k = 0; k < a.radius[j].size(); ++k) {
      depth = std::max(depth, a.initial_radius[j][k] - a.radius[j][k]);
      diff = std::max(diff, std::abs(a.radius[j][k] - b.radius[j][k]));
    }
  return diff / depth;
}

}  // namespace

TEST(WearNewtonStart, LandsWhereLongResettlingConvergesTo) {
  // Resettling by revolutions leaves the step's move times 0.65^n (the slowest mode,
  // docs/wear.md §2); 40 revolutions leave 3e-8 of it, a reference independent of the
  // Newton step. The default 10 revolutions leave ~1 %, which shows as ~1e-7 of the wear
  // depth (docs/wear.md §6). The Newton start must be at least 100 times closer to the
  // reference than the default, whose error it replaces (measured 3.5e-10 against 6.8e-7).
  const WearState ref = run(fig8("n_rev = 1\nresettle_revolutions = 40\n"));
  const WearState dflt = run(fig8("n_rev = 1\n"));
  const WearState newton = run(fig8("n_rev = 1\nnewton_resettle = true\n"));
  ASSERT_GT(ref.step, 8);
  ASSERT_EQ(newton.step, ref.step);
  ASSERT_EQ(dflt.step, ref.step);
  const double e_default = depth_mismatch(ref, dflt), e_newton = depth_mismatch(ref, newton);
  std::printf("%ld steps: wear depth vs 40 resettle revolutions: 10 revolutions %.3e, Newton %.3e\n", ref.step,
              e_default, e_newton);
  EXPECT_GT(e_default, 0.0);
  EXPECT_LT(e_newton, 0.01 * e_default);
  // 2 revolutions per step instead of 11: the work is in the revolutions
  EXPECT_LT(newton.stats.revolutions, ref.stats.revolutions / 4);
}

TEST(WearNewtonStart, CheckpointCarriesTheMonodromyBitForBit) {
  // A run stopped after 4 steps, written to a checkpoint and read back, ends with the same
  // profiles bit for bit as the run that went through (the monodromy is part of the state).
  const Scenario s = fig8("n_rev = 1\nnewton_resettle = true\n");
  const WearState through = run(s);
  WearState st = initial_wear_state(s);
  for (int i = 0; i < 4 && !wear_finished(s, st); ++i) wear_step(s, st);
  ASSERT_FALSE(wear_finished(s, st));
  ASSERT_TRUE(st.has_monodromy);
  results::CheckpointMeta meta;
  WearState back;
  results::parse_checkpoint(results::checkpoint_text(st, meta), "test", back, meta);
  EXPECT_TRUE(back.monodromy == st.monodromy);
  while (!wear_finished(s, back)) wear_step(s, back);
  EXPECT_EQ(back.step, through.step);
  EXPECT_EQ(back.radius[0], through.radius[0]);
  EXPECT_EQ(back.radius[1], through.radius[1]);
}
