// The profiles' contact table in the SIMD lanes (docs/model.md §27; lanes/lane_step.hpp's
// try_table_steps): the lanes run model/table_forces.hpp, the scalar path's text, with each
// lane's lookup on its own interval, so a trial step and whole runs equal the scalar path bit
// for bit on every Highway target. Every comparison is of the bits, with no tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/equations_of_motion.hpp"

#include "lanes_test_support.hpp"

using namespace wheelset;

namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::s1002_table, wheelset::lanes_test::targets;

void expect_same_run(const AttractorResult& a, const AttractorResult& b, const std::string& what) {
  for (int i = 0; i < 6; ++i) EXPECT_EQ(bits(a.end_state[i]), bits(b.end_state[i])) << what << " state " << i;
  EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
  const SafetyEnvelope &e = a.envelope, &f = b.envelope;
  for (auto [x, y] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                      {e.max_YQ, f.max_YQ}, {e.max_SumY, f.max_SumY}, {e.max_wheel_load, f.max_wheel_load}})
    EXPECT_EQ(bits(x), bits(y)) << what;
  EXPECT_EQ(e.wheel_lift, f.wheel_lift) << what;
  EXPECT_EQ(a.hunting, b.hunting) << what;
  EXPECT_EQ(a.strobe.size(), b.strobe.size()) << what;
}

}  // namespace

// One trial step in 8 lanes against DormandPrince54::try_step on WheelsetSystem: each lane its
// own run (speed, GPE, beta), on S1002's table with each contact's patch (fixed and Hertz) and
// without it side by side, at y on the tread, in two-point contact and flange contact (beyond
// 6 mm), beyond the table's 12 mm (its linear continuation), a wheel lifted by 3 mm of GPE, and
// two lanes on an irregular track beside ideal ones.
TEST(TableLanes, TrialStepEqualsTheScalarPathOnEveryTarget) {
  Parameters base;
  const auto with_patch = s1002_table(base, true), without = s1002_table(base, false);
  const double y[lanes::max_lanes] = {1e-3, -2.5e-3, 6.3e-3, -6.8e-3, 8.5e-3, 12.6e-3, -13e-3, 3e-4};
  std::vector<Model> models;
  std::vector<State> x0;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p = base;
    p.contact_table = i % 3 == 2 ? without : with_patch;
    if (i == 4) p.contact.patch = PatchModel::hertz;
    if (i == 1 || i == 3) {  // on an ERRI low track: each wheel's lookup at its own y_j (§28.5)
      p.irregularity.spectrum = IrregularitySpectrum::erri_low;
      p.irregularity.seed = 5;
      p.irregularity.length = 240.0;
    }
    p.e_L = p.e_R = i == 7 ? 3e-3 : 2e-4 * i;
    p.beta = 0.3 * i;
    models.push_back(make_model(p, 40.0 + 20.0 * i));
    ASSERT_TRUE(lanes::lanes_apply(models.back(), AttractorOptions{})) << i;
    State x;
    x << 1e-4 * i, y[i], 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    x0.push_back(x);
  }
  // a start where lane 7's left wheel is lifted (its load goes negative once a revolution)
  double t0 = 0.4;
  while (normal_loads(models[7], t0)[0] > 0.0 && t0 < 0.6) t0 += 1e-4;
  const double h = 2e-4;
  const integrate::AdaptiveOptions tol = integrate::adaptive_options(AttractorOptions{}.flow);
  std::vector<State> x1(x0.size()), err(x0.size()), k1(x0.size()), k7(x0.size());
  for (int i = 0; i < lanes::max_lanes; ++i) {
    WheelsetSystem sys(models[i]);
    sys.set_region({-1, 1});
    integrate::DormandPrince54<State> dp;
    dp.init(sys, x0[i], t0);
    k1[i] = dp.derivative_begin();
    dp.try_step(sys, x0[i], t0, h, x1[i], err[i]);
    k7[i] = dp.derivative_end();
  }
  EXPECT_LE(normal_loads(models[7], t0)[0], 0.0);  // the lanes hold a lifted wheel
  for (std::int64_t target : targets()) {
    lanes::force_target(target);
    lanes::LaneConstants consts{};
    lanes::LaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    batch.rtol = tol.rtol;
    batch.atol = tol.atol;
    for (int i = 0; i < lanes::max_lanes; ++i) {
      lanes::set_lane_model(consts, i, models[i]);
      lanes::set_lane_step(batch, i, x0[i], k1[i], t0, h, FlangeBranch::Free, models[i].p.delta);
      lanes::set_lane_rails(batch, i, models[i], t0, h);
    }
    lanes::try_table_steps(consts, batch);
    lanes::force_target(0);
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i)
      for (int r = 0; r < state_size; ++r) {
        const std::string what = name + " lane " + std::to_string(i) + " component " + std::to_string(r);
        EXPECT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << what;
        EXPECT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << what;
        EXPECT_EQ(bits(batch.k[7][r][i]), bits(k7[i][r])) << what;
      }
    for (int i = 0; i < lanes::max_lanes; ++i)
      EXPECT_EQ(bits(batch.err_mean_square[i]),
                bits(integrate::detail::error_mean_square(err[i], x0[i], x1[i], tol.rtol, tol.atol)))
          << name << " lane " << i;
  }
}

// Whole runs on S1002's table (each contact's patch), from rest and from the hunting state,
// below and above the table's v_cr (docs/model.md §27.7: 142.9 m/s), with and without GPE: in
// the lanes of each target against run_attractor_on_vertical_model one by one. The runs above
// v_cr hunt into flange contact (checked).
TEST(TableLanes, RunsInLanesEqualTheScalarPathOnEveryTarget) {
  Parameters base;
  base.contact_table = s1002_table(base, true);
  base.beta = 0.8;
  AttractorOptions o;
  o.settle = 0.4;
  o.window = 0.4;
  std::vector<Model> models;
  for (double v : {60.0, 220.0})
    for (double e : {0.0, 1e-3}) {
      Parameters p = base;
      p.e_L = p.e_R = e;
      models.push_back(make_model(p, v));
    }
  std::vector<lanes::AttractorJob> jobs;
  for (const Model& m : models) {
    ASSERT_TRUE(lanes::lanes_apply(m, o));
    jobs.push_back({&m, rest_state()});
    jobs.push_back({&m, hunting_state(m.p)});
  }
  std::vector<AttractorResult> scalar;
  double flange = 0.0;
  for (const lanes::AttractorJob& j : jobs) {
    scalar.push_back(run_attractor_on_vertical_model(*j.model, j.x0, o));
    flange = std::max(flange, scalar.back().envelope.flange_contact_fraction);
  }
  // some run is in flange contact (beyond the table's flange clearance, §27.4)
  EXPECT_GT(flange, 0.0);
  for (std::int64_t target : targets()) {
    lanes::force_target(target);
    // fewer slots than runs: lanes are refilled as runs end
    const std::vector<AttractorResult> in_lanes = lanes::run_attractors_in_lanes(jobs, o, 4);
    lanes::force_target(0);
    ASSERT_EQ(in_lanes.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k)
      expect_same_run(scalar[k], in_lanes[k], std::string(lanes::target_name(target)) + " run " + std::to_string(k));
  }
}

// The table's runs the lanes do not take: other laws and spin (their right-hand sides are the
// dispatcher's, docs/model.md §14); the track model only on the wide targets, as on the cone
// (tests/unit/test_table_track_lanes.cpp).
TEST(TableLanes, LanesApplyToVermeulenJohnsonOnly) {
  Parameters p;
  p.contact_table = s1002_table(p, true);
  EXPECT_TRUE(lanes::lanes_apply(make_model(p, 100.0), AttractorOptions{}));
  Parameters polach = p;
  polach.contact.law = CreepLaw::polach;
  EXPECT_FALSE(lanes::lanes_apply(make_model(polach, 100.0), AttractorOptions{}));
  Parameters track = p;
  track.vertical.model = VerticalModel::Track;
  EXPECT_EQ(lanes::lanes_apply(make_model(track, 100.0), AttractorOptions{}),
            lanes::vector_lanes() >= lanes::track_lanes_min_width);
  Parameters hertz_without_patch = p;
  hertz_without_patch.contact_table = s1002_table(p, false);
  hertz_without_patch.contact.patch = PatchModel::hertz;
  EXPECT_FALSE(lanes::lanes_apply(make_model(hertz_without_patch, 100.0), AttractorOptions{}));
}
