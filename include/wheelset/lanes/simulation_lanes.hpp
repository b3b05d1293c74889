#pragma once
// Many `simulate` runs at once (analysis/simulation.hpp), as lanes/attractor_lanes.hpp does
// for run_attractor: the trial steps of up to lanes::max_lanes runs advance together in SIMD
// lanes, while each run keeps its own time, step size, events, safety monitor and samples
// (analysis/simulation_monitor.hpp). Each run's samples and summary equal simulate's bit for
// bit, except the summary's wall_time_s, which is not measured here (0).

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/lanes/run_queue.hpp"

namespace wheelset::lanes {

struct SimulationJob {
  const Model* model = nullptr;   // make_model(spec->parameters, spec->speed); must outlive the run
  const RunSpec* spec = nullptr;  // must outlive the run
  SampleSink sink;                // the run's samples (may be empty), as simulate's
  ProgressFn progress;            // as simulate's (may be empty)
};
using SimulationRunQueue = RunQueue<SimulationJob, RunSummary>;

// True if simulate(s, ...) on m can run in lanes: a model lanes_apply takes
// (lanes/attractor_lanes.hpp) with the run's integrator.
bool simulation_lanes_apply(const Model& m, const RunSpec& s);

// Every run of the queue in `slots` lanes (1 .. lanes::max_lanes); returns once no lane runs
// and the queue has nothing ready. The runs of one queue share one vertical model and the
// first run's integrator settings (std::logic_error otherwise).
void run_simulation_queue_in_lanes(SimulationRunQueue& queue, int slots);

}  // namespace wheelset::lanes
