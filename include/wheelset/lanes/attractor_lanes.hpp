#pragma once
// Many run_attractor runs at once: the trial steps of up to lanes::max_lanes runs advance
// together in SIMD lanes (lanes/lane_step.hpp), while each run keeps its own time, step
// size, accept/reject, flange events (located on its own dense output, scalar) and stop,
// and hands every accepted step to its own observer. A run that ends frees its
// lane for the next job of the queue. Each result equals run_attractor's bit for bit
// (docs/performance.md, "SIMD lanes").

#include <optional>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/lanes/run_queue.hpp"

namespace wheelset::lanes {

struct AttractorJob {
  const Model* model = nullptr;  // must outlive the run
  State x0 = State::Zero();
};

// The track model's runs take the lanes only on a target of at least this many doubles per
// vector (vector_lanes(), lanes/lane_step.hpp: AVX2 and AVX-512): on the 2-wide targets and
// Highway's scalar one its lanes run slower than the scalar path (docs/performance.md, "SIMD
// lanes"), while the rigid model's lanes gain on every target but the scalar one.
inline constexpr int track_lanes_min_width = 4;

// True if run_attractor_on_vertical_model(m, x0, o) can run in lanes: the paper's contact
// (Vermeulen-Johnson on the fixed patch, no spin) on round wheels, with adaptive
// Dormand-Prince and the flange events (and the track model's contact-loss events) located;
// the rigid vertical model or the track model (docs/model.md §17), on the ideal or an
// irregular track (§28.5), the track model on a target of track_lanes_min_width or more;
// or Vermeulen-Johnson on the profiles' contact table on the rigid model (§27.10).
// Every other configuration takes the scalar path.
bool lanes_apply(const Model& m, const AttractorOptions& o);
// The same for a run on m with the integrator settings s (o.flow above).
bool lanes_apply(const Model& m, const IntegratorSettings& s);

// results[i] = run_attractor_on_vertical_model(*jobs[i].model, jobs[i].x0, o) for jobs that
// lanes_apply to, all on one vertical model, in `slots` lanes (1 .. lanes::max_lanes) in flight.
std::vector<AttractorResult> run_attractors_in_lanes(const std::vector<AttractorJob>& jobs, const AttractorOptions& o,
                                                     int slots);

// The queue of attractor runs (lanes/run_queue.hpp), e.g. the tolerance's bisections.
using AttractorRunQueue = RunQueue<AttractorJob, AttractorResult>;

// Every run of the queue in `slots` lanes (1 .. lanes::max_lanes); returns once no lane
// runs and the queue has nothing ready. The runs of one queue are on one vertical model
// (the first run's; std::logic_error otherwise).
void run_attractor_queue_in_lanes(AttractorRunQueue& queue, const AttractorOptions& o, int slots);

}  // namespace wheelset::lanes
