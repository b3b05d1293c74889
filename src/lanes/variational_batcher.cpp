#include "wheelset/lanes/variational_batcher.hpp"

#include <algorithm>
#include <optional>

#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/variational_lanes.hpp"

#include "lane_loop.hpp"

namespace wheelset::lanes {

struct VariationalBatcher::Request {
  const Model* model = nullptr;
  State x0;
  double t0 = 0.0, duration = 0.0;
  IntegratorSettings settings;
  FlowSensitivity result;
  std::exception_ptr error;
  bool done = false;  // result or error is set (under the batcher's mutex)
  std::condition_variable cv;
};

namespace detail {

// The lanes' batch of variational trial steps (lanes/variational_lanes.hpp); the error's norm
// over the 48 components is the scalar path's, on the lane's columns.
template <>
struct BatchOf<VariationalSystem> {
  lanes::VariationalLaneBatch b{};
  VariationalState err;
  void tolerances(const integrate::AdaptiveOptions&) {}
  void on_table(bool) {}  // variational_lanes_apply: never on a table
  template <class L>
  void set(int i, L& l) {
    lanes::set_variational_lane_step(b, i, l.x.data(), l.dp.derivative_begin().data(), l.run.t(), l.run.h(),
                                     l.sys.branch(), l.sys.model().p.delta);
  }
  // fewer than half the lanes running: their trial steps on the scalar path. Every lane of a
  // batch computes, running or not, and a batch of max_lanes costs more than half as many
  // scalar trial steps on the targets where the lanes apply (docs/performance.md, the
  // variational lanes' row).
  bool scalar_trials(int running) const noexcept { return 2 * running < max_lanes; }
  void run(const lanes::LaneConstants& c) { lanes::try_variational_steps(c, b); }
  template <class L>
  double error_mean_square(int i, L& l) {
    return scalar_error_mean_square(b, i, l, err);
  }
};

}  // namespace detail

namespace {

struct VariationalJob {
  const Model* model = nullptr;  // run_queue_on reads the run's parameters from it
  VariationalBatcher::Request* request = nullptr;
};

// One run in a lane: flow_with_sensitivity's integration as a resumable AdaptiveRun.
struct VariationalLane : detail::LaneIntegration<VariationalSystem> {
  struct Observer {
    template <class Step>
    bool on_step(const Step&) const noexcept {
      return true;  // flow_with_sensitivity has no observer
    }
  };
  VariationalLane(const VariationalJob& j, const integrate::AdaptiveOptions&, std::size_t index)
      : detail::LaneIntegration<VariationalSystem>(*j.model, VariationalSystem::initial(j.request->x0),
                                                   integrate::adaptive_options(j.request->settings)),
        job(index) {
    run.start(j.request->t0, j.request->t0 + j.request->duration);
  }
  // flow_with_sensitivity's result from the run's end
  FlowSensitivity result() const { return flow_sensitivity_at_end(x, run.statistics()); }
  Observer observer;
  std::size_t job;
};

}  // namespace

// The batcher's queued runs as one driver's RunQueue: the runs it takes are numbered in the
// order taken; a finished run's caller is woken (under the mutex, so that the request, on the
// caller's stack, outlives the notification).
class RequestQueue final : public RunQueue<VariationalJob, FlowSensitivity> {
 public:
  explicit RequestQueue(VariationalBatcher& b) : b_(b) {}
  std::optional<VariationalJob> next() override {
    std::lock_guard<std::mutex> lock(b_.mtx_);
    if (b_.pending_.empty()) return std::nullopt;
    VariationalBatcher::Request* r = b_.pending_.front();
    b_.pending_.pop_front();
    taken_.push_back(r);
    return VariationalJob{r->model, r};
  }
  void finished(std::size_t run, FlowSensitivity result) override {
    std::lock_guard<std::mutex> lock(b_.mtx_);
    VariationalBatcher::Request* r = taken_[run];
    taken_[run] = nullptr;
    r->result = std::move(result);
    r->done = true;
    r->cv.notify_one();
  }
  // every run taken and not finished ends with `error`
  void fail(const std::exception_ptr& error) {
    std::lock_guard<std::mutex> lock(b_.mtx_);
    for (VariationalBatcher::Request*& r : taken_) {
      if (r == nullptr) continue;
      r->error = error;
      r->done = true;
      r->cv.notify_one();
      r = nullptr;
    }
  }

 private:
  VariationalBatcher& b_;
  std::vector<VariationalBatcher::Request*> taken_;
};

bool variational_lanes_apply(const Model& m, const IntegratorSettings& o, bool with_speed) {
  // lanes_apply's rule for the motion, less what the variational kernel does not carry: the
  // profiles' table, the track model and the irregular track's rails
  return with_speed && lanes_apply(m, o) && m.p.contact_table == nullptr &&
         m.p.vertical.model != VerticalModel::Track && !m.irregularity &&
         vector_lanes() >= variational_lanes_min_width;
}

VariationalBatcher::VariationalBatcher(int drivers) {
  drivers = std::max(drivers, 1);
  drivers_.reserve(static_cast<std::size_t>(drivers));
  for (int i = 0; i < drivers; ++i) drivers_.emplace_back([this] { drive(); });
}

VariationalBatcher::~VariationalBatcher() {
  {
    std::lock_guard<std::mutex> lock(mtx_);
    closing_ = true;
  }
  queued_.notify_all();
  for (std::thread& d : drivers_) d.join();
}

FlowSensitivity VariationalBatcher::flow(const Model& m, const State& x0, double t0, double duration,
                                         const IntegratorSettings& o, bool with_speed) {
  if (!variational_lanes_apply(m, o, with_speed)) return flow_with_sensitivity(m, x0, t0, duration, o, with_speed);
  Request r;
  r.model = &m;
  r.x0 = x0;
  r.t0 = t0;
  r.duration = duration;
  r.settings = o;
  std::unique_lock<std::mutex> lock(mtx_);
  pending_.push_back(&r);
  queued_.notify_one();
  r.cv.wait(lock, [&r] { return r.done; });
  if (r.error) std::rethrow_exception(r.error);
  return r.result;
}

// A driver: waits for a queued run, then runs the queue in its lanes until no lane runs and
// nothing is queued (a lane left empty takes the next run queued meanwhile).
void VariationalBatcher::drive() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mtx_);
      queued_.wait(lock, [this] { return closing_ || !pending_.empty(); });
      if (pending_.empty()) return;  // closing, and nothing left
    }
    RequestQueue queue(*this);
    std::optional<VariationalJob> first = queue.next();
    if (!first) continue;  // another driver took it
    const integrate::AdaptiveOptions adaptive = integrate::adaptive_options(first->request->settings);
    try {
      detail::run_queue_on<VariationalLane>(queue, *first, adaptive, adaptive, max_lanes);
    } catch (...) {
      queue.fail(std::current_exception());
    }
  }
}

}  // namespace wheelset::lanes
