#pragma once
// The class of a stability-map point (docs/model.md §10) and the criterion that makes a
// point, a GPE limit or a tolerance search stop at an eccentricity, with the names that
// map.csv, tolerance.csv, the Monte Carlo samples and the summaries write.

#include <span>

#include "wheelset/model/enum_names.hpp"

namespace wheelset::sweeps {

enum class MapClass {
  not_computed,   // the map was stopped before the point finished (written as an empty cell)
  stable,         // from rest: decaying / forced periodic response without flange contact
  forced_flange,  // from rest: forced response with flange contact
  bistable,       // from rest a forced response, from the hunting state hunting
  hunting,        // hunting from rest
  derailed,       // the motion from rest left the track (|y| > derail_limit) or blew up
};

inline constexpr EnumName<MapClass> map_class_names[] = {
    {MapClass::not_computed, ""},           {MapClass::stable, "stable"},   {MapClass::forced_flange, "forced_flange"},
    {MapClass::bistable, "bistable"},       {MapClass::hunting, "hunting"}, {MapClass::derailed, "derailed"}};
constexpr std::span<const EnumName<MapClass>> enum_names(MapClass) noexcept { return map_class_names; }

enum class LimitingCriterion {
  none,                       // admissible
  forced_flange,              // the point's class, when it is not stable
  bistable,
  hunting,
  derailed,
  yq,                         // Y/Q above its limit
  sum_y,                      // SumY above its limit
  lift,                       // a wheel lifted
  unloading,                  // wheel unloading above its limit (track vertical model)
  flange_from_hunting_state,  // flange contact in the run from the hunting state
  grid_end,                   // a GPE limit: every GPE of the grid is admissible
  search_end,                 // a tolerance search: admissible up to the largest GPE searched
};

inline constexpr EnumName<LimitingCriterion> limiting_criterion_names[] = {
    {LimitingCriterion::none, ""},
    {LimitingCriterion::forced_flange, "forced_flange"},
    {LimitingCriterion::bistable, "bistable"},
    {LimitingCriterion::hunting, "hunting"},
    {LimitingCriterion::derailed, "derailed"},
    {LimitingCriterion::yq, "YQ"},
    {LimitingCriterion::sum_y, "SumY"},
    {LimitingCriterion::lift, "lift"},
    {LimitingCriterion::unloading, "unloading"},
    {LimitingCriterion::flange_from_hunting_state, "flange_from_hunting_state"},
    {LimitingCriterion::grid_end, "grid_end"},
    {LimitingCriterion::search_end, "search_end"}};
constexpr std::span<const EnumName<LimitingCriterion>> enum_names(LimitingCriterion) noexcept {
  return limiting_criterion_names;
}

// The criterion of a point of class c that is not stable (c != stable, not_computed).
constexpr LimitingCriterion criterion_of_class(MapClass c) noexcept {
  switch (c) {
    case MapClass::forced_flange: return LimitingCriterion::forced_flange;
    case MapClass::bistable: return LimitingCriterion::bistable;
    case MapClass::hunting: return LimitingCriterion::hunting;
    case MapClass::derailed: return LimitingCriterion::derailed;
    case MapClass::not_computed:
    case MapClass::stable: break;
  }
  return LimitingCriterion::none;
}

}  // namespace wheelset::sweeps
