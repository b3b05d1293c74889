#pragma once
// The rows of a fleet table (docs/model.md §30) sorted into the scenarios they run on, for
// every front end of the fleet (the CLI's `wheelset fleet`, Python's wheelset.fleet): each
// scenario loaded once, each row either a wheelset of its scenario's group or rejected with a
// one-line reason naming its column, and the default speed grid of a table (§30.4).

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/config/scenario.hpp"
#include "wheelset/input/fleet_table.hpp"
#include "wheelset/results/fleet_csv.hpp"
#include "wheelset/sweeps/fleet.hpp"

namespace wheelset::study {

// The rows of one scenario: the scenario, its search settings and the rows' indices.
struct FleetGroup {
  Scenario scenario;
  sweeps::FleetOptions options;
  std::vector<std::size_t> rows;                 // indices into the table's rows
  std::vector<sweeps::FleetWheelset> wheelsets;  // one per entry of rows
};

// In the key of a profile class's group (docs/model.md §30.1), between the scenario's path
// and the bytes of its profile files.
inline constexpr std::string_view fleet_profile_class_marker = "\n#profile class#\n";
// In the key of a group of measured rolling radii (§30.1), between its base group's key and
// the radii r_L, r_R.
inline constexpr std::string_view fleet_radii_marker = "\n#measured radii#\n";

struct FleetAssignment {
  // by the scenario's path (the command's under its own key); a row with its own wheel_L /
  // wheel_R in the group of its profile class: the scenario's path, the marker, the files' bytes
  std::map<std::string, FleetGroup> groups;
  std::vector<std::string> order;            // the groups' keys, the command's scenario first
  std::vector<results::FleetResultRow> rows; // one per table row; verdicts still empty
};

// The search settings of a scenario's group (speeds, GPE range, point settings); throws
// std::invalid_argument on a bad setting.
using FleetOptionsOf = std::function<sweeps::FleetOptions(const Scenario&)>;

// Sorts the table's rows into the groups of their scenarios (the command's scenario `main`
// under `main_key` for rows without one; others loaded from their files once) and sets the
// reason of every row that cannot be run: a bad cell, a scenario that does not load, a
// profile file that does not read, a GPE beyond gpe_max, a speed outside the grid. A row with
// wheel_L / wheel_R runs in the group of its profile class (its scenario on those profiles,
// [model] geometry = "profiles"), one contact table per class. Rows without max_speed run at the grid's top.
FleetAssignment assign_fleet_rows(const input::FleetTable& table, const std::string& main_key, const Scenario& main,
                                  const FleetOptionsOf& options_of);

// The grid when none is given (docs/model.md §30.4): default_fleet_speed_points speeds
// evenly from the lowest to the highest max_speed of the table's readable rows (one speed
// when they are all equal). Throws std::invalid_argument when no row gives max_speed.
inline constexpr int default_fleet_speed_points = 7;
std::vector<double> default_fleet_speeds(const input::FleetTable& table);

}  // namespace wheelset::study
