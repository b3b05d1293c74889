#include "wheelset/analysis/attractor_lanes.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/analysis/lane_step.hpp"
#include "wheelset/integrate/dispatch.hpp"

namespace wheelset {

bool lanes_apply(const Model& m, const AttractorOptions& o) {
  const IntegratorSettings& s = o.flow;
  return s.method == Method::DormandPrince && s.adaptive && s.locate_events && m.round_wheels &&
         !m.contact.general && !m.contact.spin && m.p.vertical.model == VerticalModel::Rigid;
}

namespace {

// One run in a lane: run_attractor's integration as a resumable AdaptiveRun.
struct Lane {
  Lane(const Model& m, const State& start, const AttractorOptions& o, std::size_t job_index)
      : job(job_index), x0(start), sys(m), x(start), opt(integrate::adaptive_options(o.flow)), run(dp, sys, x, opt),
        observer(m, o) {
    run.start(0.0, observer.t_end());
  }
  std::size_t job;
  State x0;
  WheelsetSystem sys;
  integrate::DormandPrince54<State> dp;
  State x;
  integrate::AdaptiveOptions opt;
  integrate::AdaptiveRun<State, WheelsetSystem> run;
  AttractorObserver observer;
};

// The trial step of column i into lane l's stepper, as if try_step had computed it.
void scatter(const lanes::LaneBatch& b, int i, Lane& l) {
  State& x1 = l.run.trial_end();
  State& err = l.run.trial_error();
  for (int r = 0; r < lanes::n_state; ++r) {
    for (int s = 2; s <= 7; ++s) l.dp.stage(s)[r] = b.k[s][r][i];
    x1[r] = b.x1[r][i];
    err[r] = b.err[r][i];
  }
  l.dp.loaded_trial(l.x, l.run.t(), b.h[i], x1);
}

}  // namespace

namespace {

// The map's jobs as a queue taken from its end: the map's blocks list their points by
// increasing speed and GPE, and the last ones (near and above v_cr, lifting a wheel) run
// longest, so started first they do not leave the other lanes idle at the end of the block
// (lane occupancy on the 32 x 32 map, from bench_map_profile's step counts: 97.7 % against
// 91.7 % in order).
class JobListQueue final : public AttractorRunQueue {
 public:
  JobListQueue(const std::vector<AttractorJob>& jobs, std::vector<AttractorResult>& out)
      : jobs_(jobs), out_(out), left_(jobs.size()) {}
  std::optional<AttractorJob> next() override {
    if (left_ == 0) return std::nullopt;
    return jobs_[--left_];
  }
  // the queue hands out runs 0, 1, ... from the last job on
  void finished(std::size_t run, AttractorResult result) override { out_[jobs_.size() - 1 - run] = std::move(result); }

 private:
  const std::vector<AttractorJob>& jobs_;
  std::vector<AttractorResult>& out_;
  std::size_t left_;
};

}  // namespace

std::vector<AttractorResult> run_attractors_in_lanes(const std::vector<AttractorJob>& jobs, const AttractorOptions& o,
                                                     int slots) {
  std::vector<AttractorResult> out(jobs.size());
  JobListQueue queue(jobs, out);
  run_attractor_queue_in_lanes(queue, o, slots);
  return out;
}

void run_attractor_queue_in_lanes(AttractorRunQueue& queue, const AttractorOptions& o, int slots) {
  slots = std::clamp(slots, 1, lanes::max_lanes);
  std::array<std::optional<Lane>, lanes::max_lanes> lane;
  lanes::LaneConstants consts{};
  lanes::LaneBatch batch{};
  batch.lanes = slots;
  std::size_t handed_out = 0;
  // the lane is freed before the queue hears of its end: the queue may then drop the model
  auto finish = [&](int i) {
    Lane& l = *lane[i];
    AttractorResult result = l.observer.finish(l.x0, l.x, l.run.statistics());
    const std::size_t run = l.job;
    lane[i].reset();
    queue.finished(run, std::move(result));
  };
  auto refill = [&](int i) {
    while (std::optional<AttractorJob> job = queue.next()) {
      // columns without a run compute on the first job's model (finite), and are ignored
      if (handed_out == 0)
        for (int c = 0; c < lanes::max_lanes; ++c) lanes::set_lane_model(consts, c, *job->model);
      lane[i].emplace(*job->model, job->x0, o, handed_out++);
      if (lane[i]->run.next_trial()) {
        lanes::set_lane_model(consts, i, *job->model);
        return;
      }
      finish(i);
    }
  };
  for (;;) {
    // a lane left empty waits for the runs that other lanes' ends add to the queue
    bool any = false;
    for (int i = 0; i < slots; ++i) {
      if (!lane[i]) refill(i);
      if (!lane[i]) {
        lanes::park_lane(batch, i);
        continue;
      }
      Lane& l = *lane[i];
      lanes::set_lane_step(batch, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys.branch(),
                           l.sys.model().p.delta);
      any = true;
    }
    if (!any) return;
    lanes::try_steps(consts, batch);
    for (int i = 0; i < slots; ++i) {
      if (!lane[i]) continue;
      Lane& l = *lane[i];
      scatter(batch, i, l);
      auto obs = [&l](const auto& step) { return l.observer.on_step(step); };
      if (!(l.run.after_trial(obs) && l.run.next_trial())) finish(i);
    }
  }
}

}  // namespace wheelset
