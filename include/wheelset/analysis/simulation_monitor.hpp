#pragma once
// What a time-domain run (analysis/simulation.hpp) does besides integrating: the safety
// monitoring at every step end and the samples on the output grid handed to the sink. One
// class for the scalar path (simulate) and the SIMD lanes (lanes/simulation_lanes.hpp), so a
// run's summary and samples do not depend on which driver advanced it.

#include <cmath>
#include <span>
#include <type_traits>

#include "wheelset/analysis/safety_envelope.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/integrate/system.hpp"
#include "wheelset/model/irregularity/rail_hook.hpp"
#include "wheelset/model/track/system.hpp"

namespace wheelset {

inline bool all_outputs_finite(const Outputs& o) noexcept {
  const double v[] = {o.N[0], o.N[1], o.Fx[0], o.Fx[1], o.Fy[0], o.Fy[1], o.F_flange, o.YQ[0],
                      o.YQ[1], o.SumY, o.P[0], o.P[1], o.yddot, o.xi_x[0], o.xi_x[1], o.xi_y[0], o.xi_y[1]};
  // v * 0 is +-0 for a finite v and NaN for an infinite or NaN one, and a sum with a NaN in
  // it is NaN: one branch instead of 17 (this runs at every step end and every sample)
  double zero_unless_non_finite = 0.0;
  for (double x : v) zero_unless_non_finite += x * 0.0;
  return zero_unless_non_finite == 0.0;
}

// Safety monitoring at every step end, and sampling for the sink; Vec is the state of the
// vertical model's system (State: rigid, TrackState: track, docs/model.md §17). The sinks,
// the progress function and the summary are the caller's and must outlive the monitor.
template <class Vec>
class SimulationMonitor {
 public:
  static constexpr bool track = std::is_same_v<Vec, TrackState>;

  // Samples go to sink with their outputs, or, when state_sink is set, to state_sink
  // without them (simulate_states).
  SimulationMonitor(const Model& m, const RunSpec& s, const SampleSink& sink, const StateSink& state_sink,
                    const ProgressFn& progress, RunSummary& r)
      : m_(m), s_(s), sink_(sink), state_sink_(state_sink), progress_(progress), r_(r), envelope_(flange_clearance(m.p)) {
    // samples at k * interval for k = 0..n with n * interval <= duration (+ round-off)
    last_sample_ = static_cast<long>(std::floor(s.duration / s.output_interval * (1.0 + 1e-12)));
  }

  // The run's initial state of the system: the lateral state in its head, the track model's
  // other states at its static equilibrium (zero). Sampled at t = 0 if finite.
  static Vec initial_state(const RunSpec& s) {
    Vec x = Vec::Zero();
    x.template head<state_size>() = s.initial;
    return x;
  }
  void start(const Vec& x) {
    last_good_ = x;
    sample(0.0, x);
  }

  Outputs outputs(const Vec& x, double t) const {
    if constexpr (track) return evaluate_track_outputs(m_, x, t);
    else return evaluate_outputs(m_, x, t);
  }
  static State lateral(const Vec& x) {
    if constexpr (track) return lateral_state(x);
    else return x;
  }

  // One accepted step of the adaptive integrator (a step view with dense output,
  // integrate/dispatch.hpp): the grid's samples it covers, then its end; false stops the run.
  template <class Step>
  bool on_step(const Step& step) {
    const double t1 = step.t_end();
    while (samples_left() && next_sample_time() <= t1) {
      const double ts = next_sample_time();
      if (ts == t1) xs_ = step.state_end();
      else step.dense(ts, xs_);
      if (!grid_sample(ts, xs_)) return false;
    }
    return step_end(step.t_begin(), t1, step.state_end());
  }

  // Processes the state at a step end; returns false to stop the run.
  bool step_end(double t_prev, double t, const Vec& x) {
    envelope_.add_step_end(t_prev, t, x[Y], lateral_relative_to_rails(m_, x[Y], t));
    const Outputs o = outputs(x, t);
    if (!x.allFinite() || !all_outputs_finite(o)) {
      r_.status = RunStatus::BlowUp;
      r_.status_time = t;
      return false;
    }
    last_good_ = x;
    last_good_t_ = t;
    envelope_.add_outputs(t, o);
    r_.t_end = t;
    if (std::abs(x[Y]) > s_.derail_limit) {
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
  // False (nothing written) when the sampled state or its outputs are not finite; the
  // outputs of a state handed to the state sink are the receiver's to evaluate and check.
  bool sample(double t, const Vec& x) {
    if (!x.allFinite()) return false;
    if (state_sink_) {
      state_sink_(t, std::span<const double>(x.data(), std::size_t(x.size())));
    } else {
      const Outputs o = outputs(x, t);
      if (!all_outputs_finite(o)) return false;
      if (sink_) sink_(t, lateral(x), o);
    }
    ++r_.samples;
    ++next_sample_;
    last_written_t_ = t;
    return true;
  }
  // A sample on the output grid that is not finite ends the run as a blow-up: the grid
  // point cannot be skipped (the file would miss a row) nor retried (it would not move on).
  bool grid_sample(double t, const Vec& x) {
    if (sample(t, x)) return true;
    r_.status = RunStatus::BlowUp;
    r_.status_time = t;
    return false;
  }

  // The summary once the integrator has stopped with statistics st: its counts, the status
  // of an integration that failed, and a run that stopped early also reports its last good
  // state.
  void finish(const integrate::Statistics& st) {
    RunSummary& r = r_;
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
    if (r.status == RunStatus::Completed) r.t_end = s_.duration;
    if (r.status != RunStatus::Completed && !(r.samples > 0 && last_good_t_ <= last_written_t_))
      sample(last_good_t_, last_good_);
    r.final_state = lateral(last_good_);
    r.envelope = envelope_.envelope(r.t_end);
  }

 private:
  const Model& m_;
  const RunSpec& s_;
  const SampleSink& sink_;
  const StateSink& state_sink_;
  const ProgressFn& progress_;
  RunSummary& r_;
  SafetyEnvelopeAccumulator envelope_;
  long next_sample_ = 0;
  long last_sample_ = 0;
  long calls_ = 0;
  double last_written_t_ = -1.0;
  Vec last_good_ = Vec::Zero();
  double last_good_t_ = 0.0;
  Vec xs_ = Vec::Zero();
};

}  // namespace wheelset
