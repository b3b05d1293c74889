// The track model (docs/model.md §17) on the profiles' contact table (§27) in the SIMD lanes
// (lanes/lane_step.hpp's try_table_track_steps) against its scalar path (TrackWheelsetSystem
// on a table, run_attractor_on_vertical_model). The lanes run the scalar path's text
// (model/track/system.hpp's vertical half, model/table_forces.hpp), so the claim is bitwise
// equality: every comparison is of the bits, with no tolerance.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/track/system.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::targets, wheelset::lanes_test::ForcedTarget,
    wheelset::lanes_test::s1002_table;

Parameters track_on_table(const std::shared_ptr<const ContactTableLookup>& table, double gpe, double beta_deg) {
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  p.contact_table = table;
  p.e_L = p.e_R = gpe;
  p.beta = beta_deg * std::numbers::pi / 180.0;
  return p;
}

}  // namespace

// One trial step of 8 lanes against TrackWheelsetSystem's try_step on the table: each lane its
// own run (speed, GPE, beta), the table with each contact's patch (fixed and Hertz, the Hertz
// patch on the Hertz loads) and without it side by side, y on the tread, in flange contact and
// beyond the table's 12 mm, each wheel lifted (N = 0), a contact branch continued below zero
// compression, and two lanes on an irregular track (each wheel's lookup at its own y_j, the
// compression with the rail's height, §28.5) beside ideal ones.
TEST(TableTrackLanes, TrialStepEqualsTheScalarPathOnEveryTarget) {
  const Parameters base;
  const auto with_patch = s1002_table(base, true), without = s1002_table(base, false);
  const double y[lanes::max_lanes] = {1e-3, -2.5e-3, 6.3e-3, -6.8e-3, 8.5e-3, 12.6e-3, -13e-3, 3e-4};
  std::vector<Model> models;
  std::vector<TrackState> x0;
  bool contact[lanes::max_lanes][2];
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p = track_on_table(i % 3 == 2 ? without : with_patch, 2.5e-4 * i, 15.0 * i);
    if (i == 4 || i == 6) p.contact.patch = PatchModel::hertz;
    if (i == 1 || i == 3) {
      p.irregularity.spectrum = IrregularitySpectrum::erri_low;
      p.irregularity.seed = 5;
      p.irregularity.length = 240.0;
    }
    models.push_back(make_model(p, 30.0 + 30.0 * i));
    TrackState x = TrackState::Zero();
    x.head<state_size>() << 1e-4 * i, y[i], 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    for (int k = 0; k < vertical_dofs; ++k) {
      x[vertical_position_offset + k] = 1e-6 * ((k + i) % 5 - 2);
      x[vertical_velocity_offset + k] = 1e-3 * ((2 * k + i) % 7 - 3);
    }
    contact[i][LEFT] = contact[i][RIGHT] = true;
    if (i == 3) {  // the left wheel lifted: its rail 0.3 mm below the wheel
      contact[i][LEFT] = false;
      x[vertical_position_offset + VZR_L] = 3e-4;
    }
    if (i == 4) contact[i][RIGHT] = false;
    if (i == 7) x[vertical_position_offset + VZR_R] = 2e-4;  // on the contact branch, compression < 0
    x0.push_back(x);
  }
  // the continued branch is exercised: lane 7's right compression is negative in contact
  EXPECT_LT(hertz_compression(models[7].track, x0[7].data() + vertical_position_offset, RIGHT), 0.0);
  const double t0 = 0.4, h = 2e-4;
  std::vector<TrackState> k1(x0.size()), x1(x0.size()), err(x0.size()), k7(x0.size());
  for (int i = 0; i < lanes::max_lanes; ++i) {
    TrackWheelsetSystem sys(models[i]);
    sys.set_region({-1, 1, contact[i][LEFT] ? 1 : -1, contact[i][RIGHT] ? 1 : -1});
    integrate::DormandPrince54<TrackState> dp;
    dp.init(sys, x0[i], t0);
    k1[i] = dp.derivative_begin();
    dp.try_step(sys, x0[i], t0, h, x1[i], err[i]);
    k7[i] = dp.derivative_end();
  }
  const auto all = targets();
  ASSERT_FALSE(all.empty());
  for (std::int64_t target : all) {
    ForcedTarget forced(target);
    lanes::LaneConstants consts{};
    lanes::TrackLaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    for (int i = 0; i < lanes::max_lanes; ++i) {
      lanes::set_lane_model(consts, i, models[i]);
      lanes::set_track_lane_step(batch, i, x0[i], k1[i], t0, h, FlangeBranch::Free, models[i].p.delta,
                                 contact[i][LEFT], contact[i][RIGHT]);
      lanes::set_track_lane_rails(batch, i, models[i], t0, h);
    }
    lanes::try_table_track_steps(consts, batch);
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i)
      for (int r = 0; r < track_state_size; ++r) {
        const std::string what = name + " lane " + std::to_string(i) + " component " + std::to_string(r);
        EXPECT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << what;
        EXPECT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << what;
        EXPECT_EQ(bits(batch.k[7][r][i]), bits(k7[i][r])) << what;
      }
  }
}

// Whole runs of the track model on S1002's table (each contact's patch), from rest and from the
// hunting state, below and above the table's v_cr (§27.7), with and without GPE (hunting
// at 220 m/s, with 1 mm of GPE lifting a wheel: the contact-loss events), 8 jobs in 3
// lanes refilled as runs end, on every target, against run_attractor_on_vertical_model one by
// one. Short runs (settle and window 0.3 s): the claim does not depend on their length.
TEST(TableTrackLanes, RunsInLanesEqualTheScalarPathOnEveryTarget) {
  const auto table = s1002_table(Parameters{}, true);
  AttractorOptions o;
  o.settle = 0.3;
  o.window = 0.3;
  std::vector<Model> models;
  for (double v : {60.0, 220.0})
    for (double e : {0.0, 1e-3}) models.push_back(make_model(track_on_table(table, e, 45.0), v));
  std::vector<lanes::AttractorJob> jobs;
  for (const Model& m : models) {
    // the sweeps take them to the lanes on the wide targets only, as the cone's track model
    EXPECT_EQ(lanes::lanes_apply(m, o), lanes::vector_lanes() >= lanes::track_lanes_min_width);
    jobs.push_back({&m, rest_state()});
    jobs.push_back({&m, hunting_state(m.p)});
  }
  std::vector<AttractorResult> scalar;
  bool hunting = false, lost = false;
  for (const lanes::AttractorJob& j : jobs) {
    scalar.push_back(run_attractor_on_vertical_model(*j.model, j.x0, o));
    hunting = hunting || scalar.back().hunting;
    // a located contact-loss event gives N = 0, an unloading of 1 (§17)
    lost = lost || scalar.back().envelope.max_unloading >= 1.0;
  }
  // the runs span the cases: hunting above v_cr, and a wheel lifted by GPE while hunting
  EXPECT_TRUE(hunting);
  EXPECT_TRUE(lost);
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    const std::vector<AttractorResult> in_lanes = lanes::run_attractors_in_lanes(jobs, o, 3);
    ASSERT_EQ(in_lanes.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const std::string what = std::string(lanes::target_name(target)) + " run " + std::to_string(k);
      const AttractorResult &a = scalar[k], &b = in_lanes[k];
      for (int i = 0; i < state_size; ++i) EXPECT_EQ(bits(a.end_state[i]), bits(b.end_state[i])) << what;
      EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
      const SafetyEnvelope &e = a.envelope, &f = b.envelope;
      for (auto [p, q] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                          {e.max_YQ, f.max_YQ}, {e.max_unloading, f.max_unloading}})
        EXPECT_EQ(bits(p), bits(q)) << what;
      EXPECT_EQ(e.wheel_lift, f.wheel_lift) << what;
      EXPECT_EQ(a.hunting, b.hunting) << what;
      EXPECT_EQ(a.strobe.size(), b.strobe.size()) << what;
    }
  }
}

}  // namespace wheelset
