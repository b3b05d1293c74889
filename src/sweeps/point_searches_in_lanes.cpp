#include "wheelset/sweeps/point_searches_in_lanes.hpp"

#include <deque>
#include <memory>
#include <type_traits>
#include <utility>

#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/vehicle_attractor_lanes.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::sweeps {

namespace {

// A point's runs on one wheelset (lanes/attractor_lanes.hpp) or on a bogie or a car
// (lanes/vehicle_attractor_lanes.hpp, docs/model.md §29.9, classified on the worst wheel of
// each run): the model of the point (chosen by the pointer type), the run's result a map
// point reads, the lanes' loop.
Model runs_model(const PointTrial& t, const Model*) { return make_model(t.p, t.speed); }
VehicleModel runs_model(const PointTrial& t, const VehicleModel*) { return make_vehicle_model(t.p, t.speed); }
const AttractorResult& worst(const AttractorResult& r) { return r; }
const AttractorResult& worst(const VehicleAttractorResult& r) { return r.worst; }
void run_in_lanes(lanes::AttractorRunQueue& q, const AttractorOptions& o) {
  lanes::run_attractor_queue_in_lanes(q, o, lanes::max_lanes);
}
void run_in_lanes(lanes::VehicleAttractorRunQueue& q, const AttractorOptions& o) {
  lanes::run_vehicle_attractor_queue_in_lanes(q, o, lanes::max_lanes);
}

// The lanes' queue of the searches' runs: at most one point per search in flight, its two
// runs queued one after the other (first in, first out, so run r of the lanes is runs_[r]).
template <class Job, class Result>
class SearchRuns final : public lanes::RunQueue<Job, Result> {
 public:
  using ModelType = std::remove_cvref_t<decltype(*Job{}.model)>;

  SearchRuns(std::size_t searches, const NextPointTrial& next, const MapOptions& o)
      : next_(next), o_(o), current_(searches) {
    for (std::size_t k = 0; k < searches; ++k) start(k, nullptr);
  }

  std::optional<Job> next() override {
    if (ready_.empty()) return std::nullopt;
    const Job job = ready_.front();
    ready_.pop_front();
    return job;
  }

  void finished(std::size_t run, Result result) override {
    const auto [k, from_rest] = runs_[run];
    Current& c = current_[k];
    (from_rest ? c.rest : c.hunt) = std::move(result);
    if (!c.rest || !c.hunt) return;
    const MapPoint q = map_point_from_runs(c.trial.p, c.trial.speed, worst(*c.rest), worst(*c.hunt));
    start(k, &q);
  }

 private:
  struct Current {
    PointTrial trial;
    std::unique_ptr<ModelType> model;  // the runs' model, kept while they run
    std::optional<Result> rest, hunt;
  };

  void start(std::size_t k, const MapPoint* last) {
    std::optional<PointTrial> trial = next_(k, last);
    Current& c = current_[k];
    c.rest.reset();
    c.hunt.reset();
    if (!trial) {
      c.model.reset();
      return;
    }
    c.trial = std::move(*trial);
    c.model = std::make_unique<ModelType>(runs_model(c.trial, static_cast<const ModelType*>(nullptr)));
    ready_.push_back({c.model.get(), rest_state()});
    runs_.push_back({k, true});
    ready_.push_back({c.model.get(), hunting_state(c.trial.p, o_.hunting_y0)});
    runs_.push_back({k, false});
  }

  const NextPointTrial& next_;
  const MapOptions& o_;
  std::vector<Current> current_;
  std::deque<Job> ready_;
  std::vector<std::pair<std::size_t, bool>> runs_;  // run -> (search, from rest)
};

template <class Job, class Result>
void run_searches(std::size_t searches, const NextPointTrial& next, const MapOptions& o) {
  SearchRuns<Job, Result> queue(searches, next, o);
  run_in_lanes(queue, o.attractor);
}

}  // namespace

void run_point_searches_in_lanes(std::size_t searches, const NextPointTrial& next, const MapOptions& o) {
  run_searches<lanes::AttractorJob, AttractorResult>(searches, next, o);
}

void run_vehicle_point_searches_in_lanes(std::size_t searches, const NextPointTrial& next, const MapOptions& o) {
  run_searches<lanes::VehicleAttractorJob, VehicleAttractorResult>(searches, next, o);
}

std::vector<MapPoint> assess_points_in_lanes(const std::vector<PointTrial>& points, const MapOptions& o) {
  std::vector<MapPoint> out(points.size());
  run_point_searches_in_lanes(points.size(), [&](std::size_t k, const MapPoint* last) -> std::optional<PointTrial> {
    if (last == nullptr) return points[k];
    out[k] = *last;
    return std::nullopt;
  }, o);
  return out;
}

bool sweep_uses_lanes(const Parameters& p, double speed, const MapOptions& o) {
  // a point on track realisations runs its own runs (sweeps/point_on_track_realisations.hpp)
  if (p.irregularity.active()) return false;
  // the lanes hold one wheelset on a fixed frame (a vehicle's points: sweeps/vehicle_points.hpp)
  return o.simd_lanes && p.vehicle.vehicle == Vehicle::wheelset && lanes::lanes_apply(make_model(p, speed), o.attractor);
}

}  // namespace wheelset::sweeps
