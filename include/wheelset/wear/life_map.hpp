#pragma once
// The life map (docs/model.md §19, docs/wear.md "wheelset life"): the distance a wheelset
// runs until its first reprofiling limit (docs/model.md §15), over the GPE (e_L = e_R = e)
// and the phase beta between the eccentric masses, at one speed. Each point is one wear
// run of the scenario (without reprofiling cycles, without files) to its end; the points
// are independent and go through the sweeps' point pool (sweeps/point_pool.hpp), each
// writing only its own slot, so the map does not depend on the thread count. On a bogie or a
// car (docs/model.md §29.15) a point is the vehicle's wear run (wear/vehicle_wear.hpp) with
// every wheelset at the point's GPE and phase, each wheel on its own circumference, and its
// life is that of the first wheel to reach a limit.

#include <atomic>
#include <vector>

#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::wear {

struct LifePoint {
  double speed = 0.0; // [m/s]
  double gpe = 0.0;   // e_L = e_R [m]
  double beta = 0.0;  // phase between the GPEs [rad]
  bool done = false;  // computed (false: the map was stopped before this point)
  WearEnd end = WearEnd::Running;                 // why its wear run ended
  SimulationStatus status = SimulationStatus::Ok;
  // distance to the first reprofiling limit [m]; where the run ended otherwise (the
  // requested distance: the limit lies beyond it; the validity guard or a failure)
  double distance = 0.0;
  long wear_steps = 0;
  double oor_pp = 0.0;  // the largest OOR of the wheels at the end [m]
  int limit_wheelset = 0;  // a vehicle's wheelset (1-based) that reached the limit; 0: none, or one wheelset
};

struct LifeMapOptions {
  std::vector<double> gpes;   // [m]
  std::vector<double> betas;  // [rad]
  int threads = 1;
  const std::atomic<bool>* stop = nullptr;  // no new point is started once it is set
  // the points' wear steps in SIMD lanes where life_lanes_apply (wear/life_lanes.hpp): the
  // same points bit for bit (docs/performance.md)
  bool simd_lanes = true;
};

// Points in the order gpe-major (all betas of the first GPE, then the next).
std::vector<LifePoint> life_map(const WearSpec& base, const LifeMapOptions& o, const sweeps::PointProgress& progress = {});

// One point of the map: the wear run of base with e_L = e_R = gpe and the phase beta (on a
// vehicle: on every wheelset, each keeping its mounting angle sigma_L).
LifePoint life_point(const WearSpec& base, double gpe, double beta);

// The same wear run with the two wheels' own GPEs (a measured wheelset of a fleet,
// docs/model.md §30.5; on a vehicle every wheelset's); gpe of the result is max(e_L, e_R).
// life_point is this with e_L = e_R.
LifePoint life_point_of_wheels(const WearSpec& base, double e_L, double e_R, double beta);

// The wear run of a single wheelset's point (life_point_of_wheels's): its spec, and its
// result once the run st of that spec has finished.
WearSpec life_point_spec(const WearSpec& base, double e_L, double e_R, double beta);
LifePoint life_point_result(const WearSpec& s, double e_L, double e_R, double beta, const WearState& st);

}  // namespace wheelset::wear
