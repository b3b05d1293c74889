#include "wheelset/wear/segment_work.hpp"

#include <algorithm>
#include <cmath>

#include "wheelset/analysis/safety_envelope.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/wear/frictional_work_system.hpp"
#include "wheelset/wear/segment_work_run.hpp"

namespace wheelset::wear {

bool SegmentStepMonitor::check(const WorkState& z, double t) {
  if (!z.allFinite()) {
    status = SimulationStatus::BlowUp;
    return false;
  }
  envelope.add_displacement(z[Y]);
  if (std::abs(z[Y]) > derail_limit) {
    status = SimulationStatus::Derailed;
    return false;
  }
  if (!envelope.wheel_lift()) envelope.add_normal_loads(t, normal_loads(m, t));
  return true;
}

namespace {

SimulationStatus from_stop(integrate::Stop s, const SegmentStepMonitor& mon) {
  switch (s) {
    case integrate::Stop::Completed: return SimulationStatus::Ok;
    case integrate::Stop::Observer: return mon.status;
    case integrate::Stop::NonFinite:
    case integrate::Stop::MaxSteps: return SimulationStatus::BlowUp;
    case integrate::Stop::StepUnderflow: return SimulationStatus::StepUnderflow;
  }
  return SimulationStatus::BlowUp;
}

void add(SegmentWorkStatistics& st, const integrate::Statistics& s) {
  st.steps += s.accepted;
  st.rejected_steps += s.rejected;
  st.flange_events += s.events;
  st.rhs_evaluations += s.rhs_evaluations;
}

}  // namespace

SegmentPieces::SegmentPieces(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& request,
                             SegmentWorkStatistics& stats)
    : n(model.p.n_seg), T_seg(rotation_period(model) / n), first_averaged(static_cast<long>(request.settle) * n),
      pieces(static_cast<long>(request.settle + request.n_rev) * n), settings(in),
      // dopri5: the first step of a piece is the largest step the controller took in the
      // previous piece (deterministic, so a resumed run repeats it bit for bit); the very
      // first piece of a call chooses its own (or uses dt if given / non-adaptive)
      carry_step(in.method == Method::DormandPrince && in.adaptive), rq(request), st(stats) {
  // fixed steps: a whole number of steps per segment passage, so the step divides T_seg
  if (in.method != Method::DormandPrince)
    settings.dt = T_seg / static_cast<double>(std::max(1L, static_cast<long>(std::ceil(T_seg / in.dt - 1e-9))));
}

SegmentStepMonitor SegmentPieces::monitor(const Model& model) const {
  SafetyEnvelope start;
  start.max_abs_y = st.max_abs_y;
  start.wheel_lift = st.wheel_lift;
  return SegmentStepMonitor{model, rq.derail_limit, SafetyEnvelopeAccumulator(flange_clearance(model.p), start)};
}

SimulationStatus SegmentPieces::end_piece(long i, const integrate::Statistics& s, double h_max_seen,
                                          const WorkState& z, const SegmentStepMonitor& mon,
                                          std::vector<double> (&Wbar)[2]) {
  add(st, s);
  if (carry_step) {
    settings.dt = std::min(h_max_seen, T_seg);
    settings.dt_given = true;
  }
  const SimulationStatus status = from_stop(s.stop, mon);
  if (status == SimulationStatus::Ok && i >= first_averaged) {
    const std::size_t k = static_cast<std::size_t>(n - 1 - (i % n));  // segment in contact
    Wbar[LEFT][k] += z[W_L];
    Wbar[RIGHT][k] += z[W_R];
  }
  return status;
}

SimulationStatus SegmentPieces::finish(SimulationStatus status, const SegmentStepMonitor& mon, const WorkState& z,
                                       State& x, std::vector<double> (&Wbar)[2]) {
  st.max_abs_y = mon.envelope.max_abs_y();
  st.wheel_lift = mon.envelope.wheel_lift();
  if (status != SimulationStatus::Ok) return status;
  const double inv = 1.0 / rq.n_rev;
  for (int j = 0; j < 2; ++j)
    for (double& w : Wbar[j]) w *= inv;
  x = z.head<state_size>();
  st.revolutions += rq.settle + rq.n_rev;
  return SimulationStatus::Ok;
}

namespace {

void clear(std::vector<double> (&Wbar)[2]) {
  std::fill(Wbar[LEFT].begin(), Wbar[LEFT].end(), 0.0);
  std::fill(Wbar[RIGHT].begin(), Wbar[RIGHT].end(), 0.0);
}

// Integrates every segment passage; accumulates the work.
SimulationStatus run_pieces(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq,
                            State& x, std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st) {
  SegmentPieces pieces(model, in, rq, st);
  FrictionalWorkSystem sys(model);
  SegmentStepMonitor mon = pieces.monitor(model);
  clear(Wbar);
  WorkState z;
  z.head<state_size>() = x;
  SimulationStatus status = SimulationStatus::Ok;
  for (long i = 0; i < pieces.pieces && status == SimulationStatus::Ok; ++i) {
    z[W_L] = 0.0;
    z[W_R] = 0.0;
    double h_max_seen = 0.0;
    const integrate::Statistics s = integrate::integrate_with(
        pieces.settings, sys, z, pieces.t_begin(i), pieces.t_end(i), [&](const auto& step) {
          h_max_seen = std::max(h_max_seen, step.step_size());
          return mon.check(step.state_end(), step.t_end());
        });
    status = pieces.end_piece(i, s, h_max_seen, z, mon, Wbar);
  }
  return pieces.finish(status, mon, z, x, Wbar);
}

}  // namespace

SimulationStatus simulate_segment_work(const Model& model, const IntegratorSettings& integrator,
                                       const SegmentWorkRequest& request, State& x,
                                       std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st) {
  const std::size_t n = static_cast<std::size_t>(model.p.n_seg);
  for (int j = 0; j < 2; ++j)
    if (Wbar[j].size() != n) Wbar[j].assign(n, 0.0);
  return run_pieces(model, integrator, request, x, Wbar, st);
}

bool segment_work_run_applies(const IntegratorSettings& in) {
  return in.method == Method::DormandPrince && in.adaptive;
}

SegmentWorkRun::SegmentWorkRun(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq,
                               State& x, std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st)
    : rq_(rq), pieces_(model, in, rq_, st), x_(x), Wbar_(Wbar), sys_(model), mon_(pieces_.monitor(model)),
      run_(dp_, sys_, z_, opt_) {
  const std::size_t n = static_cast<std::size_t>(model.p.n_seg);
  for (int j = 0; j < 2; ++j)
    if (Wbar[j].size() != n) Wbar[j].assign(n, 0.0);
  clear(Wbar);
  z_.head<state_size>() = x;
  over_ = pieces_.pieces <= 0;
  if (over_) status_ = pieces_.finish(status_, mon_, z_, x_, Wbar_);
}

bool SegmentWorkRun::observe(double h, const WorkState& z, double t) {
  h_max_seen_ = std::max(h_max_seen_, h);
  return mon_.check(z, t);
}

bool SegmentWorkRun::next_trial() {
  for (;;) {
    if (over_) return false;
    if (in_piece_) {
      if (!stopped_ && run_.next_trial()) return true;
      // the piece is over: integrate_adaptive returned here
      in_piece_ = false;
      status_ = pieces_.end_piece(piece_, run_.statistics(), h_max_seen_, z_, mon_, Wbar_);
      ++piece_;
      if (status_ != SimulationStatus::Ok || piece_ >= pieces_.pieces) {
        over_ = true;
        status_ = pieces_.finish(status_, mon_, z_, x_, Wbar_);
        return false;
      }
    }
    // the next piece, as integrate_with starts it, with the options of the settings; the
    // stepper is reused: start() computes its first stage, and a trial sets the rest
    z_[W_L] = 0.0;
    z_[W_R] = 0.0;
    h_max_seen_ = 0.0;
    opt_ = integrate::adaptive_options(pieces_.settings);
    stopped_ = false;
    run_.start(pieces_.t_begin(piece_), pieces_.t_end(piece_));
    in_piece_ = true;
  }
}

}  // namespace wheelset::wear
