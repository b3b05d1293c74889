#pragma once
// The points of the sweeps (map, tolerance, Monte Carlo) on a bogie or a car (docs/model.md
// §29.9): each point is the vehicle's two attractor runs (analysis/vehicle_attractor.hpp),
// from every wheelset at rest and from every wheelset at the hunting state, with the frames
// and the body at rest, classified as a single wheelset's point (sweeps/stability_map.hpp)
// on the worst wheel: hunting or derailed if any wheelset is, each safety flag if any wheel
// raises it, flange contact if any wheelset touches its flange.

#include <vector>

#include "wheelset/model/vehicle/parameters.hpp"
#include "wheelset/sweeps/stability_map.hpp"

namespace wheelset::sweeps {

// True for a bogie or a car.
inline bool is_vehicle(const Parameters& p) noexcept { return p.vehicle.vehicle != Vehicle::wheelset; }

// p with the GPE e_L, e_R [m] at the phase beta [rad] on every wheelset of its vehicle
// (wheelset 1: p's own e_L, e_R, beta; the others: p.vehicle.other_wheelsets); each wheelset
// keeps its mounting angle sigma_L. The map's point on a vehicle (docs/model.md §29.9).
Parameters with_gpe_on_every_wheelset(const Parameters& p, double e_L, double e_R, double beta);

// The GPE of wheelset i (0-based) of p's vehicle: e_L, e_R [m], beta, sigma_L [rad].
WheelsetGpe wheelset_gpe(const Parameters& p, int i);
// p with wheelset i's GPE set to g.
Parameters with_wheelset_gpe(const Parameters& p, int i, const WheelsetGpe& g);

// One point of a vehicle with the GPE every wheelset of p carries, classified as
// assess_point classifies a single wheelset's (MapPoint::gpe: wheelset 1's max(e_L, e_R)).
MapPoint assess_vehicle_point(const Parameters& p, double speed, const MapOptions& o);

// True if the vehicle's points like (p, speed) run in SIMD lanes (o.simd_lanes, the ideal
// track, lanes::vehicle_lanes_apply: the rigid vertical model on the cone or on a contact
// table under Vermeulen-Johnson's law; the track model and irregular tracks stay scalar).
bool vehicle_points_use_lanes(const Parameters& p, double speed, const MapOptions& o);
// assess_vehicle_point(params[k], speeds[k], o) for every k, bit for bit, the points' runs
// in lanes: for points vehicle_points_use_lanes takes, all bogies or all cars.
std::vector<MapPoint> assess_vehicle_points_in_lanes(const std::vector<Parameters>& params,
                                                     const std::vector<double>& speeds, const MapOptions& o);

}  // namespace wheelset::sweeps
