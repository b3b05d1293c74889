#include "wheelset/study/fleet_rows.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/geometry/profile_file.hpp"
#include "wheelset/input/scenario_contact_table.hpp"
#include "wheelset/io/text_file.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::study {

namespace {

// The group of a row's scenario, created on first use; throws if that scenario is bad.
FleetGroup& group_of_row(const input::FleetRow& row, const std::string& main_key, const FleetOptionsOf& options_of,
                         FleetAssignment& a) {
  const std::string key = row.scenario.empty() ? main_key : row.scenario;
  auto it = a.groups.find(key);
  if (it == a.groups.end()) {
    FleetGroup g;
    g.scenario = input::load_scenario(key);
    g.options = options_of(g.scenario);
    it = a.groups.emplace(key, std::move(g)).first;
    a.order.push_back(key);
  }
  return it->second;
}

// The group of a row with its own wheel profiles (docs/model.md §30.1): its scenario's group
// with [geometry] wheel_L / wheel_R the row's files and [model] geometry = "profiles", one
// per profile class (the scenario and the profile files' bytes, so two paths to the same
// file, or two copies of it, share one contact table and one surface). Returns the reason
// the row cannot run on it ("" if it can), naming the column.
std::string profile_group_of_row(const input::FleetRow& row, const std::string& main_key, FleetGroup& base,
                                 FleetAssignment& a, FleetGroup*& out, std::string& out_key) {
  std::string key = (row.scenario.empty() ? main_key : row.scenario) + std::string(fleet_profile_class_marker);
  for (const auto& [file, column] : {std::pair{&row.wheel_L, "wheel_L"}, std::pair{&row.wheel_R, "wheel_R"}}) {
    if (file->empty()) {
      key += "scenario's\n";
      continue;
    }
    try {
      (void)geometry::load_profile(*file, geometry::ProfileKind::Wheel);
      const std::string bytes = io::read_text_file(*file);
      key += std::to_string(bytes.size()) + "\n" + bytes + "\n";
    } catch (const std::exception& e) {
      return std::string("column '") + column + "': " + e.what();
    }
  }
  auto it = a.groups.find(key);
  if (it == a.groups.end()) {
    FleetGroup g;
    g.scenario = base.scenario;
    GeometrySettings& geo = g.scenario.geometry;
    if (!row.wheel_L.empty()) geo.wheel_L = row.wheel_L, g.scenario.keys_set.insert("geometry.wheel_L");
    if (!row.wheel_R.empty()) geo.wheel_R = row.wheel_R, g.scenario.keys_set.insert("geometry.wheel_R");
    geo.in_equations = true;
    g.scenario.keys_set.insert("model.geometry");
    const std::string columns = row.wheel_L.empty() ? "column 'wheel_R'"
                                : row.wheel_R.empty() ? "column 'wheel_L'" : "columns 'wheel_L', 'wheel_R'";
    try {
      validate_relations(g.scenario);  // e.g. a table file or the track model, which profiles exclude
      g.scenario.parameters.contact_table = input::scenario_contact_table(g.scenario);
    } catch (const std::exception& e) {
      return columns + ": " + e.what();
    }
    g.options = base.options;
    it = a.groups.emplace(key, std::move(g)).first;
    a.order.push_back(key);
  }
  out = &it->second;
  out_key = key;
  return {};
}

// The group of a row with measured rolling radii (docs/model.md §30.1, §30.3): its group's
// scenario (the command's, its own or its profile class's) with r0 = (r_L + r_R) / 2 and
// [parameters] radius_difference = r_L - r_R (§1.1), one group per pair of radii as written
// (their shortest round-trip text, so bit for bit), each with its own surface; the group itself
// where the pair gives its scenario's own r0 and difference. Returns the reason the row
// cannot run on it ("" if it can), naming the columns.
std::string radius_group_of_row(const input::FleetRow& row, const std::string& base_key, FleetGroup& base,
                                FleetAssignment& a, FleetGroup*& out) {
  const double r0 = 0.5 * (*row.r_L + *row.r_R), difference = *row.r_L - *row.r_R;
  out = &base;
  if (r0 == base.scenario.parameters.r0 && difference == base.scenario.parameters.radius_difference) return {};
  const std::string key = base_key + std::string(fleet_radii_marker) + io::format_number(*row.r_L) + " " +
                          io::format_number(*row.r_R);
  auto it = a.groups.find(key);
  if (it == a.groups.end()) {
    FleetGroup g;
    g.scenario = base.scenario;
    g.scenario.parameters.r0 = r0;
    g.scenario.parameters.radius_difference = difference;
    g.scenario.keys_set.insert("parameters.r0");
    g.scenario.keys_set.insert("parameters.radius_difference");
    try {
      validate_relations(g.scenario);
      // the profiles' contact table is computed for wheels of nominal radius r0 (§27.1)
      if (g.scenario.geometry.in_equations) g.scenario.parameters.contact_table = input::scenario_contact_table(g.scenario);
    } catch (const std::exception& e) {
      return std::string("columns 'r_L', 'r_R': ") + e.what();
    }
    g.options = base.options;
    it = a.groups.emplace(key, std::move(g)).first;
    a.order.push_back(key);
  }
  out = &it->second;
  return {};
}

// The row as a wheelset of its group, or the reason it cannot be one.
std::string wheelset_of_row(const input::FleetRow& row, const FleetGroup& g, sweeps::FleetWheelset& w) {
  const std::vector<double>& speeds = g.options.tolerance.speeds;
  const double m_w = g.scenario.parameters.m_w;
  w.e_L = row.left.eccentricity(m_w);
  w.e_R = row.right.eccentricity(m_w);
  w.beta = row.beta;
  w.speed = row.max_speed.value_or(speeds.back());
  const double gpe_max = g.options.tolerance.gpe_max;
  for (const auto& [e, wheel] : {std::pair{w.e_L, "L"}, std::pair{w.e_R, "R"}})
    if (e > gpe_max)
      return std::string("column '") + ((wheel[0] == 'L' ? row.left : row.right).unbalance ? "unbalance_" : "e_") +
             wheel + "': e = " + io::format_number(e * 1e3) + " mm is beyond --gpe-max (" +
             io::format_number(gpe_max * 1e3) + " mm), where the search ends";
  if (w.speed < speeds.front() || w.speed > speeds.back())
    return "column 'max_speed': " + io::format_number(w.speed) + " m/s is outside the grid of --speeds (" +
           io::format_number(speeds.front()) + ".." + io::format_number(speeds.back()) + " m/s)";
  return {};
}

}  // namespace

FleetAssignment assign_fleet_rows(const input::FleetTable& table, const std::string& main_key, const Scenario& main,
                                  const FleetOptionsOf& options_of) {
  FleetAssignment a;
  a.groups.emplace(main_key, FleetGroup{main, options_of(main), {}, {}});
  a.order.push_back(main_key);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const input::FleetRow& row = table.rows[i];
    results::FleetResultRow r{row.cells, std::nullopt, 0.0, row.error, std::nullopt};
    FleetGroup* g = nullptr;
    std::string key = row.scenario.empty() ? main_key : row.scenario;
    if (r.reason.empty()) {
      try {
        g = &group_of_row(row, main_key, options_of, a);
      } catch (const std::exception& e) {
        r.reason = "column 'scenario': " + std::string(e.what());
      }
    }
    if (g != nullptr && (!row.wheel_L.empty() || !row.wheel_R.empty())) {
      FleetGroup* own = nullptr;
      r.reason = profile_group_of_row(row, main_key, *g, a, own, key);
      g = own;
    }
    if (g != nullptr && row.r_L) {
      FleetGroup* own = nullptr;
      r.reason = radius_group_of_row(row, key, *g, a, own);
      g = r.reason.empty() ? own : nullptr;
    }
    sweeps::FleetWheelset w;
    if (g != nullptr) r.reason = wheelset_of_row(row, *g, w);
    if (g != nullptr && r.reason.empty()) {
      g->rows.push_back(i);
      g->wheelsets.push_back(w);
      r.m_w = g->scenario.parameters.m_w;
    }
    a.rows.push_back(std::move(r));
  }
  return a;
}

std::vector<double> default_fleet_speeds(const input::FleetTable& table) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const input::FleetRow& row : table.rows) {
    if (!row.error.empty() || !row.max_speed) continue;
    lo = any ? std::min(lo, *row.max_speed) : *row.max_speed;
    hi = any ? std::max(hi, *row.max_speed) : *row.max_speed;
    any = true;
  }
  if (!any)
    throw std::invalid_argument(table.path + ": no row gives max_speed, so there is no default speed grid; give --speeds");
  if (!(hi > lo)) return {hi};
  std::vector<double> speeds(default_fleet_speed_points);
  for (int k = 0; k < default_fleet_speed_points; ++k)
    speeds[static_cast<std::size_t>(k)] = lo + (hi - lo) * k / (default_fleet_speed_points - 1);
  speeds.back() = hi;  // exactly the highest row's speed, so that row is on the grid
  return speeds;
}

}  // namespace wheelset::study
