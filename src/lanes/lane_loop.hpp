#pragma once
// The lanes' driver, shared by the attractor runs (lanes/attractor_lanes.hpp) and the
// time-domain runs (lanes/simulation_lanes.hpp): each run is the scalar path's resumable
// AdaptiveRun on its system, whose trial steps are computed for up to max_lanes runs at once
// (lanes/lane_step.hpp); accept/reject, events and the observer stay each run's own, so a
// run's steps do not depend on which driver advanced it (docs/performance.md, "SIMD lanes").
// Private to src/lanes/.

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/run_queue.hpp"
#include "wheelset/model/track/system.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace wheelset::lanes::detail {

// A run's integration in a lane: the adaptive Dormand-Prince run on Sys (WheelsetSystem,
// TrackWheelsetSystem, or a VehicleSystem on its VehicleModel), from x0.
template <class Sys>
struct LaneIntegration {
  using System = Sys;
  using Vec = typename Sys::state_type;
  template <class M>
  LaneIntegration(const M& m, const Vec& x0, const integrate::AdaptiveOptions& o)
      : sys(m), x(x0), opt(o), run(dp, sys, x, opt) {}
  Sys sys;
  integrate::DormandPrince54<Vec> dp;
  Vec x;
  integrate::AdaptiveOptions opt;
  integrate::AdaptiveRun<Vec, Sys> run;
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
template <class Batch, class L>
void scatter(const Batch& b, int i, L& l) {
  auto& x1 = l.run.trial_end();
  copy_column(b.x1, i, x1);
  for (int s = 3; s <= 7; ++s) copy_column(b.k[s], i, l.dp.stage(s));
  l.dp.loaded_trial(l.x, l.run.t(), b.h[i], x1);
}

// The scalar path's error norm (AdaptiveRun::after_trial) on column i of batch b for lane l,
// with err as the workspace: x1 goes where the accepted step's load puts it again.
template <class Batch, class L, class Vec>
double scalar_error_mean_square(const Batch& b, int i, L& l, Vec& err) {
  Vec& x1 = l.run.trial_end();
  copy_column(b.x1, i, x1);
  copy_column(b.err, i, err);
  return integrate::detail::error_mean_square(err, l.x, x1, l.opt.rtol, l.opt.atol);
}

// The batch of the lanes' trial steps for the runs on Sys, and what fills and runs it.
template <class Sys>
struct BatchOf;
// The constants of the runs on Sys (set_lane_model fills a lane's from a run's model).
template <class Sys>
struct LaneConstantsOf {
  using type = lanes::LaneConstants;
};
// The parameters that decide the runs' path: a wheelset's, a vehicle's first wheelset's.
inline const Parameters& run_parameters(const Model& m) noexcept { return m.p; }
inline const Parameters& run_parameters(const VehicleModel& vm) noexcept { return vm.wheelset[0].p; }
template <>
struct BatchOf<WheelsetSystem> {
  lanes::LaneBatch b{};
  bool table = false;  // the runs are on the profiles' contact table
  void tolerances(const integrate::AdaptiveOptions& o) {
    b.rtol = o.rtol;
    b.atol = o.atol;
  }
  void on_table(bool t) { table = t; }
  template <class L>
  void set(int i, L& l) {
    lanes::set_lane_step(b, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys.branch(),
                         l.sys.model().p.delta);
    lanes::set_lane_rails(b, i, l.sys.model(), l.run.t(), l.run.h());
  }
  void run(const lanes::LaneConstants& c) {
    if (table) lanes::try_table_steps(c, b);
    else lanes::try_steps(c, b);
  }
  // the error's mean square came with the batch
  template <class L>
  double error_mean_square(int i, L&) const {
    return b.err_mean_square[i];
  }
};
template <>
struct BatchOf<TrackWheelsetSystem> {
  lanes::TrackLaneBatch b{};
  TrackState err;
  bool table = false;  // the runs are on the profiles' contact table
  void tolerances(const integrate::AdaptiveOptions&) {}  // the norm is the scalar path's
  void on_table(bool t) { table = t; }
  template <class L>
  void set(int i, L& l) {
    lanes::set_track_lane_step(b, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys.branch(),
                               l.sys.model().p.delta, l.sys.in_contact(LEFT), l.sys.in_contact(RIGHT));
    lanes::set_track_lane_rails(b, i, l.sys.model(), l.run.t(), l.run.h());
  }
  void run(const lanes::LaneConstants& c) {
    if (table) lanes::try_table_track_steps(c, b);
    else lanes::try_track_steps(c, b);
  }
  // the scalar path's norm on the lane's columns
  template <class L>
  double error_mean_square(int i, L& l) {
    return scalar_error_mean_square(b, i, l, err);
  }
};

// The map's jobs as a queue taken from its end: the map's blocks list their points by
// increasing speed and GPE, and the last ones (near and above v_cr, lifting a wheel) run
// longest, so started first they do not leave the other lanes idle at the end of the block
// (close to a longest-first order, without knowing the runs' lengths in advance).
template <class Job, class Result>
class JobListQueue final : public RunQueue<Job, Result> {
 public:
  JobListQueue(const std::vector<Job>& jobs, std::vector<Result>& out)
      : jobs_(jobs), out_(out), left_(jobs.size()) {}
  std::optional<Job> next() override {
    if (left_ == 0) return std::nullopt;
    return jobs_[--left_];
  }
  // the queue hands out runs 0, 1, ... from the last job on
  void finished(std::size_t run, Result result) override { out_[jobs_.size() - 1 - run] = std::move(result); }

 private:
  const std::vector<Job>& jobs_;
  std::vector<Result>& out_;
  std::size_t left_;
};

// The lanes' loop over the queue's runs, all on L::System with the adaptive options
// `adaptive`; `first` is the queue's first job. L is a lane: a LaneIntegration with the
// job's index `job`, an `observer` taking every accepted step, built as L(job, o, index),
// and `result()` once the run has ended. Jobs carry the run's `model` (a pointer).
template <class L, class Job, class Result, class Options>
void run_queue_on(RunQueue<Job, Result>& queue, Job first, const Options& o, const integrate::AdaptiveOptions& adaptive,
                  int slots) {
  using Sys = typename L::System;
  const VerticalModel vertical = run_parameters(*first.model).vertical.model;
  const bool table = run_parameters(*first.model).contact_table != nullptr;  // (the queue may drop first's model)
  std::optional<Job> pending = std::move(first);
  std::array<std::optional<L>, lanes::max_lanes> lane;
  typename LaneConstantsOf<Sys>::type consts{};
  BatchOf<Sys> batch;
  batch.b.lanes = slots;
  batch.tolerances(adaptive);
  batch.on_table(table);
  // columns without a run compute on the first job's model (finite), and are ignored
  for (int c = 0; c < lanes::max_lanes; ++c) set_lane_model(consts, c, *pending->model);
  std::size_t handed_out = 0;
  // the lane is freed before the queue hears of its end: the queue may then drop the model
  auto finish = [&](int i) {
    Result result = lane[i]->result();
    const std::size_t run = lane[i]->job;
    lane[i].reset();
    queue.finished(run, std::move(result));
  };
  auto refill = [&](int i) {
    for (;;) {
      std::optional<Job> job = pending ? std::move(pending) : queue.next();
      pending.reset();
      if (!job) return;
      // one queue holds the runs of one sweep, on one vertical model
      if (run_parameters(*job->model).vertical.model != vertical)
        throw std::logic_error("lanes: runs of two vertical models in one queue");
      if ((run_parameters(*job->model).contact_table != nullptr) != table)
        throw std::logic_error("lanes: runs on a contact table and on the cone in one queue");
      lane[i].emplace(*job, o, handed_out++);
      if (lane[i]->run.next_trial()) {
        set_lane_model(consts, i, *job->model);
        return;
      }
      finish(i);
    }
  };
  for (;;) {
    // a lane left empty waits for the runs that other lanes' ends add to the queue
    int running = 0;
    for (int i = 0; i < slots; ++i) {
      if (!lane[i]) refill(i);
      if (!lane[i]) {
        lanes::park_lane(batch.b, i);
        continue;
      }
      batch.set(i, *lane[i]);
      ++running;
    }
    if (running == 0) return;
    // a batch that costs more than its runs' scalar trials (BatchOf<Sys>::scalar_trials):
    // each run's own trial step this time, the same bits as its lane's
    if constexpr (requires { batch.scalar_trials(running); }) {
      if (batch.scalar_trials(running)) {
        for (int i = 0; i < slots; ++i) {
          if (!lane[i]) continue;
          L& l = *lane[i];
          auto obs = [&l](const auto& step) { return l.observer.on_step(step); };
          l.run.trial();
          if (!(l.run.after_trial(obs) && l.run.next_trial())) finish(i);
        }
        continue;
      }
    }
    batch.run(consts);
    for (int i = 0; i < slots; ++i) {
      if (!lane[i]) continue;
      L& l = *lane[i];
      auto obs = [&l](const auto& step) { return l.observer.on_step(step); };
      auto load = [&batch, i, &l] { scatter(batch.b, i, l); };
      if (!(l.run.after_trial(obs, batch.error_mean_square(i, l), load) && l.run.next_trial())) finish(i);
    }
  }
}

}  // namespace wheelset::lanes::detail
