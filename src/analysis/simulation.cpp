#include "wheelset/analysis/simulation.hpp"

#include <chrono>
#include <cmath>
#include <span>

#include "wheelset/analysis/simulation_monitor.hpp"
#include "wheelset/integrate/dispatch.hpp"

namespace wheelset {

namespace {

// Integrates with the scenario's method; the monitor sees every step end and samples the
// output grid (fixed steps: every n-th step; dopri5: on the dense output).
template <class Sys, class Vec>
integrate::Statistics run(const Model& model, const RunSpec& s, SimulationMonitor<Vec>& mon, Vec& x) {
  Sys sys(model);
  const long every = std::max(1L, std::lround(s.output_interval / s.integrator.dt));
  long i = 0;
  mon.start(x);
  return integrate::integrate_with(s.integrator, sys, x, 0.0, s.duration, [&](const auto& step) {
    if constexpr (integrate::has_dense_output<decltype(step)>) {
      return mon.on_step(step);
    } else {
      const double t1 = step.t_end();
      if (!mon.step_end(step.t_begin(), t1, step.state_end())) return false;
      if (++i % every == 0 && mon.samples_left()) return mon.grid_sample(t1, step.state_end());
      return true;
    }
  });
}

// One run with the system Sys of the chosen vertical model, from the lateral initial
// state (the track model starts at its static equilibrium, docs/model.md §17).
template <class Sys>
void simulate_with(const Model& model, const RunSpec& s, const SampleSink& sink, const StateSink& state_sink,
                   const ProgressFn& progress, RunSummary& r) {
  using Vec = typename Sys::state_type;
  SimulationMonitor<Vec> mon(model, s, sink, state_sink, progress, r);
  Vec x = SimulationMonitor<Vec>::initial_state(s);
  mon.finish(run<Sys>(model, s, mon, x));
}

RunSummary simulate_to(const Model& model, const RunSpec& s, const SampleSink& sink, const StateSink& state_sink,
                       const ProgressFn& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunSummary r;
  if (model.p.vertical.model == VerticalModel::Track)
    simulate_with<TrackWheelsetSystem>(model, s, sink, state_sink, progress, r);
  else simulate_with<WheelsetSystem>(model, s, sink, state_sink, progress, r);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace

RunSummary simulate(const RunSpec& s, const SampleSink& sink, const ProgressFn& progress) {
  return simulate_to(make_model(s.parameters, s.speed), s, sink, {}, progress);
}

RunSummary simulate_states(const RunSpec& s, const SampleOutputs& outputs, const StateSink& sink,
                           const ProgressFn& progress) {
  // an empty state sink would make the run evaluate the outputs: hand them to nobody instead
  static const StateSink nobody = [](double, std::span<const double>) {};
  return simulate_to(outputs.model(), s, {}, sink ? sink : nobody, progress);
}

RunSummary simulate_states(const RunSpec& s, const StateSink& sink, const ProgressFn& progress) {
  return simulate_states(s, SampleOutputs(s), sink, progress);
}

SampleOutputs::SampleOutputs(const RunSpec& run)
    : model_(make_model(run.parameters, run.speed)) {}

std::size_t SampleOutputs::state_size() const noexcept {
  const bool track_model = model_.p.vertical.model == VerticalModel::Track;
  return std::size_t(track_model ? track_state_size : wheelset::state_size);
}

bool SampleOutputs::evaluate(double t, std::span<const double> state, State& lateral, Outputs& o) const noexcept {
  // the monitor's evaluation (Monitor::outputs), so the bits of simulate's rows
  if (model_.p.vertical.model == VerticalModel::Track) {
    const TrackState x = Eigen::Map<const TrackState>(state.data());
    o = evaluate_track_outputs(model_, x, t);
    lateral = lateral_state(x);
  } else {
    lateral = Eigen::Map<const State>(state.data());
    o = evaluate_outputs(model_, lateral, t);
  }
  return all_outputs_finite(o);
}

}  // namespace wheelset
