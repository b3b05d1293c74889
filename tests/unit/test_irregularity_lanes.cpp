// Irregular tracks in the SIMD lanes (docs/model.md §28.5, docs/architecture.md "Physics for
// the scalar path and the lanes"): the rails enter the lanes' right-hand side through the same
// hooks as the scalar path's, so a run in a lane equals run_attractor bit for bit, on every
// Highway target, with lanes on ideal and irregular tracks side by side, on the rigid and the
// track model (§17); and a stability map
// on an irregular track gives the same points with the lanes on and off (its points run on
// the scalar path, docs/model.md §28.8). Every comparison is
// of the bits, with no tolerance.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"
#include "wheelset/sweeps/stability_map.hpp"

#include "lanes_test_support.hpp"

using namespace wheelset;

namespace {

using wheelset::lanes_test::bits;

void expect_same_run(const AttractorResult& a, const AttractorResult& b, const std::string& what) {
  for (int i = 0; i < 6; ++i) EXPECT_EQ(bits(a.end_state[i]), bits(b.end_state[i])) << what << " state " << i;
  EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
  const SafetyEnvelope &e = a.envelope, &f = b.envelope;
  for (auto [x, y] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                      {e.max_YQ, f.max_YQ}, {e.max_SumY, f.max_SumY}, {e.max_wheel_load, f.max_wheel_load},
                      {e.max_unloading, f.max_unloading}})
    EXPECT_EQ(bits(x), bits(y)) << what;
  EXPECT_EQ(e.wheel_lift, f.wheel_lift) << what;
  EXPECT_EQ(a.hunting, b.hunting) << what;
  EXPECT_EQ(a.derailed, b.derailed) << what;
  EXPECT_EQ(a.strobe.size(), b.strobe.size()) << what;
}

Parameters on_track(IrregularitySpectrum spectrum, std::uint64_t realisation, double scale) {
  Parameters p;
  p.irregularity.spectrum = spectrum;
  p.irregularity.seed = 5;
  p.irregularity.realisation = realisation;
  p.irregularity.scale = scale;
  p.irregularity.length = 240.0;
  return p;
}

// Both runs of each model (from rest and from the hunting state) on the scalar path, then in
// `slots` lanes on each supported target, each lane's run against the scalar one; returns the
// scalar runs.
std::vector<AttractorResult> expect_lanes_equal_the_scalar_path(const std::vector<Model>& models,
                                                                 const AttractorOptions& o, int slots) {
  std::vector<lanes::AttractorJob> jobs;
  for (const Model& m : models) {
    EXPECT_TRUE(lanes::lanes_apply(m, o));
    jobs.push_back({&m, rest_state()});
    jobs.push_back({&m, hunting_state(m.p)});
  }
  std::vector<AttractorResult> scalar;
  for (const lanes::AttractorJob& j : jobs) scalar.push_back(run_attractor_on_vertical_model(*j.model, j.x0, o));
  for (std::int64_t targets = lanes::supported_targets(); targets != 0; targets &= targets - 1) {
    const std::int64_t target = targets & ~(targets - 1);
    lanes::force_target(target);
    const std::vector<AttractorResult> in_lanes = lanes::run_attractors_in_lanes(jobs, o, slots);
    lanes::force_target(0);
    EXPECT_EQ(in_lanes.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size() && k < in_lanes.size(); ++k)
      expect_same_run(scalar[k], in_lanes[k], std::string(lanes::target_name(target)) + " run " + std::to_string(k));
  }
  return scalar;
}

AttractorOptions short_runs() {
  AttractorOptions o;
  o.settle = 0.5;
  o.window = 0.5;
  return o;
}

}  // namespace

// Runs on an ideal track, two ERRI low realisations and a rough ERRI high one (flange contact
// relative to the rails, a lifted wheel at 3 mm GPE), at two speeds below v_cr (a lane that ran on a track then runs on the ideal one), in the
// lanes of each supported target, against run_attractor one by one.
TEST(IrregularityLanes, RunsInLanesEqualTheScalarPathOnEveryTarget) {
  std::vector<Parameters> params = {Parameters{}, on_track(IrregularitySpectrum::erri_low, 0, 1.0),
                                    on_track(IrregularitySpectrum::erri_low, 1, 1.0),
                                    on_track(IrregularitySpectrum::erri_high, 2, 2.0)};
  params[1].e_L = params[1].e_R = 0.5e-3;
  params[3].e_L = params[3].e_R = 3e-3;
  params[3].beta = 0.5;
  std::vector<Model> models;
  for (double v : {60.0, 150.0})
    for (const Parameters& p : params) models.push_back(make_model(p, v));
  expect_lanes_equal_the_scalar_path(models, short_runs(), lanes::max_lanes);
}

// `wheelset map`'s points on an ERRI high track, with the lanes on and off: the same map. The
// points of a sweep on an irregular track run on the track's realisations (docs/model.md
// §28.8) on the scalar path, so the lanes' setting must not change them, though the lanes
// could hold the track (the runs above).
TEST(IrregularityLanes, MapOnAnIrregularTrackIsTheSameWithTheLanesOnAndOff) {
  const Parameters p = on_track(IrregularitySpectrum::erri_high, 0, 2.0);
  sweeps::MapOptions o;
  o.speeds = {40.0, 120.0, 210.0};
  o.gpes = {0.0, 1e-3, 3e-3};
  o.beta = 30.0 * std::numbers::pi / 180.0;
  o.attractor = short_runs();
  o.threads = 2;
  ASSERT_TRUE(lanes::lanes_apply(make_model(p, o.speeds[0]), o.attractor));
  EXPECT_FALSE(sweeps::sweep_uses_lanes(p, o.speeds[0], o));
  const std::vector<sweeps::MapPoint> in_lanes = sweeps::stability_map(p, o);
  o.simd_lanes = false;
  const std::vector<sweeps::MapPoint> scalar = sweeps::stability_map(p, o);
  ASSERT_EQ(in_lanes.size(), scalar.size());
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    const std::string what = "point " + std::to_string(i);
    EXPECT_EQ(in_lanes[i].map_class, scalar[i].map_class) << what;
    EXPECT_EQ(in_lanes[i].admissible, scalar[i].admissible) << what;
    for (auto [e, f] : {std::pair{&in_lanes[i].from_rest, &scalar[i].from_rest},
                        {&in_lanes[i].from_hunting_state, &scalar[i].from_hunting_state}})
      for (auto [x, y] : {std::pair{e->max_abs_y, f->max_abs_y}, {e->max_YQ, f->max_YQ}, {e->max_SumY, f->max_SumY},
                          {e->flange_contact_fraction, f->flange_contact_fraction}})
        EXPECT_EQ(bits(x), bits(y)) << what;
  }
}

namespace {

Parameters track_model_on(Parameters p) {
  p.vertical.model = VerticalModel::Track;
  return p;
}

}  // namespace

// One trial step of the track model (docs/model.md §17) in 8 lanes against
// TrackWheelsetSystem's try_step locked to the same branches: lanes on an ERRI low, a rough
// ERRI high (scale 2) and the ideal track side by side, free and on both flange branches, a
// wheel lifted; the rails' lateral positions and heights at each stage enter as in the scalar
// right-hand side (§28.5), so the bits are equal on every target.
TEST(IrregularityLanes, TrackModelTrialStepEqualsTheScalarPathOnEveryTarget) {
  const Parameters tracks[] = {track_model_on(on_track(IrregularitySpectrum::erri_low, 0, 1.0)),
                               track_model_on(on_track(IrregularitySpectrum::erri_high, 2, 2.0)),
                               track_model_on(Parameters{})};
  std::vector<Model> models;
  std::vector<TrackState> x0;
  std::vector<FlangeBranch> branch;
  std::vector<std::array<bool, 2>> contact;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p = tracks[i % 3];
    p.e_L = p.e_R = 2.5e-4 * i;
    p.beta = 0.2 * i;
    models.push_back(make_model(p, 30.0 + 25.0 * i));
    TrackState x = TrackState::Zero();
    x.head<state_size>() << 1e-4 * i, 2e-3 * (i - 3), 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    for (int k = 0; k < vertical_dofs; ++k) {
      x[vertical_position_offset + k] = 1e-6 * ((k + i) % 5 - 2);
      x[vertical_velocity_offset + k] = 1e-3 * ((2 * k + i) % 7 - 3);
    }
    FlangeBranch b = FlangeBranch::Free;
    if (i == 1) x[Y] = 9.5e-3, b = FlangeBranch::Left;
    if (i == 4) x[Y] = -9.4e-3, b = FlangeBranch::Right;
    if (i == 3) x[vertical_position_offset + VZR_L] = 3e-4;  // the left wheel lifted
    x0.push_back(x);
    branch.push_back(b);
    contact.push_back({i != 3, i != 6});
  }
  const double t0 = 0.61, h = 3e-5;
  // the scalar path's trial of lane i on its model, or on `model` instead
  auto scalar_trial = [&](int i, const Model& model, TrackState& x1, TrackState& err, TrackState& k1, TrackState& k7) {
    TrackWheelsetSystem sys(model);
    sys.set_region({branch[i] == FlangeBranch::Left ? 1 : -1, branch[i] == FlangeBranch::Right ? -1 : 1,
                    contact[i][LEFT] ? 1 : -1, contact[i][RIGHT] ? 1 : -1});
    integrate::DormandPrince54<TrackState> dp;
    dp.init(sys, x0[i], t0);
    k1 = dp.derivative_begin();
    dp.try_step(sys, x0[i], t0, h, x1, err);
    k7 = dp.derivative_end();
  };
  std::vector<TrackState> x1(x0.size()), err(x0.size()), k1(x0.size()), k7(x0.size());
  for (int i = 0; i < lanes::max_lanes; ++i) scalar_trial(i, models[i], x1[i], err[i], k1[i], k7[i]);
  for (std::int64_t targets = lanes::supported_targets(); targets != 0; targets &= targets - 1) {
    const std::int64_t target = targets & ~(targets - 1);
    lanes::force_target(target);
    lanes::LaneConstants consts{};
    lanes::TrackLaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    for (int i = 0; i < lanes::max_lanes; ++i) {
      lanes::set_lane_model(consts, i, models[i]);
      lanes::set_track_lane_step(batch, i, x0[i], k1[i], t0, h, branch[i], models[i].p.delta, contact[i][LEFT],
                                 contact[i][RIGHT]);
      lanes::set_track_lane_rails(batch, i, models[i], t0, h);
    }
    lanes::try_track_steps(consts, batch);
    lanes::force_target(0);
    for (int i = 0; i < lanes::max_lanes; ++i) {
      const std::string what = std::string(lanes::target_name(target)) + " lane " + std::to_string(i);
      for (int r = 0; r < track_state_size; ++r) {
        EXPECT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << what << " x1 " << r;
        EXPECT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << what << " err " << r;
        EXPECT_EQ(bits(batch.k[7][r][i]), bits(k7[i][r])) << what << " k7 " << r;
      }
    }
  }
  // the rails entered: lanes 0 and 1 on their tracks step elsewhere than on the ideal track
  for (int i : {0, 1}) {
    Parameters p = models[i].p;
    p.irregularity = IrregularitySettings{};
    const Model ideal = make_model(p, models[i].v);
    TrackState y1, e1, l1, l7;
    scalar_trial(i, ideal, y1, e1, l1, l7);
    EXPECT_NE(bits(y1[vertical_velocity_offset + VZ]), bits(x1[i][vertical_velocity_offset + VZ])) << i;
    EXPECT_NE(bits(y1[YDOT]), bits(x1[i][YDOT])) << i;
  }
}

// Runs of the track model on an ideal, an ERRI low and a rough ERRI high track (scale 2,
// GPE 1 mm at the bounce resonance near 97 m/s: contact loss; 150 m/s: flange contact) in 3
// lanes refilled as runs end, on every target, against run_attractor_on_vertical_model.
TEST(IrregularityLanes, TrackModelRunsInLanesEqualTheScalarPathOnEveryTarget) {
  std::vector<Model> models;
  for (double v : {97.0, 150.0})
    for (Parameters p : {Parameters{}, on_track(IrregularitySpectrum::erri_low, 1, 1.0),
                         on_track(IrregularitySpectrum::erri_high, 2, 2.0)}) {
      p.e_L = p.e_R = 1e-3;
      p.beta = 0.5;
      models.push_back(make_model(track_model_on(p), v));
    }
  AttractorOptions o;
  o.settle = 0.3;
  o.window = 0.3;
  const std::vector<AttractorResult> scalar = expect_lanes_equal_the_scalar_path(models, o, 3);
  const std::size_t runs = scalar.size();
  // the cases are exercised: the tracks change the runs, a wheel unloads fully (a located
  // contact loss) and a flange touches its rail on a track
  bool lost = false, flange = false;
  for (std::size_t k = 0; k < runs; ++k) {
    const bool on_a_track = (k / 2) % 3 != 0;
    if (on_a_track) {
      const std::size_t ideal = k - 2 * ((k / 2) % 3);
      EXPECT_NE(bits(scalar[k].envelope.max_SumY), bits(scalar[ideal].envelope.max_SumY)) << k;
      flange = flange || scalar[k].envelope.flange_contact_fraction > 0.0;
    }
    lost = lost || (on_a_track && scalar[k].envelope.max_unloading >= 1.0);
  }
  EXPECT_TRUE(lost);
  EXPECT_TRUE(flange);
}
