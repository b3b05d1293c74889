#include "wheelset/analysis/simulation.hpp"

#include <chrono>
#include <cmath>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/euler.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"

namespace wheelset {

const char* to_string(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Derailed: return "derailed";
    case RunStatus::BlowUp: return "blow_up";
    case RunStatus::StepUnderflow: return "step_size_underflow";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "?";
}

namespace {

bool all_finite(const Outputs& o) {
  const double v[] = {o.N[0], o.N[1], o.Fx[0], o.Fx[1], o.Fy[0], o.Fy[1], o.F_flange, o.YQ[0],
                      o.YQ[1], o.SumY, o.P[0], o.P[1], o.yddot, o.xi_x[0], o.xi_x[1], o.xi_y[0], o.xi_y[1]};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Safety monitoring at every step end, and sampling for the sink.
class Monitor {
 public:
  Monitor(const Model& m, const RunSpec& s, const SampleSink& sink, const ProgressFn& progress, RunSummary& r)
      : m_(m), s_(s), sink_(sink), progress_(progress), r_(r) {}

  // Processes the state at a step end; returns false to stop the run.
  bool step_end(double t_prev, double t, const State& x) {
    const double ay = std::abs(x[Y]);
    r_.max_abs_y = std::max(r_.max_abs_y, ay);
    const bool contact = ay > m_.p.delta;
    contact_time_ += 0.5 * (t - t_prev) * (double(contact) + double(prev_contact_));
    prev_contact_ = contact;
    const Outputs o = evaluate_outputs(m_, x, t);
    if (!x.allFinite() || !all_finite(o)) {
      r_.status = RunStatus::BlowUp;
      r_.status_time = t;
      return false;
    }
    last_good_ = x;
    last_good_t_ = t;
    r_.max_YQ = std::max({r_.max_YQ, std::abs(o.YQ[0]), std::abs(o.YQ[1])});
    r_.max_SumY = std::max(r_.max_SumY, std::abs(o.SumY));
    if ((o.lifted[0] || o.lifted[1]) && !r_.wheel_lift) {
      r_.wheel_lift = true;
      r_.wheel_lift_time = t;
    }
    r_.t_end = t;
    if (ay > s_.derail_limit) {
      r_.status = RunStatus::Derailed;
      r_.derailed = true;
      r_.status_time = t;
      return false;
    }
    if (progress_ && (++calls_ & 255) == 0) {
      if (!progress_(t / s_.duration)) {
        r_.status = RunStatus::Interrupted;
        r_.status_time = t;
        return false;
      }
    }
    return true;
  }

  double next_sample_time() const { return double(next_sample_) * s_.output_interval; }
  bool samples_left() const { return next_sample_ <= last_sample_; }
  void sample(double t, const State& x) {
    if (!x.allFinite()) return;
    const Outputs o = evaluate_outputs(m_, x, t);
    if (!all_finite(o)) return;
    if (sink_) sink_(t, x, o);
    ++r_.samples;
    ++next_sample_;
    last_written_t_ = t;
  }
  // A run that stopped early also reports its last good state.
  void final_sample(double t, const State& x) {
    if (r_.samples > 0 && t <= last_written_t_) return;
    sample(t, x);
  }
  double contact_time() const { return contact_time_; }
  const State& last_good() const { return last_good_; }
  double last_good_time() const { return last_good_t_; }
  void set_start(const State& x) { last_good_ = x; }
  void set_last_sample(long n) { last_sample_ = n; }

 private:
  const Model& m_;
  const RunSpec& s_;
  const SampleSink& sink_;
  const ProgressFn& progress_;
  RunSummary& r_;
  double contact_time_ = 0.0;
  bool prev_contact_ = false;
  long next_sample_ = 0;
  long last_sample_ = 0;
  long calls_ = 0;
  double last_written_t_ = -1.0;
  State last_good_ = State::Zero();
  double last_good_t_ = 0.0;
};

template <class Stepper>
integrate::Statistics run_fixed(const Model& model, const RunSpec& s, Monitor& mon, State& x) {
  Stepper stepper;
  WheelsetSystem sys(model);
  const double dt = s.integrator.dt;
  const long every = std::max(1L, std::lround(s.output_interval / dt));
  long i = 0;
  double t_prev = 0.0;
  return integrate::integrate_fixed(stepper, sys, x, 0.0, s.duration, dt, [&](double t, const State& xs) {
    const bool first = (i == 0 && t == 0.0);
    if (!first && !mon.step_end(t_prev, t, xs)) return false;
    t_prev = t;
    if (i % every == 0 && mon.samples_left()) mon.sample(t, xs);
    ++i;
    return true;
  });
}

integrate::Statistics run_dopri(const Model& model, const RunSpec& s, Monitor& mon, State& x) {
  integrate::DormandPrince54<State> dp;
  WheelsetSystem sys(model);
  integrate::AdaptiveOptions opt;
  opt.rtol = s.integrator.rtol;
  opt.atol = s.integrator.atol;
  opt.h_max = s.integrator.max_step;
  opt.adaptive = s.integrator.adaptive;
  opt.locate_events = s.integrator.locate_events;
  opt.h_initial = (s.integrator.dt_given || !s.integrator.adaptive) ? s.integrator.dt : 0.0;
  mon.sample(0.0, x);
  State xs;
  return integrate::integrate_adaptive(dp, sys, x, 0.0, s.duration, opt,
                                       [&](const integrate::DormandPrince54<State>& step) {
                                         const double t1 = step.t_end();
                                         while (mon.samples_left() && mon.next_sample_time() <= t1) {
                                           const double ts = mon.next_sample_time();
                                           if (ts == t1) xs = step.state_end();
                                           else step.dense(ts, xs);
                                           mon.sample(ts, xs);
                                         }
                                         return mon.step_end(step.t_begin(), t1, step.state_end());
                                       });
}

}  // namespace

RunSummary simulate(const RunSpec& s, const SampleSink& sink, const ProgressFn& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunSummary r;
  const Model model = make_model(s.parameters, s.speed);
  Monitor mon(model, s, sink, progress, r);
  // samples at k * interval for k = 0..n with n * interval <= duration (+ round-off)
  mon.set_last_sample(static_cast<long>(std::floor(s.duration / s.output_interval * (1.0 + 1e-12))));
  State x = s.initial;
  mon.set_start(x);
  integrate::Statistics st;
  switch (s.integrator.method) {
    case Method::Euler: st = run_fixed<integrate::Euler<State>>(model, s, mon, x); break;
    case Method::RK4: st = run_fixed<integrate::RungeKutta4<State>>(model, s, mon, x); break;
    case Method::DormandPrince: st = run_dopri(model, s, mon, x); break;
  }
  r.steps = st.accepted;
  r.rejected_steps = st.rejected;
  r.flange_events = st.events;
  r.rhs_evaluations = st.rhs_evaluations;
  switch (st.stop) {
    case integrate::Stop::Completed:
    case integrate::Stop::Observer: break;  // status set by the monitor
    case integrate::Stop::NonFinite:
    case integrate::Stop::MaxSteps:
      r.status = RunStatus::BlowUp;
      r.status_time = st.t;
      break;
    case integrate::Stop::StepUnderflow:
      r.status = RunStatus::StepUnderflow;
      r.status_time = st.t;
      break;
  }
  if (r.status == RunStatus::Completed) r.t_end = s.duration;
  if (r.status != RunStatus::Completed) mon.final_sample(mon.last_good_time(), mon.last_good());
  r.final_state = mon.last_good();
  r.flange_contact_fraction = r.t_end > 0.0 ? mon.contact_time() / r.t_end : 0.0;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace wheelset
