#pragma once
// Points of the stability map's kind (assess_point: a run from rest and one from the hunting
// state, sweeps/stability_map.hpp) of many independent searches in SIMD lanes
// (lanes/attractor_lanes.hpp). A search is a sequence of points, each chosen from the
// last: the tolerance's bisection in e for one phase (docs/model.md §16.1), or a single
// point (a Monte Carlo sample, docs/model.md §16.2). The searches advance side by side: when
// both runs of a search's point have ended, its next point's two runs join the lanes' queue.
// Every point's MapPoint equals assess_point's bit for bit (docs/performance.md, "Sweeps").

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "wheelset/sweeps/stability_map.hpp"

namespace wheelset::sweeps {

// One point: the parameters (with their e_L, e_R, beta) at a speed [m/s].
struct PointTrial {
  Parameters p;
  double speed = 0.0;
};

// The next point of search k: first called with last = nullptr, then with the MapPoint of
// the point it gave before (MapClass::not_computed: the run was stopped); std::nullopt ends the search.
// Called from the calling thread only.
using NextPointTrial = std::function<std::optional<PointTrial>(std::size_t search, const MapPoint* last)>;

// Searches 0 .. searches-1 to their ends, with up to lanes::max_lanes runs in flight.
void run_point_searches_in_lanes(std::size_t searches, const NextPointTrial& next, const MapOptions& o);
// The same for the points of a bogie or a car (sweeps/vehicle_points.hpp, docs/model.md
// §29.9) in the vehicle's lanes (lanes/vehicle_attractor_lanes.hpp), every point's MapPoint
// assess_vehicle_point's bit for bit: for points vehicle_points_use_lanes takes, all bogies
// or all cars.
void run_vehicle_point_searches_in_lanes(std::size_t searches, const NextPointTrial& next, const MapOptions& o);

// assess_point(points[i].p, points[i].speed, o) for every point, in lanes.
std::vector<MapPoint> assess_points_in_lanes(const std::vector<PointTrial>& points, const MapOptions& o);

// True if the points of a sweep with the model of p at `speed` run in lanes: o.simd_lanes
// and lanes_apply (the point's eccentricities and speed do not change the answer).
bool sweep_uses_lanes(const Parameters& p, double speed, const MapOptions& o);

}  // namespace wheelset::sweeps
