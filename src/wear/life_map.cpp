#include "wheelset/wear/life_map.hpp"

#include <algorithm>

#include "wheelset/sweeps/vehicle_points.hpp"
#include "wheelset/wear/life_lanes.hpp"
#include "wheelset/wear/vehicle_wear.hpp"
#include "wheelset/wear/wear_end.hpp"

namespace wheelset::wear {

namespace {

// The end of a point's run (WearState or VehicleWearState): why and where it ended; the
// distance is where a reprofiling limit or the OOR guard was reached (within the step, §15).
template <class State>
void put_end(LifePoint& q, const State& st) {
  q.end = st.end;
  q.status = st.status;
  q.distance = is_reprofiling_limit(st.end) || st.end == WearEnd::GuardOor ? st.limit_distance : st.distance;
  q.wear_steps = st.step;
}

// A bogie's or a car's point (§29.15): the vehicle's wear loop to its first limit on any wheel.
LifePoint vehicle_life_point(const WearSpec& s, LifePoint q) {
  VehicleWearState st = initial_vehicle_wear_state(s);
  while (!vehicle_wear_finished(s, st)) vehicle_wear_step(s, st);
  put_end(q, st);
  for (std::size_t i = 0; i < st.radius.size(); ++i)
    q.oor_pp = std::max(q.oor_pp, limit_measure(WearEnd::LimitOor, st.initial_radius[i], st.radius[i]));
  q.limit_wheelset = st.limit_wheelset;
  return q;
}

LifePoint start_point(const WearSpec& s, double e_L, double e_R, double beta) {
  LifePoint q;
  q.speed = s.speed;
  q.gpe = std::max(e_L, e_R);
  q.beta = beta;
  q.done = true;
  return q;
}

}  // namespace

// The spec of one point: the map's GPE and phase, the limits on and no cycles (the distance
// to the first limit, not the whole life; §19).
WearSpec life_point_spec(const WearSpec& base, double e_L, double e_R, double beta) {
  WearSpec s = base;
  // on a vehicle every wheelset at the GPE and phase, each at its own sigma_L (§29.15)
  s.parameters = sweeps::with_gpe_on_every_wheelset(base.parameters, e_L, e_R, beta);
  s.wear.reprofile = false;
  s.wear.limits.enabled = true;
  return s;
}

LifePoint life_point_result(const WearSpec& s, double e_L, double e_R, double beta, const WearState& st) {
  LifePoint q = start_point(s, e_L, e_R, beta);
  put_end(q, st);
  q.oor_pp = limit_measure(WearEnd::LimitOor, st.initial_radius, st.radius);
  return q;
}

LifePoint life_point(const WearSpec& base, double gpe, double beta) { return life_point_of_wheels(base, gpe, gpe, beta); }

LifePoint life_point_of_wheels(const WearSpec& base, double e_L, double e_R, double beta) {
  const WearSpec s = life_point_spec(base, e_L, e_R, beta);
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset) return vehicle_life_point(s, start_point(s, e_L, e_R, beta));
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  return life_point_result(s, e_L, e_R, beta, st);
}

std::vector<LifePoint> life_map(const WearSpec& base, const LifeMapOptions& o, const sweeps::PointProgress& progress) {
  if (o.simd_lanes && life_lanes_apply(base)) return life_map_in_lanes(base, o, progress);
  const std::size_t nb = o.betas.size();
  std::vector<LifePoint> points(o.gpes.size() * nb);
  sweeps::run_point_pool(
      points.size(), o.threads, o.stop,
      [&](std::size_t i) {
        points[i] = life_point(base, o.gpes[i / nb], o.betas[i % nb]);
        return true;
      },
      progress);
  return points;
}

}  // namespace wheelset::wear
