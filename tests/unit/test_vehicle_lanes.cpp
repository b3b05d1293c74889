// The bogie and the car in the SIMD lanes (docs/model.md §29.9; lanes/vehicle_lane_step.hpp,
// lanes/vehicle_attractor_lanes.hpp): the lanes instantiate model/vehicle/system.hpp's
// right-hand side, the scalar path's text, so a trial step and whole attractor runs equal the
// scalar path bit for bit on every Highway target. Every comparison is of the bits, with no
// tolerance: the scalar path (VehicleSystem, run_vehicle_attractor) is the reference.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/vehicle_attractor_lanes.hpp"
#include "wheelset/lanes/vehicle_lane_step.hpp"
#include "wheelset/model/irregularity/rail_hook.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

#include "lanes_test_support.hpp"

using namespace wheelset;

namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::s1002_table, wheelset::lanes_test::targets;

// Vehicle v (§29.4's frames and body, §2's wheelsets) with a different GPE on every wheel.
Parameters vehicle_with_gpe(Vehicle v, int lane) {
  Parameters p;
  p.vehicle.vehicle = v;
  p.e_L = 2e-4 * lane;
  p.e_R = 1e-4 * (lane % 3);
  p.beta = 0.3 * lane;
  for (int k = 0; k < 3; ++k) {
    WheelsetGpe& g = p.vehicle.other_wheelsets[std::size_t(k)];
    g.e_L = 1e-4 * (k + lane % 2);
    g.e_R = 3e-4 * k;
    g.beta = 0.7 * k + 0.1 * lane;
    g.sigma_L = 0.5 * k;
  }
  return p;
}

// One trial step in 8 lanes against DormandPrince54::try_step on VehicleSystem<N>: each lane
// its own vehicle (speed, every wheel's GPE), a state with every body moving, and the
// wheelsets on the free branch, the left and the right flange branch (y beyond delta). With
// `table`, every wheelset of every lane on S1002 / UIC60's table (docs/model.md §27, §29.17):
// with each contact's patch, fixed and (lane 4) Hertz, and without it (lanes 2, 5), side by
// side; lanes 2 and 3 then run on the flange (1.2 delta is past the table's two-point contact).
// With `irregular`, every lane but 1 and 6 (on the ideal track beside them) on an ERRI-low
// realisation (docs/model.md §28, §29.12), each wheelset reading its rails at its own place;
// lanes 2 and 3 at 1.6 delta, so that the rails' few mm leave them on the flange branch.
template <int N>
void expect_trial_step_equals_scalar(Vehicle v, bool table = false, bool irregular = false) {
  using Sys = VehicleSystem<N>;
  using Vec = typename Sys::state_type;
  constexpr int n = Sys::layout::size;
  std::vector<VehicleModel> models;
  std::vector<Vec> x0;
  const std::shared_ptr<const ContactTableLookup> with_patch = table ? s1002_table(Parameters{}, true) : nullptr;
  const std::shared_ptr<const ContactTableLookup> without_patch = table ? s1002_table(Parameters{}, false) : nullptr;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    Parameters p = vehicle_with_gpe(v, i);
    if (table) {
      p.contact_table = i % 3 != 2 ? with_patch : without_patch;
      if (i == 4) p.contact.patch = PatchModel::hertz;
    }
    if (irregular && i != 1 && i != 6) {
      p.irregularity.spectrum = IrregularitySpectrum::erri_low;
      p.irregularity.length = 240.0;
    }
    models.push_back(make_vehicle_model(p, 40.0 + 20.0 * i));
    ASSERT_TRUE(lanes::vehicle_lanes_apply(models.back(), AttractorOptions{})) << i;
    Vec x;
    for (int r = 0; r < n; ++r) x[r] = 1e-4 * std::sin(1.3 * r + 0.7 * i) * (r % 6 < 3 ? 1.0 : 30.0);
    // wheelset 1 of lanes 2 and 3 beyond the flange clearance (left, right), others free
    if (i == 2 || i == 3)
      x[Sys::layout::wheelset_offset(0) + Y] = (i == 2 ? 1.0 : -1.0) * (irregular ? 1.6 : 1.2) * models[i].wheelset[0].p.delta;
    x0.push_back(x);
  }
  const double t0 = 0.37, h = 3e-4;
  std::vector<Sys> systems;
  std::vector<Vec> x1(x0.size()), err(x0.size()), k1(x0.size()), k7(x0.size());
  for (int i = 0; i < lanes::max_lanes; ++i) {
    systems.emplace_back(models[std::size_t(i)]);
    Sys& sys = systems.back();
    std::array<int, Sys::n_switching> signs;
    const std::array<double, Sys::n_switching> g = sys.switching_functions(x0[i], t0);
    for (int k = 0; k < Sys::n_switching; ++k) signs[std::size_t(k)] = g[std::size_t(k)] > 0.0 ? 1 : -1;
    sys.set_region(signs);
    integrate::DormandPrince54<Vec> dp;
    dp.init(sys, x0[i], t0);
    k1[i] = dp.derivative_begin();
    dp.try_step(sys, x0[i], t0, h, x1[i], err[i]);
    k7[i] = dp.derivative_end();
  }
  if (!table) {  // the table's flange is its contact, without events (§27.4)
    EXPECT_NE(systems[2].branch(0), FlangeBranch::Free);
    EXPECT_NE(systems[3].branch(0), systems[2].branch(0));
  }
  if (irregular) {  // the rails are read: the lane's wheelsets see different rails (§29.12)
    const Model& lead = models[0].wheelset.front();
    const Model& last = models[0].wheelset.back();
    ASSERT_NE(lead.irregularity, nullptr);
    EXPECT_NE(rigid_model_rails(lead, t0).lateral[LEFT], rigid_model_rails(last, t0).lateral[LEFT]);
  }
  for (std::int64_t target : targets()) {
    lanes::force_target(target);
    lanes::VehicleLaneConstants<N> consts{};
    lanes::VehicleLaneBatch<N> batch{};
    batch.lanes = lanes::max_lanes;
    batch.table = table;
    for (int i = 0; i < lanes::max_lanes; ++i) {
      lanes::set_lane_model(consts, i, models[std::size_t(i)]);
      lanes::set_vehicle_lane_step(batch, i, x0[i], k1[i], t0, h, systems[std::size_t(i)]);
    }
    lanes::try_vehicle_steps(consts, batch);
    lanes::force_target(0);
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i)
      for (int r = 0; r < n; ++r) {
        const std::string what = name + " lane " + std::to_string(i) + " component " + std::to_string(r);
        ASSERT_EQ(bits(batch.x1[r][i]), bits(x1[i][r])) << what;
        ASSERT_EQ(bits(batch.err[r][i]), bits(err[i][r])) << what;
        ASSERT_EQ(bits(batch.k[7][r][i]), bits(k7[i][r])) << what;
      }
  }
}

void expect_same_run(const VehicleAttractorResult& a, const VehicleAttractorResult& b, const std::string& what) {
  ASSERT_EQ(a.end_state.size(), b.end_state.size()) << what;
  for (Eigen::Index i = 0; i < a.end_state.size(); ++i) EXPECT_EQ(bits(a.end_state[i]), bits(b.end_state[i])) << what << " state " << i;
  ASSERT_EQ(a.wheelset.size(), b.wheelset.size()) << what;
  for (std::size_t w = 0; w < a.wheelset.size(); ++w) {
    const AttractorResult &p = a.wheelset[w], &q = b.wheelset[w];
    EXPECT_EQ(bits(p.t_end), bits(q.t_end)) << what << " wheelset " << w;
    EXPECT_EQ(bits(p.envelope.max_YQ), bits(q.envelope.max_YQ)) << what << " wheelset " << w;
    EXPECT_EQ(bits(p.envelope.max_SumY), bits(q.envelope.max_SumY)) << what << " wheelset " << w;
    EXPECT_EQ(bits(p.envelope.flange_contact_fraction), bits(q.envelope.flange_contact_fraction)) << what;
    EXPECT_EQ(p.hunting, q.hunting) << what << " wheelset " << w;
    EXPECT_EQ(p.strobe.size(), q.strobe.size()) << what << " wheelset " << w;
  }
  for (std::size_t k = 0; k < a.bodies.size(); ++k) EXPECT_EQ(bits(a.bodies[k].max_y), bits(b.bodies[k].max_y)) << what;
}

// Runs the vehicles of `models` (params: their parameters) from rest and from the hunting
// state with run_vehicle_attractor, then in `slots` lanes of every target, and compares each
// run's bits; returns the scalar runs.
std::vector<VehicleAttractorResult> expect_runs_in_lanes_equal_scalar(const std::vector<VehicleModel>& models,
                                                                      const std::vector<Parameters>& params,
                                                                      const AttractorOptions& o, int slots) {
  std::vector<lanes::VehicleAttractorJob> jobs;
  for (std::size_t k = 0; k < models.size(); ++k) {
    EXPECT_TRUE(lanes::vehicle_lanes_apply(models[k], o)) << k;
    jobs.push_back({&models[k], rest_state()});
    jobs.push_back({&models[k], hunting_state(params[k])});
  }
  std::vector<VehicleAttractorResult> scalar;
  for (const lanes::VehicleAttractorJob& j : jobs) scalar.push_back(run_vehicle_attractor(*j.model, j.x0, o));
  for (std::int64_t target : targets()) {
    lanes::force_target(target);
    const std::vector<VehicleAttractorResult> in_lanes = lanes::run_vehicle_attractors_in_lanes(jobs, o, slots);
    lanes::force_target(0);
    EXPECT_EQ(in_lanes.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size() && k < in_lanes.size(); ++k)
      expect_same_run(scalar[k], in_lanes[k], std::string(lanes::target_name(target)) + " run " + std::to_string(k));
  }
  return scalar;
}

}  // namespace

TEST(VehicleLanes, CarTrialStepEqualsTheScalarPathOnEveryTarget) { expect_trial_step_equals_scalar<4>(Vehicle::car); }
TEST(VehicleLanes, BogieTrialStepEqualsTheScalarPathOnEveryTarget) { expect_trial_step_equals_scalar<2>(Vehicle::bogie); }
TEST(VehicleLanes, CarTrialStepOnTheTableEqualsTheScalarPathOnEveryTarget) {
  expect_trial_step_equals_scalar<4>(Vehicle::car, true);
}
TEST(VehicleLanes, BogieTrialStepOnTheTableEqualsTheScalarPathOnEveryTarget) {
  expect_trial_step_equals_scalar<2>(Vehicle::bogie, true);
}
TEST(VehicleLanes, CarTrialStepOnAnIrregularTrackEqualsTheScalarPathOnEveryTarget) {
  expect_trial_step_equals_scalar<4>(Vehicle::car, false, true);
}
TEST(VehicleLanes, BogieTrialStepOnTheTableOnAnIrregularTrackEqualsTheScalarPathOnEveryTarget) {
  expect_trial_step_equals_scalar<2>(Vehicle::bogie, true, true);
}

// Whole runs of the car from rest and from the hunting state, below and above its v_cr
// (docs/model.md §29.8), with and without GPE: in 3 lanes of each target (fewer slots than
// runs: lanes are refilled as runs end) against run_vehicle_attractor one by one.
TEST(VehicleLanes, CarRunsInLanesEqualTheScalarPathOnEveryTarget) {
  AttractorOptions o;
  o.settle = 0.3;
  o.window = 0.3;
  std::vector<VehicleModel> models;
  std::vector<Parameters> params;
  for (double v : {60.0, 160.0})
    for (double e : {0.0, 1e-3}) {
      Parameters p;
      p.vehicle.vehicle = Vehicle::car;
      params.push_back(sweeps::with_gpe_on_every_wheelset(p, e, e, 0.8));
      models.push_back(make_vehicle_model(params.back(), v));
    }
  bool hunting = false;
  for (const VehicleAttractorResult& r : expect_runs_in_lanes_equal_scalar(models, params, o, 3))
    hunting = hunting || r.worst.hunting;
  EXPECT_TRUE(hunting);  // the runs above v_cr hunt: the flange events are in the comparison
}

// Whole runs of the bogie on an ERRI-low realisation (docs/model.md §29.12), below and above
// its v_cr, with GPE, beside one on the ideal track: in 2 lanes of each target (refilled as
// runs end) against run_vehicle_attractor one by one, so the rails read at every step's stage
// times, and on the flange events, are the scalar path's.
TEST(VehicleLanes, BogieRunsOnAnIrregularTrackInLanesEqualTheScalarPathOnEveryTarget) {
  AttractorOptions o;
  o.settle = 0.2;
  o.window = 0.2;
  std::vector<VehicleModel> models;
  std::vector<Parameters> params;
  for (int k = 0; k < 3; ++k) {
    Parameters p;
    p.vehicle.vehicle = Vehicle::bogie;
    if (k < 2) {
      p.irregularity.spectrum = IrregularitySpectrum::erri_low;
      p.irregularity.length = 240.0;
    }
    params.push_back(sweeps::with_gpe_on_every_wheelset(p, 1e-3, 5e-4, 0.8));
    models.push_back(make_vehicle_model(params.back(), k == 1 ? 160.0 : 60.0));
  }
  expect_runs_in_lanes_equal_scalar(models, params, o, 2);
}

// What stays on the scalar path (vehicle_lanes_apply): the track model, a table under another
// creep law than Vermeulen-Johnson's, and wheelsets some on a table and some on the cone; the
// car on an irregular track and on the table under Vermeulen-Johnson's law take the lanes.
TEST(VehicleLanes, LanesApplyToTheRigidModelOnly) {
  Parameters p;
  p.vehicle.vehicle = Vehicle::car;
  EXPECT_TRUE(lanes::vehicle_lanes_apply(make_vehicle_model(p, 80.0), AttractorOptions{}));
  Parameters t = p;
  t.vertical.model = VerticalModel::Track;
  EXPECT_FALSE(lanes::vehicle_lanes_apply(make_vehicle_model(t, 80.0), AttractorOptions{}));
  Parameters r = p;
  r.irregularity.spectrum = IrregularitySpectrum::erri_low;
  r.irregularity.length = 240.0;
  EXPECT_TRUE(lanes::vehicle_lanes_apply(make_vehicle_model(r, 80.0), AttractorOptions{}));
  Parameters on_table = p;
  on_table.contact_table = s1002_table(p, true);
  VehicleModel vm = make_vehicle_model(on_table, 80.0);
  EXPECT_TRUE(lanes::vehicle_lanes_apply(vm, AttractorOptions{}));
  vm.wheelset[2] = make_model(p, 80.0);  // wheelset 3 on the cone
  EXPECT_FALSE(lanes::vehicle_lanes_apply(vm, AttractorOptions{}));
  Parameters polach = on_table;
  polach.contact.law = CreepLaw::polach;
  EXPECT_FALSE(lanes::vehicle_lanes_apply(make_vehicle_model(polach, 80.0), AttractorOptions{}));
}
