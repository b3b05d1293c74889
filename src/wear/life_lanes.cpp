#include "wheelset/wear/life_lanes.hpp"

#include <array>
#include <atomic>
#include <cstring>
#include <optional>
#include <thread>

#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/lanes/work_lanes.hpp"
#include "wheelset/wear/segment_work_run.hpp"

namespace wheelset::wear {

bool life_lanes_apply(const WearSpec& base) {
  const IntegratorSettings& in = base.integrator;
  if (base.parameters.vehicle.vehicle != Vehicle::wheelset || !segment_work_run_applies(in) || !in.locate_events)
    return false;
  const Model m = make_model(base.parameters, base.speed);
  return !m.contact.general && !m.contact.spin && m.irregularity == nullptr &&
         m.p.vertical.model != VerticalModel::Track;
}

namespace {

// One point of the map in a lane: its wear run, the wear step in progress and that step's
// current segment-work run.
struct PointLane {
  PointLane(const WearSpec& base, std::size_t i, double gpe_, double beta_)
      : index(i), gpe(gpe_), beta(beta_), spec(life_point_spec(base, gpe, gpe, beta)), st(initial_wear_state(spec)) {}

  // Advances the wear run to its next trial step (a new run's model into column `lane` of
  // c); false once the wear run is over.
  bool next_trial(lanes::LaneConstants& c, int lane) {
    for (;;) {
      if (run) {
        if (run->next_trial()) return true;
        step->finished(run->status(), st);
        run.reset();
      }
      if (step) {
        if (const std::optional<SegmentWorkRequest> rq = step->next(st)) {
          run.emplace(step->model(), spec.integrator, *rq, step->run_state(), step->work(), st.stats);
          lanes::set_lane_model(c, lane, step->model());
          continue;
        }
        step->finish(st);
        step.reset();
      }
      if (wear_finished(spec, st)) return false;
      step.emplace(spec, st);
    }
  }

  std::size_t index;
  double gpe, beta;
  WearSpec spec;
  WearState st;
  std::optional<WearStepRun> step;
  std::optional<SegmentWorkRun> run;
};

// Column i of rows into out (one state of the batch).
void copy_column(const double (&rows)[lanes::n_work_state][lanes::max_lanes], int i, WorkState& out) {
  for (int r = 0; r < lanes::n_work_state; ++r) out[r] = rows[r][i];
}

// The trial of lane i's run from the batch: its error's mean square (the scalar path's norm
// on the lane's columns, as AdaptiveRun::after_trial computes it), then after_trial, which
// loads x1 and the stages the stepper reads after an accepted step (k3..k7).
void after_batch(const lanes::WorkLaneBatch& b, int i, SegmentWorkRun& r, const integrate::AdaptiveOptions& opt) {
  SegmentWorkRun::Run& run = r.run();
  WorkState& x1 = run.trial_end();
  WorkState err;
  copy_column(b.x1, i, x1);
  copy_column(b.err, i, err);
  const double e2 = integrate::detail::error_mean_square(err, run.state(), x1, opt.rtol, opt.atol);
  r.after_trial(e2, [&] {
    copy_column(b.x1, i, x1);
    for (int s = 3; s <= 7; ++s) copy_column(b.k[s], i, run.stepper().stage(s));
    run.stepper().loaded_trial(run.state(), run.t(), b.h[i], x1);
  });
}

// One thread's lanes: points from `next` until none is left (or o.stop).
void run_lanes(const WearSpec& base, const LifeMapOptions& o, std::atomic<std::size_t>& next,
               std::atomic<std::size_t>& done, std::vector<LifePoint>& points, const sweeps::PointProgress& progress) {
  const std::size_t nb = o.betas.size();
  const integrate::AdaptiveOptions opt = integrate::adaptive_options(base.integrator);
  std::array<std::optional<PointLane>, lanes::max_lanes> lane;
  lanes::LaneConstants consts{};
  lanes::WorkLaneBatch batch{};
  batch.lanes = lanes::max_lanes;
  // columns without a point compute on the base's model (finite), and are ignored
  const Model first = make_model(base.parameters, base.speed);
  for (int c = 0; c < lanes::max_lanes; ++c) lanes::set_lane_model(consts, c, first);
  auto finish = [&](int i) {
    const PointLane& p = *lane[i];
    points[p.index] = life_point_result(p.spec, p.gpe, p.gpe, p.beta, p.st);
    lane[i].reset();
    const std::size_t d = done.fetch_add(1) + 1;
    if (progress) progress(d, points.size());
  };
  auto refill = [&](int i) {
    for (;;) {
      if (o.stop != nullptr && o.stop->load(std::memory_order_relaxed)) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= points.size()) return;
      lane[i].emplace(base, k, o.gpes[k / nb], o.betas[k % nb]);
      if (lane[i]->next_trial(consts, i)) return;
      finish(i);
    }
  };
  for (;;) {
    bool any = false;
    for (int i = 0; i < lanes::max_lanes; ++i) {
      if (!lane[i]) refill(i);
      if (!lane[i]) {
        lanes::park_lane(batch, i);
        continue;
      }
      SegmentWorkRun::Run& run = lane[i]->run->run();
      lanes::set_work_lane_step(batch, i, lane[i]->step->model(), run.state().data(),
                                run.stepper().derivative_begin().data(), run.t(), run.h(), run.system().branch());
      any = true;
    }
    if (!any) return;
    lanes::try_work_steps(consts, batch);
    for (int i = 0; i < lanes::max_lanes; ++i) {
      if (!lane[i]) continue;
      after_batch(batch, i, *lane[i]->run, opt);
      if (!lane[i]->next_trial(consts, i)) finish(i);
    }
  }
}

}  // namespace

std::vector<LifePoint> life_map_in_lanes(const WearSpec& base, const LifeMapOptions& o,
                                         const sweeps::PointProgress& progress) {
  std::vector<LifePoint> points(o.gpes.size() * o.betas.size());
  std::atomic<std::size_t> next{0}, done{0};
  const int nt = std::max(1, std::min<int>(o.threads, static_cast<int>(std::max<std::size_t>(points.size(), 1))));
  std::vector<std::thread> pool;
  for (int k = 1; k < nt; ++k) pool.emplace_back([&] { run_lanes(base, o, next, done, points, progress); });
  run_lanes(base, o, next, done, points, progress);
  for (std::thread& t : pool) t.join();
  return points;
}

}  // namespace wheelset::wear
