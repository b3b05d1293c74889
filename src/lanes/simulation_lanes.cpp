#include "wheelset/lanes/simulation_lanes.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "wheelset/analysis/simulation_monitor.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"

#include "lane_loop.hpp"

namespace wheelset::lanes {

bool simulation_lanes_apply(const Model& m, const RunSpec& s) { return lanes_apply(m, s.integrator); }

namespace {

// One run in a lane: simulate's integration (analysis/simulation.cpp) as a resumable
// AdaptiveRun on the system Sys of the run's vertical model, with its monitor. The lane owns
// what the monitor refers to: the job's sink and progress, and the summary it writes.
template <class Sys>
struct Lane : detail::LaneIntegration<Sys> {
  using Vec = typename Sys::state_type;
  Lane(const SimulationJob& j, const IntegratorSettings& settings, std::size_t job_index)
      : detail::LaneIntegration<Sys>(*j.model, SimulationMonitor<Vec>::initial_state(*j.spec),
                                     integrate::adaptive_options(settings)),
        job(job_index), sink(j.sink), progress(j.progress),
        observer(*j.model, *j.spec, sink, no_states, progress, summary) {
    if (!(j.spec->integrator == settings))
      throw std::logic_error("run_simulation_queue_in_lanes: runs of two integrator settings in one queue");
    observer.start(this->x);
    this->run.start(0.0, j.spec->duration);
  }
  RunSummary result() {
    observer.finish(this->run.statistics());
    return summary;
  }
  std::size_t job;
  SampleSink sink;
  ProgressFn progress;
  StateSink no_states;
  RunSummary summary;
  SimulationMonitor<Vec> observer;
};

}  // namespace

void run_simulation_queue_in_lanes(SimulationRunQueue& queue, int slots) {
  slots = std::clamp(slots, 1, lanes::max_lanes);
  std::optional<SimulationJob> first = queue.next();
  if (!first) return;
  const IntegratorSettings settings = first->spec->integrator;
  const integrate::AdaptiveOptions adaptive = integrate::adaptive_options(settings);
  if (first->model->p.vertical.model == VerticalModel::Track)
    detail::run_queue_on<Lane<TrackWheelsetSystem>>(queue, std::move(*first), settings, adaptive, slots);
  else
    detail::run_queue_on<Lane<WheelsetSystem>>(queue, std::move(*first), settings, adaptive, slots);
}

}  // namespace wheelset::lanes
