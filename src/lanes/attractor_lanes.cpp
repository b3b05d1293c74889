#include "wheelset/lanes/attractor_lanes.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/track/system.hpp"

namespace wheelset::lanes {

bool lanes_apply(const Model& m, const AttractorOptions& o) {
  const IntegratorSettings& s = o.flow;
  if (!(s.method == Method::DormandPrince && s.adaptive && s.locate_events && m.round_wheels && !m.contact.spin))
    return false;
  // on the profiles' table: Vermeulen-Johnson's law (model/table_forces.hpp) on the rigid
  // contact; every other contact model and law runs on the scalar path
  if (m.p.contact_table) return table_forces_are_generic(m) && m.p.vertical.model != VerticalModel::Track;
  if (m.contact.general) return false;
  // the track model's lanes pay only on vectors of track_lanes_min_width doubles or more;
  // either vertical model runs on the ideal or an irregular track
  return m.p.vertical.model != VerticalModel::Track || vector_lanes() >= track_lanes_min_width;
}

namespace {

// One run in a lane: run_attractor_on_vertical_model's integration as a resumable
// AdaptiveRun, on the system Sys of the run's vertical model (WheelsetSystem, or
// TrackWheelsetSystem starting from the track's static equilibrium, docs/model.md §17).
template <class Sys>
struct Lane {
  using Vec = typename Sys::state_type;
  Lane(const Model& m, const State& start, const AttractorOptions& o, std::size_t job_index)
      : job(job_index), x0(start), sys(m), x(start_state(start)), opt(integrate::adaptive_options(o.flow)),
        run(dp, sys, x, opt), observer(m, o) {
    run.start(0.0, observer.t_end());
  }
  static Vec start_state(const State& start) {
    Vec v = Vec::Zero();
    v.template head<state_size>() = start;
    return v;
  }
  std::size_t job;
  State x0;
  Sys sys;
  integrate::DormandPrince54<Vec> dp;
  Vec x;
  integrate::AdaptiveOptions opt;
  integrate::AdaptiveRun<Vec, Sys> run;
  BasicAttractorObserver<Vec> observer;
};

// Column i of rows (one state vector of the batch) into out, two components per 16-byte
// store: the stepper reads the state 16 bytes at a time right after, and a load that spans
// two 8-byte stores still in flight is not forwarded from them but waits for both (that
// stall was most of this copy's time).
using Pair = double __attribute__((vector_size(16)));
template <int n, class Vec>
void copy_column(const double (&rows)[n][lanes::max_lanes], int i, Vec& out) {
  static_assert(n % 2 == 0 && Vec::SizeAtCompileTime == n);
  for (int r = 0; r < n; r += 2) {
    const Pair p = {rows[r][i], rows[r + 1][i]};
    std::memcpy(out.data() + r, &p, sizeof p);
  }
}

// The accepted trial step of column i into lane l's stepper, as if try_step had computed
// it, with what is read after it: x1, and the stages of the dense output (k1, k3..k7) and
// of the next step (k7). Stage 2 and the error estimate are not read again (the error norm
// came with the batch; an event's retaken step is the stepper's own try_step).
template <class Batch, class Sys>
void scatter(const Batch& b, int i, Lane<Sys>& l) {
  auto& x1 = l.run.trial_end();
  copy_column(b.x1, i, x1);
  for (int s = 3; s <= 7; ++s) copy_column(b.k[s], i, l.dp.stage(s));
  l.dp.loaded_trial(l.x, l.run.t(), b.h[i], x1);
}

// The batch of the lanes' trial steps for the runs on Sys, and what fills and runs it.
template <class Sys>
struct BatchOf;
template <>
struct BatchOf<WheelsetSystem> {
  lanes::LaneBatch b{};
  bool table = false;  // the runs are on the profiles' contact table
  void set(int i, Lane<WheelsetSystem>& l) {
    lanes::set_lane_step(b, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys.branch(),
                         l.sys.model().p.delta);
    lanes::set_lane_rails(b, i, l.sys.model(), l.run.t(), l.run.h());
  }
  void run(const lanes::LaneConstants& c) {
    if (table) lanes::try_table_steps(c, b);
    else lanes::try_steps(c, b);
  }
  // the error's mean square came with the batch
  double error_mean_square(int i, Lane<WheelsetSystem>&) const { return b.err_mean_square[i]; }
};
template <>
struct BatchOf<TrackWheelsetSystem> {
  lanes::TrackLaneBatch b{};
  TrackState err;
  void set(int i, Lane<TrackWheelsetSystem>& l) {
    lanes::set_track_lane_step(b, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys.branch(),
                               l.sys.model().p.delta, l.sys.in_contact(LEFT), l.sys.in_contact(RIGHT));
    lanes::set_track_lane_rails(b, i, l.sys.model(), l.run.t(), l.run.h());
  }
  void run(const lanes::LaneConstants& c) { lanes::try_track_steps(c, b); }
  // the scalar path's norm (AdaptiveRun::after_trial) on the lane's columns: x1 goes where
  // the accepted step's load puts it again
  double error_mean_square(int i, Lane<TrackWheelsetSystem>& l) {
    TrackState& x1 = l.run.trial_end();
    copy_column(b.x1, i, x1);
    copy_column(b.err, i, err);
    return integrate::detail::error_mean_square(err, l.x, x1, l.opt.rtol, l.opt.atol);
  }
};

}  // namespace

namespace {

// The map's jobs as a queue taken from its end: the map's blocks list their points by
// increasing speed and GPE, and the last ones (near and above v_cr, lifting a wheel) run
// longest, so started first they do not leave the other lanes idle at the end of the block
// (close to a longest-first order, without knowing the runs' lengths in advance).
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

namespace {

// The lanes' loop over the queue's runs, all on Sys; `first` is the queue's first job.
template <class Sys>
void run_queue_on(AttractorRunQueue& queue, AttractorJob first, const AttractorOptions& o, int slots) {
  const VerticalModel vertical = first.model->p.vertical.model;
  const bool table = first.model->p.contact_table != nullptr;  // (the queue may drop first's model)
  std::optional<AttractorJob> pending = first;
  std::array<std::optional<Lane<Sys>>, lanes::max_lanes> lane;
  lanes::LaneConstants consts{};
  BatchOf<Sys> batch;
  batch.b.lanes = slots;
  if constexpr (std::is_same_v<Sys, WheelsetSystem>) {
    const integrate::AdaptiveOptions adaptive = integrate::adaptive_options(o.flow);
    batch.b.rtol = adaptive.rtol;
    batch.b.atol = adaptive.atol;
    batch.table = table;
  }
  // columns without a run compute on the first job's model (finite), and are ignored
  for (int c = 0; c < lanes::max_lanes; ++c) lanes::set_lane_model(consts, c, *first.model);
  std::size_t handed_out = 0;
  // the lane is freed before the queue hears of its end: the queue may then drop the model
  auto finish = [&](int i) {
    Lane<Sys>& l = *lane[i];
    AttractorResult result = l.observer.finish(l.x0, l.x, l.run.statistics());
    const std::size_t run = l.job;
    lane[i].reset();
    queue.finished(run, std::move(result));
  };
  auto refill = [&](int i) {
    for (;;) {
      std::optional<AttractorJob> job = pending ? pending : queue.next();
      pending.reset();
      if (!job) return;
      // one queue holds the runs of one sweep, on one vertical model
      if (job->model->p.vertical.model != vertical)
        throw std::logic_error("run_attractor_queue_in_lanes: runs of two vertical models in one queue");
      if ((job->model->p.contact_table != nullptr) != table)
        throw std::logic_error("run_attractor_queue_in_lanes: runs on a contact table and on the cone in one queue");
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
        lanes::park_lane(batch.b, i);
        continue;
      }
      batch.set(i, *lane[i]);
      any = true;
    }
    if (!any) return;
    batch.run(consts);
    for (int i = 0; i < slots; ++i) {
      if (!lane[i]) continue;
      Lane<Sys>& l = *lane[i];
      auto obs = [&l](const auto& step) { return l.observer.on_step(step); };
      auto load = [&batch, i, &l] { scatter(batch.b, i, l); };
      if (!(l.run.after_trial(obs, batch.error_mean_square(i, l), load) && l.run.next_trial())) finish(i);
    }
  }
}

}  // namespace

void run_attractor_queue_in_lanes(AttractorRunQueue& queue, const AttractorOptions& o, int slots) {
  slots = std::clamp(slots, 1, lanes::max_lanes);
  std::optional<AttractorJob> first = queue.next();
  if (!first) return;
  if (first->model->p.vertical.model == VerticalModel::Track)
    run_queue_on<TrackWheelsetSystem>(queue, *first, o, slots);
  else
    run_queue_on<WheelsetSystem>(queue, *first, o, slots);
}

}  // namespace wheelset::lanes
