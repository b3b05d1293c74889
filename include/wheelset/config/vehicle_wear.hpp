#pragma once
// The checks of a wear run on a bogie or a car (docs/model.md §29.14): those of one
// wheelset's (validate_for_wear, but for the vehicle) and the loop settings the vehicle does
// not hold (the Newton start, reprofiling). Throws ScenarioError.

#include "wheelset/config/scenario.hpp"

namespace wheelset {

void validate_for_vehicle_wear(const Scenario& s);

// The checks of `wheelset life` (docs/model.md §19, §29.15): validate_for_wear on one
// wheelset, validate_for_vehicle_wear on a bogie or a car but for wear.reprofile, which the
// life map ignores (its points run to the first limit). Throws ScenarioError.
void validate_for_life(const Scenario& s);

// The wear loop of the life map's points (docs/wear.md §5b, §8; docs/model.md §23): on a
// single wheelset whose source sets none of wear.n_rev, wear.newton_resettle and
// wear.resettle_revolutions, later wear steps take the Newton start and average one
// revolution (2 revolutions a step instead of the defaults' 10 + 5): the map's cost is its
// revolutions, and the distances to the limits move by a measured and tested fraction
// (docs/wear.md §8). With exact, or on a bogie or a car (no Newton start, §29.14), the
// scenario's settings stay. Returns whether it changed them.
bool use_life_wear_loop(Scenario& s, bool exact);

}  // namespace wheelset
