// The wear-dynamics loop (docs/model.md §8): mass balance, uniform wear without GPE,
// equivariance under turning the GPEs, convergence in the wear step, exact end distance.
// Distances are short (hundreds to a few thousand km) and tolerances coarse enough for
// the test to run in seconds; each bound says where it comes from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/initial_profile.hpp"
#include "wheelset/wear/profile_analysis.hpp"
#include "wheelset/wear/wear_loop.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

constexpr double pi = std::numbers::pi;

WearState run(const Scenario& s) {
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  EXPECT_EQ(st.status, SimulationStatus::Ok);
  return st;
}

Scenario paper(const std::string& wear, const std::string& extra_params = "") {
  return input::parse_scenario("[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n" + extra_params +
                            "[run]\nspeed = \"25 m/s\"\n[integrator]\nrtol = 1e-9\natol = 1e-13\n[wear]\n" + wear,
                        "test.toml");
}

}  // namespace

TEST(WearLoop, MassBalance) {
  // worn mass = k_w x frictional work, and = rho * T * (radius removed): the three are
  // computed along different paths (per-step sums of k_w N sum(W), of N sum(W), and the
  // profile difference at the end). Round-off: radii 0.457 m minus ~1e-6 m removals lose
  // ~ 0.457/1e-6 * 1e-16 = 5e-11 relative; 1e-9 leaves a margin.
  const Scenario s = paper("distance = \"3000 km\"\nmax_depth_per_step = \"0.5 um\"\n");
  const WearState st = run(s);
  const Parameters& p = s.parameters;
  const double T = p.r0 * (2 * pi / p.n_seg) * p.c;
  ASSERT_GT(st.step, 3);
  for (int j = 0; j < 2; ++j) {
    double removed = 0;
    for (int k = 0; k < p.n_seg; ++k) removed += st.initial_radius[j][k] - st.radius[j][k];
    EXPECT_GT(st.worn_mass[j], 0.0);
    EXPECT_NEAR(st.worn_mass[j], p.k_w * st.work[j], 1e-12 * st.worn_mass[j]);
    EXPECT_NEAR(st.worn_mass[j], p.rho * T * removed, 1e-9 * st.worn_mass[j]);
  }
}

TEST(WearLoop, NoGpeGivesUniformWear) {
  // e = 0 and a wheel radius difference of 0.1 mm (+-0.05 mm): the wheelset settles to a
  // steady yawed and shifted equilibrium with constant creepage, so every segment does
  // the same work. What is left is the settling transient of the first step (60
  // revolutions, decayed to ~1e-11) and round-off (measured: OOR exactly 0, the segment
  // passages are equally long and the state is constant);
  // the bound is 1e-3 of the mean wear depth.
  const Scenario s = input::parse_scenario(
      "[wear]\ndistance = \"2000 km\"\nradius_offset_L = \"0.05 mm\"\nradius_offset_R = \"-0.05 mm\"\n", "test.toml");
  const WearState st = run(s);
  ASSERT_GT(st.step, 2);
  for (int j = 0; j < 2; ++j) {
    const ProfileStats now = analyse_profile(st.radius[j]);
    const ProfileStats was = analyse_profile(st.initial_radius[j]);
    const double depth = was.mean - now.mean;
    EXPECT_GT(depth, 1e-7) << "wheel " << j;  // there is wear to speak of
    std::printf("wheel %d: mean wear depth %.4e m, OOR %.3e of it (%ld steps)\n", j, depth, now.oor_pp / depth, st.step);
    EXPECT_LT(now.oor_pp, 1e-3 * depth) << "wheel " << j;
  }
}

TEST(WearLoop, TurningTheGpesTurnsTheWearPattern) {
  // Both GPEs turned by m = 7 segments (42 deg), with an initial order-3 out-of-roundness
  // turned along (phase + 3 * 42 deg), beta = 45 deg so that nothing is symmetric. The
  // worn profile must be the unturned one shifted by 7 segments. The two runs differ
  // numerically: the masses sit 7 segments further on at t = 0 (sigma_L), so every wear
  // step starts its resettling from a different phase of the previous orbit. What is left of that
  // transient after the 10 resettle revolutions (the slowest mode, longitudinal, decays
  // at ~3.8 1/s: factor ~0.013) is measured ~4e-7 to 6e-7 of the wear depth (~1e-5 with 2
  // revolutions); integration error (rtol 1e-9) is far below. Bound 1e-5 of the depth.
  // A wrong turn direction of the profile changes the feedback and fails by ~1e-1.
  const std::string common =
      "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.3 mm\"\nbeta = \"45 deg\"\n[integrator]\nrtol = 1e-9\n"
      "atol = 1e-13\n[wear]\ndistance = \"3000 km\"\n";
  const Scenario a = input::parse_scenario(common + "harmonics_L = \"3: 20 um, 10 deg\"\n", "a.toml");
  const Scenario b = input::parse_scenario(common + "harmonics_L = \"3: 20 um, 136 deg\"\ngpe_angle = \"42 deg\"\n", "b.toml");
  ASSERT_EQ(gpe_shift_segments(b.parameters.n_seg, b.wear.gpe_angle), 7);
  const WearState A = run(a), B = run(b);
  const int n = a.parameters.n_seg;
  for (int j = 0; j < 2; ++j) {
    double depth = 0, diff = 0;
    for (int k = 0; k < n; ++k) {
      const int ka = ((k - 7) % n + n) % n;
      EXPECT_NEAR(B.initial_radius[j][k], A.initial_radius[j][ka], 1e-17) << "initial profile turned";
      depth = std::max(depth, A.initial_radius[j][ka] - A.radius[j][ka]);
      diff = std::max(diff, std::abs((B.initial_radius[j][k] - B.radius[j][k]) - (A.initial_radius[j][ka] - A.radius[j][ka])));
    }
    EXPECT_GT(depth, 0.5e-6);
    std::printf("wheel %d: max wear depth %.4e m, turned-pattern mismatch %.3e of it\n", j, depth, diff / depth);
    EXPECT_LT(diff, 1e-5 * depth) << "wheel " << j;
  }
  // and the pattern is not trivially uniform: it really turned
  const ProfileStats sa = analyse_profile(A.radius[1]);
  EXPECT_GT(sa.oor_pp, 0.1e-6);
}

TEST(WearLoop, GpeAngleIsTheLeftMassPhaseParameter) {
  // [wear] gpe_angle maps onto the model parameter sigma_L: the same run, bit for bit.
  const std::string common =
      "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.3 mm\"\nbeta = \"45 deg\"\n%s[wear]\ndistance = \"300 km\"\n"
      "harmonics_L = \"3: 20 um, 10 deg\"\n%s";
  char a[512], b[512];
  std::snprintf(a, sizeof a, common.c_str(), "", "gpe_angle = \"42 deg\"\n");
  std::snprintf(b, sizeof b, common.c_str(), "sigma_L = \"42 deg\"\n", "");
  const WearState A = run(input::parse_scenario(a, "a.toml")), B = run(input::parse_scenario(b, "b.toml"));
  ASSERT_GT(A.step, 0);
  EXPECT_EQ(A.radius[0], B.radius[0]);
  EXPECT_EQ(A.radius[1], B.radius[1]);
}

TEST(WearLoop, HalvingTheWearStepChangesTheOorByLessThanTwoPercent) {
  // 12,000 km of the paper case from a profile with 10 um of order 2 (so that the
  // feedback of the profile on the wear is in play): max depth per step 2 um vs 1 um.
  const std::string w = "distance = \"12000 km\"\noutput_interval = \"12000 km\"\nharmonics_L = \"2: 10 um\"\nharmonics_R = \"2: 10 um, 90 deg\"\n";
  const WearState c = run(paper(w + "max_depth_per_step = \"2 um\"\n"));
  const WearState f = run(paper(w + "max_depth_per_step = \"1 um\"\n"));
  EXPECT_GT(f.step, c.step);
  for (int j = 0; j < 2; ++j) {
    const double oc = analyse_profile(c.radius[j]).oor_pp, of = analyse_profile(f.radius[j]).oor_pp;
    std::printf("wheel %d: OOR %.6e m (2 um steps, %ld) vs %.6e m (1 um, %ld): %.3g %%\n", j, oc, c.step, of, f.step,
                100 * std::abs(oc - of) / of);
    EXPECT_LT(std::abs(oc - of), 0.02 * of) << "wheel " << j << ": " << oc << " vs " << of;
  }
}

TEST(WearLoop, EndsExactlyOnTheDistanceAndTheSnapshots) {
  // 1234.5 km with snapshots every 400 km: steps end on 400, 800, 1200 and 1234.5 km
  const Scenario s = paper("distance = \"1234.5 km\"\noutput_interval = \"400 km\"\nmax_depth_per_step = \"0.2 um\"\n");
  WearState st = initial_wear_state(s);
  std::vector<double> marks;
  while (!wear_finished(s, st))
    if (wear_step(s, st).on_snapshot) marks.push_back(st.distance);
  ASSERT_EQ(marks.size(), 4u);
  EXPECT_EQ(marks[0], 400e3);
  EXPECT_EQ(marks[1], 800e3);
  EXPECT_EQ(marks[2], 1200e3);
  EXPECT_EQ(marks[3], 1234.5e3);
  EXPECT_EQ(st.distance, s.wear.distance);
  EXPECT_LE(st.last_step_revolutions * st.last_max_dr, s.wear.max_depth * (1 + 1e-12));
}
