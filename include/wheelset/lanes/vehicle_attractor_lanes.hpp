#pragma once
// Many run_vehicle_attractor runs at once (docs/model.md §29.9): the trial steps of up to
// lanes::max_lanes bogie or car runs advance together in SIMD lanes
// (lanes/vehicle_lane_step.hpp), each run keeping its own time, step size, accept/reject,
// flange events, stop and observer (analysis/vehicle_attractor_observer.hpp). Each result
// equals run_vehicle_attractor's bit for bit.

#include <vector>

#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/lanes/run_queue.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace wheelset::lanes {

struct VehicleAttractorJob {
  const VehicleModel* model = nullptr;  // must outlive the run
  State x0 = State::Zero();             // every wheelset's lateral state; the frames and the body at rest
};

// True if run_vehicle_attractor(vm, x0, o) can run in lanes: every wheelset's model is one
// lanes_apply takes (lanes/attractor_lanes.hpp) on the rigid vertical model, on the ideal or
// an irregular track (§29.12), every wheelset on the cone or every one on a contact table
// (Vermeulen-Johnson's law, docs/model.md §29.17). The track model (§29.16) keeps the vehicle
// on the scalar path.
bool vehicle_lanes_apply(const VehicleModel& vm, const AttractorOptions& o);

// results[i] = run_vehicle_attractor(*jobs[i].model, jobs[i].x0, o) for jobs that
// vehicle_lanes_apply to, all bogies or all cars, in `slots` lanes (1 .. lanes::max_lanes).
std::vector<VehicleAttractorResult> run_vehicle_attractors_in_lanes(const std::vector<VehicleAttractorJob>& jobs,
                                                                    const AttractorOptions& o, int slots);

using VehicleAttractorRunQueue = RunQueue<VehicleAttractorJob, VehicleAttractorResult>;

// Every run of the queue in `slots` lanes; the runs of one queue are all bogies or all cars
// (the first run's; std::logic_error otherwise).
void run_vehicle_attractor_queue_in_lanes(VehicleAttractorRunQueue& queue, const AttractorOptions& o, int slots);

}  // namespace wheelset::lanes
