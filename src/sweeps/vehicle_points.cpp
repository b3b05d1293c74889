// The sweeps' points on a bogie or a car (docs/model.md §29.9).
#include "wheelset/sweeps/vehicle_points.hpp"

#include <cstddef>
#include <optional>

#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/lanes/vehicle_attractor_lanes.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"

namespace wheelset::sweeps {

WheelsetGpe wheelset_gpe(const Parameters& p, int i) {
  if (i == 0) return {p.e_L, p.e_R, p.beta, p.sigma_L};
  return p.vehicle.other_wheelsets[std::size_t(i - 1)];
}

Parameters with_wheelset_gpe(const Parameters& p0, int i, const WheelsetGpe& g) {
  Parameters p = p0;
  if (i == 0) {
    p.e_L = g.e_L;
    p.e_R = g.e_R;
    p.beta = g.beta;
    p.sigma_L = g.sigma_L;
  } else {
    p.vehicle.other_wheelsets[std::size_t(i - 1)] = g;
  }
  return p;
}

Parameters with_gpe_on_every_wheelset(const Parameters& p0, double e_L, double e_R, double beta) {
  Parameters p = p0;
  for (int i = 0; i < wheelset_count(p0.vehicle.vehicle); ++i) {
    WheelsetGpe g = wheelset_gpe(p0, i);
    g.e_L = e_L;
    g.e_R = e_R;
    g.beta = beta;
    p = with_wheelset_gpe(p, i, g);
  }
  return p;
}

MapPoint assess_vehicle_point(const Parameters& p, double speed, const MapOptions& o) {
  const VehicleModel vm = make_vehicle_model(p, speed);
  const VehicleAttractorResult rest = run_vehicle_attractor(vm, rest_state(), o.attractor);
  const VehicleAttractorResult hunt = run_vehicle_attractor(vm, hunting_state(p, o.hunting_y0), o.attractor);
  return map_point_from_runs(p, speed, rest.worst, hunt.worst);
}

bool vehicle_points_use_lanes(const Parameters& p, double speed, const MapOptions& o) {
  return o.simd_lanes && is_vehicle(p) && !p.irregularity.active() &&
         lanes::vehicle_lanes_apply(make_vehicle_model(p, speed), o.attractor);
}

std::vector<MapPoint> assess_vehicle_points_in_lanes(const std::vector<Parameters>& params,
                                                     const std::vector<double>& speeds, const MapOptions& o) {
  std::vector<MapPoint> out(params.size());
  run_vehicle_point_searches_in_lanes(params.size(), [&](std::size_t k, const MapPoint* last) -> std::optional<PointTrial> {
    if (last == nullptr) return PointTrial{params[k], speeds[k]};
    out[k] = *last;
    return std::nullopt;
  }, o);
  return out;
}

}  // namespace wheelset::sweeps
