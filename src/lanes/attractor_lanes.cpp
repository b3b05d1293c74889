#include "wheelset/lanes/attractor_lanes.hpp"

#include <algorithm>
#include <optional>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/track/system.hpp"

#include "lane_loop.hpp"

namespace wheelset::lanes {

bool lanes_apply(const Model& m, const IntegratorSettings& s) {
  if (!(s.method == Method::DormandPrince && s.adaptive && s.locate_events && m.round_wheels && !m.contact.spin))
    return false;
  // on the profiles' table: Vermeulen-Johnson's law (model/table_forces.hpp); every other
  // contact model and law runs on the scalar path
  if (m.p.contact_table ? !table_forces_are_generic(m) : m.contact.general) return false;
  // the track model's lanes pay only on vectors of track_lanes_min_width doubles or more;
  // either vertical model runs on the ideal or an irregular track, on the cone or the table
  return m.p.vertical.model != VerticalModel::Track || vector_lanes() >= track_lanes_min_width;
}

bool lanes_apply(const Model& m, const AttractorOptions& o) { return lanes_apply(m, o.flow); }

namespace {

// One run in a lane: run_attractor_on_vertical_model's integration as a resumable
// AdaptiveRun, on the system Sys of the run's vertical model (WheelsetSystem, or
// TrackWheelsetSystem starting from the track's static equilibrium, docs/model.md §17).
template <class Sys>
struct Lane : detail::LaneIntegration<Sys> {
  using Vec = typename Sys::state_type;
  Lane(const AttractorJob& j, const AttractorOptions& o, std::size_t job_index)
      : detail::LaneIntegration<Sys>(*j.model, start_state(j.x0), integrate::adaptive_options(o.flow)),
        job(job_index), x0(j.x0), observer(*j.model, o) {
    this->run.start(0.0, observer.t_end());
  }
  static Vec start_state(const State& start) {
    Vec v = Vec::Zero();
    v.template head<state_size>() = start;
    return v;
  }
  AttractorResult result() { return observer.finish(x0, this->x, this->run.statistics()); }
  std::size_t job;
  State x0;
  BasicAttractorObserver<Vec> observer;
};

}  // namespace

std::vector<AttractorResult> run_attractors_in_lanes(const std::vector<AttractorJob>& jobs, const AttractorOptions& o,
                                                     int slots) {
  std::vector<AttractorResult> out(jobs.size());
  detail::JobListQueue<AttractorJob, AttractorResult> queue(jobs, out);
  run_attractor_queue_in_lanes(queue, o, slots);
  return out;
}

void run_attractor_queue_in_lanes(AttractorRunQueue& queue, const AttractorOptions& o, int slots) {
  slots = std::clamp(slots, 1, lanes::max_lanes);
  std::optional<AttractorJob> first = queue.next();
  if (!first) return;
  const integrate::AdaptiveOptions adaptive = integrate::adaptive_options(o.flow);
  if (first->model->p.vertical.model == VerticalModel::Track)
    detail::run_queue_on<Lane<TrackWheelsetSystem>>(queue, *first, o, adaptive, slots);
  else
    detail::run_queue_on<Lane<WheelsetSystem>>(queue, *first, o, adaptive, slots);
}

}  // namespace wheelset::lanes
