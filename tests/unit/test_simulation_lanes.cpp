// Time-domain runs in the SIMD lanes (lanes/simulation_lanes.hpp): each lane's run hands the
// same samples to its sink and ends with the same summary as simulate, bit for bit, on every
// Highway target, for the rigid and the track model on ideal and irregular tracks (with flange
// contact and a lifted wheel); and a sweep's points on N realisations of an irregular track
// (docs/model.md §28.8), whose realisation runs take the lanes, equal the scalar path's. Every
// comparison is of the bits, with no tolerance.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <deque>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/simulation_lanes.hpp"
#include "wheelset/sweeps/stability_map.hpp"

#include "lanes_test_support.hpp"

using namespace wheelset;

namespace {

using wheelset::lanes_test::bits;

struct Sample {
  double t;
  State x;
  Outputs o;
};

void expect_same_samples(const std::vector<Sample>& a, const std::vector<Sample>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(bits(a[k].t), bits(b[k].t)) << what << " sample " << k;
    for (int i = 0; i < state_size; ++i) EXPECT_EQ(bits(a[k].x[i]), bits(b[k].x[i])) << what << " sample " << k;
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(bits(a[k].o.N[j]), bits(b[k].o.N[j])) << what << " sample " << k;
      EXPECT_EQ(bits(a[k].o.YQ[j]), bits(b[k].o.YQ[j])) << what << " sample " << k;
      EXPECT_EQ(bits(a[k].o.P[j]), bits(b[k].o.P[j])) << what << " sample " << k;
    }
    EXPECT_EQ(bits(a[k].o.SumY), bits(b[k].o.SumY)) << what << " sample " << k;
  }
}

void expect_same_summary(const RunSummary& a, const RunSummary& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(bits(a.t_end), bits(b.t_end)) << what;
  EXPECT_EQ(bits(a.status_time), bits(b.status_time)) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.rejected_steps, b.rejected_steps) << what;
  EXPECT_EQ(a.flange_events, b.flange_events) << what;
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations) << what;
  EXPECT_EQ(a.samples, b.samples) << what;
  for (int i = 0; i < state_size; ++i) EXPECT_EQ(bits(a.final_state[i]), bits(b.final_state[i])) << what;
  const SafetyEnvelope &e = a.envelope, &f = b.envelope;
  for (auto [x, y] : {std::pair{e.max_abs_y, f.max_abs_y}, {e.flange_contact_fraction, f.flange_contact_fraction},
                      {e.max_YQ, f.max_YQ}, {e.max_SumY, f.max_SumY}, {e.max_wheel_load, f.max_wheel_load},
                      {e.max_unloading, f.max_unloading}, {e.wheel_lift_time, f.wheel_lift_time}})
    EXPECT_EQ(bits(x), bits(y)) << what;
  EXPECT_EQ(e.wheel_lift, f.wheel_lift) << what;
}

Parameters on_track(IrregularitySpectrum spectrum, std::uint64_t realisation, double scale, VerticalModel vertical) {
  Parameters p;
  p.irregularity.spectrum = spectrum;
  p.irregularity.seed = 5;
  p.irregularity.realisation = realisation;
  p.irregularity.scale = scale;
  p.irregularity.length = 240.0;
  p.vertical.model = vertical;
  return p;
}

// The queue of a list of jobs, handed out in order; results by job.
class ListQueue final : public lanes::SimulationRunQueue {
 public:
  explicit ListQueue(std::vector<lanes::SimulationJob> jobs) : jobs_(std::move(jobs)), out_(jobs_.size()) {}
  std::optional<lanes::SimulationJob> next() override {
    if (next_ == jobs_.size()) return std::nullopt;
    return jobs_[next_++];
  }
  void finished(std::size_t run, RunSummary r) override { out_[run] = r; }
  const std::vector<RunSummary>& results() const { return out_; }

 private:
  std::vector<lanes::SimulationJob> jobs_;
  std::vector<RunSummary> out_;
  std::size_t next_ = 0;
};

// Runs of `specs` by simulate, then in 3 lanes (fewer than the runs: lanes are refilled) on
// every supported target, samples and summaries compared.
void expect_lanes_equal_simulate(const std::vector<RunSpec>& specs) {
  std::vector<std::vector<Sample>> scalar_samples(specs.size());
  std::vector<RunSummary> scalar;
  std::deque<Model> models;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    models.push_back(make_model(specs[k].parameters, specs[k].speed));
    ASSERT_TRUE(lanes::simulation_lanes_apply(models.back(), specs[k])) << k;
    scalar.push_back(simulate(specs[k], [&, k](double t, const State& x, const Outputs& o) {
      scalar_samples[k].push_back({t, x, o});
    }));
  }
  for (std::int64_t targets = lanes::supported_targets(); targets != 0; targets &= targets - 1) {
    const std::int64_t target = targets & ~(targets - 1);
    std::vector<std::vector<Sample>> lane_samples(specs.size());
    std::vector<lanes::SimulationJob> jobs;
    for (std::size_t k = 0; k < specs.size(); ++k)
      jobs.push_back({&models[k], &specs[k],
                      [&lane_samples, k](double t, const State& x, const Outputs& o) {
                        lane_samples[k].push_back({t, x, o});
                      },
                      {}});
    ListQueue queue(jobs);
    lanes::force_target(target);
    lanes::run_simulation_queue_in_lanes(queue, 3);
    lanes::force_target(0);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const std::string what = std::string(lanes::target_name(target)) + " run " + std::to_string(k);
      expect_same_summary(scalar[k], queue.results()[k], what);
      expect_same_samples(scalar_samples[k], lane_samples[k], what);
    }
  }
}

RunSpec spec_of(const Parameters& p, double speed, double duration) {
  RunSpec s;
  s.parameters = p;
  s.speed = speed;
  s.duration = duration;
  s.output_interval = 0.1 / speed;  // a sample every 0.1 m, as a realisation's run (§28.8)
  return s;
}

}  // namespace

// The rigid model: an ideal track and ERRI low with a GPE, a rough ERRI high with 3 mm of GPE
// (flange contact relative to the rails, a lifted wheel), from the centre and from 5 mm.
TEST(SimulationLanes, RigidModelRunsEqualSimulateOnEveryTarget) {
  std::vector<RunSpec> specs;
  for (const Parameters& p0 : {Parameters{}, on_track(IrregularitySpectrum::erri_low, 1, 1.0, VerticalModel::Rigid),
                               on_track(IrregularitySpectrum::erri_high, 2, 2.0, VerticalModel::Rigid)}) {
    Parameters p = p0;
    p.e_L = p.e_R = specs.empty() ? 0.0 : specs.size() < 2 ? 0.5e-3 : 3e-3;
    p.beta = 0.5;
    specs.push_back(spec_of(p, 60.0, 1.0));
    specs.back().initial[Y] = 5e-3;
    specs.push_back(spec_of(p, 150.0, 0.6));
  }
  expect_lanes_equal_simulate(specs);
}

// The track model (docs/model.md §17) on ERRI low and high with GPE, where its lanes apply
// (targets of track_lanes_min_width doubles or more).
TEST(SimulationLanes, TrackModelRunsEqualSimulateOnEveryTarget) {
  std::vector<RunSpec> specs;
  for (double scale : {1.0, 2.0}) {
    Parameters p = on_track(scale > 1 ? IrregularitySpectrum::erri_high : IrregularitySpectrum::erri_low, 3, scale,
                            VerticalModel::Track);
    p.e_L = p.e_R = scale * 0.5e-3;
    specs.push_back(spec_of(p, 97.0, 0.4));
    specs.push_back(spec_of(p, 50.0, 0.4));
  }
  if (lanes::vector_lanes() < lanes::track_lanes_min_width) GTEST_SKIP() << "the track model's lanes need wide vectors";
  expect_lanes_equal_simulate(specs);
}

// A map's points on 5 realisations of ERRI high: the realisation runs go to the lanes, and
// every point (class, flags, the realisations' statistics and the binding realisation) equals
// the scalar path's, with the realisations that stop a point's loop at the first violation.
TEST(SimulationLanes, PointsOnTrackRealisationsAreTheSameWithTheLanesOnAndOff) {
  const Parameters p = on_track(IrregularitySpectrum::erri_high, 0, 1.5, VerticalModel::Rigid);
  sweeps::MapOptions o;
  o.speeds = {40.0, 90.0};
  o.gpes = {0.0, 1e-3, 4e-3};
  o.beta = 30.0 * std::numbers::pi / 180.0;
  o.attractor.settle = 0.5;
  o.attractor.window = 0.5;
  o.track_realisations.count = 5;
  o.threads = 2;
  const std::vector<sweeps::MapPoint> in_lanes = sweeps::stability_map(p, o);
  o.simd_lanes = false;
  const std::vector<sweeps::MapPoint> scalar = sweeps::stability_map(p, o);
  ASSERT_EQ(in_lanes.size(), scalar.size());
  int ran = 0, stopped_early = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    const std::string what = "point " + std::to_string(i);
    EXPECT_EQ(in_lanes[i].map_class, scalar[i].map_class) << what;
    EXPECT_EQ(in_lanes[i].admissible, scalar[i].admissible) << what;
    EXPECT_EQ(in_lanes[i].flag_YQ, scalar[i].flag_YQ) << what;
    EXPECT_EQ(in_lanes[i].flag_lift, scalar[i].flag_lift) << what;
    ASSERT_EQ(in_lanes[i].track.has_value(), scalar[i].track.has_value()) << what;
    if (!scalar[i].track) continue;
    const sweeps::TrackRealisationRecord &a = *in_lanes[i].track, &b = *scalar[i].track;
    EXPECT_EQ(a.realisations_run, b.realisations_run) << what;
    EXPECT_EQ(a.binding, b.binding) << what;
    EXPECT_EQ(bits(a.YQ_2m), bits(b.YQ_2m)) << what;
    EXPECT_EQ(bits(a.SumY_2m), bits(b.SumY_2m)) << what;
    EXPECT_EQ(a.lift, b.lift) << what;
    ran += b.realisations_run > 0;
    stopped_early += b.realisations_run > 0 && b.realisations_run < 5;
  }
  // the grid holds points that run every realisation and points that stop early
  EXPECT_GT(ran, 1);
  EXPECT_GT(stopped_early, 0);
}
