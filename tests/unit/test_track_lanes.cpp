// The track model (docs/model.md §17) in the SIMD lanes (lanes/lane_step.hpp's
// try_track_steps, lanes/attractor_lanes.hpp) against its scalar path (TrackWheelsetSystem,
// run_attractor_on_vertical_model, the sweeps with simd_lanes off). The claim is bitwise
// equality (docs/performance.md, "SIMD lanes"), so every comparison here is of the bits: no
// tolerance. The runs are short (settle and window 0.3 s): the claim does not depend on their
// length, and the points still span the cases (contact loss near the bounce resonance at
// about 97 m/s, flange contact, hunting above v_cr).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/model/track/system.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/tolerance_csv.hpp"
#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/sweeps/guided_phase_limit.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/sweeps/stability_map.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using wheelset::lanes_test::bits, wheelset::lanes_test::targets, wheelset::lanes_test::ForcedTarget;

template <class Vec>
void expect_same_bits(const Vec& a, const Vec& b, const std::string& what) {
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << what << " component " << i;
}

Parameters track_point(double gpe, double beta_deg) {
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  p.e_L = p.e_R = gpe;
  p.beta = beta_deg * std::numbers::pi / 180.0;
  return p;
}

// One trial step of 8 different lanes against TrackWheelsetSystem's try_step: speeds, GPEs,
// both flange branches, each wheel lifted (N = 0 on the lifted branch), a contact branch
// continued below zero compression (C_H pen |pen|^(1/2)), and a yaw angle above sin_yaw's
// polynomial range.
TEST(TrackLanes, TrialStepEqualsScalarOnEveryTarget) {
  struct Case {
    double speed, gpe, beta_deg, t0, h;
    TrackState x;
    FlangeBranch branch;
    bool contact[2];
  };
  std::vector<Case> cases;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    TrackState x = TrackState::Zero();
    x.head<state_size>() << 1e-4 * i, 2e-3 * (i - 3), 1e-3 * (i - 4), 0.01 * i, -0.05 + 0.02 * i, 0.03 * (3 - i);
    for (int k = 0; k < vertical_dofs; ++k) {
      x[vertical_position_offset + k] = 1e-6 * ((k + i) % 5 - 2);
      x[vertical_velocity_offset + k] = 1e-3 * ((2 * k + i) % 7 - 3);
    }
    Case c{30.0 + 30.0 * i, 2.5e-4 * i, 15.0 * i, 0.37 * i + 0.01, 2e-6 * (1 + i), x, FlangeBranch::Free, {true, true}};
    if (i == 2) {
      c.x[Y] = 9.5e-3;
      c.branch = FlangeBranch::Left;
    }
    if (i == 5) {
      c.x[Y] = -9.4e-3;
      c.branch = FlangeBranch::Right;
    }
    if (i == 6) c.x[PSI] = 0.02;  // std::sin lane by lane
    if (i == 3) {  // the left wheel lifted: its rail 0.3 mm below the wheel
      c.contact[LEFT] = false;
      c.x[vertical_position_offset + VZR_L] = 3e-4;
    }
    if (i == 4) c.contact[RIGHT] = false;
    if (i == 7) c.x[vertical_position_offset + VZR_R] = 2e-4;  // on the contact branch, compression < 0
    cases.push_back(c);
  }
  std::vector<Model> models;
  for (const Case& c : cases) models.push_back(make_model(track_point(c.gpe, c.beta_deg), c.speed));
  // the continued branch is exercised: lane 7's right compression is negative in contact
  EXPECT_LT(hertz_compression(models[7].track, cases[7].x.data() + vertical_position_offset, RIGHT), 0.0);
  const auto all = targets();
  ASSERT_FALSE(all.empty());
  const double starts[] = {0.0, 1.0, -2.0};  // t0 + starts[n] h: cache hits and misses of the wheel angle
  for (std::int64_t target : all) {
    ForcedTarget forced(target);
    lanes::LaneConstants consts{};
    lanes::TrackLaneBatch batch{};
    batch.lanes = lanes::max_lanes;
    const std::string name = lanes::target_name(target);
    for (int i = 0; i < lanes::max_lanes; ++i) lanes::set_lane_model(consts, i, models[i]);
    for (double n : starts) {
      std::vector<integrate::DormandPrince54<TrackState>> scalar(cases.size());
      std::vector<TrackState> x1(cases.size()), err(cases.size());
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const Case& c = cases[i];
        TrackWheelsetSystem sys(models[i]);
        const int left = c.branch == FlangeBranch::Left ? 1 : -1, right = c.branch == FlangeBranch::Right ? -1 : 1;
        sys.set_region({left, right, c.contact[LEFT] ? 1 : -1, c.contact[RIGHT] ? 1 : -1});
        ASSERT_EQ(sys.branch(), c.branch);
        const double t0 = c.t0 + n * c.h;
        scalar[i].init(sys, c.x, t0);
        lanes::set_track_lane_step(batch, i, c.x, scalar[i].derivative_begin(), t0, c.h, c.branch, models[i].p.delta,
                                   c.contact[LEFT], c.contact[RIGHT]);
        scalar[i].try_step(sys, c.x, t0, c.h, x1[i], err[i]);
      }
      lanes::try_track_steps(consts, batch);
      for (int i = 0; i < lanes::max_lanes; ++i) {
        const std::string lane = name + ", trial from t0 + " + std::to_string(n) + " h, lane " + std::to_string(i);
        TrackState lx1, lerr, k7;
        for (int r = 0; r < track_state_size; ++r) {
          lx1[r] = batch.x1[r][i];
          lerr[r] = batch.err[r][i];
          k7[r] = batch.k[7][r][i];
        }
        expect_same_bits(lx1, x1[i], lane + " x1");
        expect_same_bits(lerr, err[i], lane + " err");
        expect_same_bits(k7, scalar[i].derivative_end(), lane + " k7");
      }
    }
  }
}

void expect_same_result(const AttractorResult& a, const AttractorResult& b, const std::string& what) {
  expect_same_bits(a.end_state, b.end_state, what + " end state");
  EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
  EXPECT_EQ(a.derailed, b.derailed) << what;
  EXPECT_EQ(a.blow_up, b.blow_up) << what;
  EXPECT_EQ(a.hunting, b.hunting) << what;
  EXPECT_EQ(a.early, b.early) << what;
  const SafetyEnvelope &e = a.envelope, &f = b.envelope;
  EXPECT_EQ(e.wheel_lift, f.wheel_lift) << what;
  for (auto [x, y] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                      {e.max_YQ, f.max_YQ}, {e.max_SumY, f.max_SumY}, {e.max_unloading, f.max_unloading},
                      {e.wheel_lift_time, f.wheel_lift_time}, {a.spread_early, b.spread_early},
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

AttractorOptions short_runs() {
  AttractorOptions o;
  o.settle = 0.3;
  o.window = 0.3;
  return o;
}

// The map's two runs (rest and hunting state) at points below, at and above the bounce
// resonance and v_cr: contact loss (GPE 1 mm at 97 m/s unloads a wheel fully), flange contact
// and hunting (230 m/s from the hunting state); 10 jobs in 3 lanes, refilled as runs end.
struct JobSet {
  std::vector<Model> models;
  std::vector<lanes::AttractorJob> jobs;
};
JobSet track_jobs() {
  JobSet s;
  const double speeds[] = {60.0, 97.0, 150.0, 230.0, 97.0};
  const double gpes[] = {0.0, 1e-3, 2e-3, 0.0, 0.2e-3};
  s.models.reserve(5);
  for (int k = 0; k < 5; ++k) s.models.push_back(make_model(track_point(gpes[k], 45.0), speeds[k]));
  for (const Model& m : s.models) {
    s.jobs.push_back({&m, rest_state()});
    s.jobs.push_back({&m, hunting_state(m.p)});
  }
  return s;
}

TEST(TrackLanes, RunsEqualScalarRunsWithRefills) {
  const JobSet s = track_jobs();
  bool lost = false, flange = false, hunting = false, full_length = false;
  for (bool early : {false, true}) {
    AttractorOptions o = short_runs();
    o.early_decisions = early;
    // the sweeps take these runs to the lanes on the wide targets (TrackLanes.TakeTheWideTargetsOnly);
    // the lanes themselves run them on any
    for (const lanes::AttractorJob& j : s.jobs)
      ASSERT_EQ(lanes::lanes_apply(*j.model, o), lanes::vector_lanes() >= lanes::track_lanes_min_width);
    const std::vector<AttractorResult> lane = lanes::run_attractors_in_lanes(s.jobs, o, 3);
    for (std::size_t i = 0; i < s.jobs.size(); ++i) {
      const AttractorResult scalar = run_attractor_on_vertical_model(*s.jobs[i].model, s.jobs[i].x0, o);
      expect_same_result(lane[i], scalar, std::string(early ? "early, " : "") + "job " + std::to_string(i));
      // the located contact-loss event gives N = 0, an unloading of 1
      lost = lost || scalar.envelope.max_unloading >= 1.0;
      flange = flange || (!scalar.derailed && scalar.envelope.flange_contact_fraction > 0.0);
      hunting = hunting || scalar.hunting;
      full_length = full_length || scalar.t_end == o.settle + o.window;
    }
  }
  EXPECT_TRUE(lost);
  EXPECT_TRUE(flange);
  EXPECT_TRUE(hunting);
  EXPECT_TRUE(full_length);
}

TEST(TrackLanes, EveryTargetGivesTheSameRuns) {
  const JobSet s = track_jobs();
  const AttractorOptions o = short_runs();
  std::vector<AttractorResult> first;
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    const std::vector<AttractorResult> r = lanes::run_attractors_in_lanes(s.jobs, o, lanes::max_lanes);
    if (first.empty()) {
      first = r;
      continue;
    }
    for (std::size_t i = 0; i < r.size(); ++i)
      expect_same_result(r[i], first[i], std::string(lanes::target_name(target)) + " job " + std::to_string(i));
  }
  EXPECT_FALSE(first.empty());
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  return text.str();
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
}

sweeps::MapOptions short_map_runs(bool lanes) {
  sweeps::MapOptions o;
  o.attractor = short_runs();
  o.threads = 2;
  o.simd_lanes = lanes;
  return o;
}

// map.csv of the track model on every target, byte for byte the scalar map's: in lanes on
// the wide targets, on the scalar path on the others (lanes_apply's width rule).
TEST(TrackLanes, MapIsByteIdenticalToTheScalarMapOnEveryTarget) {
  sweeps::MapOptions o = short_map_runs(false);
  for (double v : {40.0, 97.0, 150.0, 230.0}) o.speeds.push_back(v);
  for (double e : {0.0, 0.3e-3, 1e-3}) o.gpes.push_back(e);
  o.beta = std::numbers::pi / 4;
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  const auto scalar_path = temp_file("wheelset_track_scalar_map.csv");
  results::write_map_csv(scalar_path.string(), sweeps::stability_map(p, o));
  const std::string scalar = file_text(scalar_path);
  EXPECT_NE(scalar.find("unloading"), std::string::npos);  // the track model's columns
  o.simd_lanes = true;
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    const auto path = temp_file("wheelset_track_lanes_map.csv");
    results::write_map_csv(path.string(), sweeps::stability_map(p, o));
    EXPECT_EQ(file_text(path), scalar) << lanes::target_name(target);
  }
}

// The GPE tolerance's bisections (tolerance.csv and the phases) and Monte Carlo samples on the
// track model: in lanes as on the scalar path.
TEST(TrackLanes, ToleranceAndMonteCarloEqualTheScalarPath) {
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  sweeps::ToleranceOptions t;
  t.speeds = {97.0, 230.0};  // at the bounce resonance, and above v_cr (no GPE admissible)
  t.gpe_max = 2e-3;
  t.gpe_resolution = 2e-4;
  t.beta_points = 3;
  t.refine_levels = 0;
  t.point = short_map_runs(false);
  const auto scalar = sweeps::gpe_tolerance(p, t);
  ASSERT_EQ(scalar.size(), 2u);
  EXPECT_TRUE(scalar[0].any);
  EXPECT_FALSE(scalar[1].any);
  t.point.simd_lanes = true;
  const auto in_lanes = sweeps::gpe_tolerance(p, t);
  const auto text = [&](const std::vector<sweeps::ToleranceResult>& r, const std::string& name) {
    const auto a = temp_file(name + ".csv"), b = temp_file(name + "_phases.csv");
    results::write_tolerance_csv(a.string(), r, p.m_w);
    results::write_tolerance_phases_csv(b.string(), r);
    return file_text(a) + file_text(b);
  };
  EXPECT_EQ(text(in_lanes, "wheelset_track_lanes_tolerance"), text(scalar, "wheelset_track_scalar_tolerance"));

  sweeps::MonteCarloOptions mc;
  mc.speeds = {97.0};
  mc.samples = 6;
  mc.e_tol = 1e-3;  // above the track model's limit at the resonance (about 0.3 mm)
  mc.point = short_map_runs(false);
  const auto mc_scalar = sweeps::monte_carlo(p, mc);
  mc.point.simd_lanes = true;
  const auto mc_lanes = sweeps::monte_carlo(p, mc);
  ASSERT_EQ(mc_lanes.size(), mc_scalar.size());
  std::size_t violations = 0;
  for (std::size_t i = 0; i < mc_scalar.size(); ++i) {
    EXPECT_EQ(bits(mc_lanes[i].gpe.e_L), bits(mc_scalar[i].gpe.e_L)) << i;
    EXPECT_EQ(mc_lanes[i].admissible, mc_scalar[i].admissible) << i;
    EXPECT_EQ(mc_lanes[i].limited_by, mc_scalar[i].limited_by) << i;
    violations += mc_scalar[i].admissible ? 0 : 1;
  }
  EXPECT_GT(violations, 0u);
}

// The guided search (guided_phase_limit, docs/model.md §21.4) in lanes: the same limits and
// the same points as on the scalar path, so tolerance.csv and tolerance_phases.csv are the
// same bytes.
TEST(TrackLanes, GuidedToleranceEqualsTheScalarPath) {
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  sweeps::ToleranceOptions t;
  t.speeds = {60.0, 97.0, 215.0};
  t.gpe_max = 3e-3;
  t.gpe_resolution = 1e-4;
  t.beta_points = 3;
  t.refine_levels = 1;
  t.point = short_map_runs(false);
  const auto scalar = sweeps::guided_gpe_tolerance(p, t);
  t.point.simd_lanes = true;
  const auto in_lanes = sweeps::guided_gpe_tolerance(p, t);
  ASSERT_EQ(scalar.size(), 3u);
  int points = 0, phases = 0;
  for (const sweeps::ToleranceResult& r : scalar)
    for (const sweeps::PhaseLimit& l : r.phases) points += l.points, ++phases;
  // the guided search took fewer points than the bisection's 1 + log2(gpe_max / resolution) = 6
  EXPECT_GT(phases, 0);
  EXPECT_LT(points, 6 * phases);
  const auto text = [&](const std::vector<sweeps::ToleranceResult>& r, const std::string& name) {
    const auto a = temp_file(name + ".csv"), b = temp_file(name + "_phases.csv");
    results::write_tolerance_csv(a.string(), r, p.m_w);
    results::write_tolerance_phases_csv(b.string(), r);
    return file_text(a) + file_text(b);
  };
  EXPECT_EQ(text(in_lanes, "wheelset_track_lanes_guided"), text(scalar, "wheelset_track_scalar_guided"));
}

// The lanes hold the track model on the ideal and an irregular track (the runs on one:
// tests/unit/test_irregularity_lanes.cpp); without located events its runs take the scalar path.
TEST(TrackLanes, ApplyToTheTrackModelOnIdealAndIrregularTracks) {
  if (lanes::vector_lanes() < lanes::track_lanes_min_width) GTEST_SKIP() << "no AVX2: TrackLanes.TakeTheWideTargetsOnly";
  Parameters p = track_point(0.2e-3, 0.0);
  const AttractorOptions o;
  EXPECT_TRUE(lanes::lanes_apply(make_model(p, 90.0), o));
  AttractorOptions fixed = o;
  fixed.flow.locate_events = false;
  EXPECT_FALSE(lanes::lanes_apply(make_model(p, 90.0), fixed));
  Parameters irregular = p;
  irregular.irregularity.spectrum = IrregularitySpectrum::erri_low;
  irregular.irregularity.seed = 5;
  irregular.irregularity.length = 240.0;
  EXPECT_TRUE(lanes::lanes_apply(make_model(irregular, 90.0), o));
  EXPECT_FALSE(lanes::lanes_apply(make_model(irregular, 90.0), fixed));
  Parameters rigid = irregular;  // the rigid model's lanes hold the irregular track too
  rigid.vertical.model = VerticalModel::Rigid;
  EXPECT_TRUE(lanes::lanes_apply(make_model(rigid, 90.0), o));
}

// The width rule (lanes_apply, docs/performance.md "SIMD lanes"): the track model's runs go to
// the lanes on AVX2 (4 doubles a vector) and AVX-512 (8), where they beat the scalar path, and
// take the scalar path on SSE4, SSSE3 and the scalar target (2 and 1), where the lanes were
// slower than it (bench_lanes ... track); the rigid model's runs go to the lanes on every target.
TEST(TrackLanes, TakeTheWideTargetsOnly) {
  const Model track = make_model(track_point(0.2e-3, 45.0), 90.0);
  Parameters rigid_p = track_point(0.2e-3, 45.0);
  rigid_p.vertical.model = VerticalModel::Rigid;
  const Model rigid = make_model(rigid_p, 90.0);
  const AttractorOptions o;
  int narrow = 0;
  for (std::int64_t target : targets()) {
    ForcedTarget forced(target);
    const std::string name = lanes::target_name(target);
    const bool wide = name == "AVX2" || name == "AVX3";
    EXPECT_EQ(lanes::lanes_apply(track, o), wide) << name;
    EXPECT_TRUE(lanes::lanes_apply(rigid, o)) << name;
    narrow += wide ? 0 : 1;
  }
  EXPECT_GT(narrow, 0);  // the library always has a 2-wide or scalar target to force
}

}  // namespace
}  // namespace wheelset
