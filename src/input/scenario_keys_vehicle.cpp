// The rows of the scenario schema for the bogie and the car (docs/model.md §29): [model]
// vehicle, [bogie], [car], and the GPE of wheelsets 2, 3, 4 as sections [wheelset2],
// [wheelset3], [wheelset4] (wheelset 1 is [parameters]' GPE). The schema maps a section
// and a key to one value, so an array of tables ([[wheelset]]) would need a reader of its
// own in every front end (TOML, Python dicts, summary.json's input); numbered sections are
// ordinary rows and reach all of them.
#include <string>

#include "scenario_keys.hpp"

namespace wheelset::input {

namespace {

bool is_vehicle(const Scenario& s) { return s.parameters.vehicle.vehicle != Vehicle::wheelset; }
bool is_car(const Scenario& s) { return s.parameters.vehicle.vehicle == Vehicle::car; }

struct GpeKey {
  const char* name;
  const char* quantity;
  bool non_negative;
  double WheelsetGpe::*field;
  const char* meaning;
};
constexpr GpeKey gpe_keys[] = {
    {"e_L", "length", true, &WheelsetGpe::e_L, "gravity point eccentricity of this wheelset's left wheel"},
    {"e_R", "length", true, &WheelsetGpe::e_R, "gravity point eccentricity of this wheelset's right wheel"},
    {"beta", "angle", false, &WheelsetGpe::beta, "phase of its right eccentric mass relative to the left"},
    {"sigma_L", "angle", false, &WheelsetGpe::sigma_L,
     "wheel-fixed angle of its left eccentric mass (its mounting angle)"},
};

}  // namespace

std::vector<ScenarioKey> vehicle_keys() {
  std::vector<ScenarioKey> keys;
  ScenarioKey vehicle = choice_key(
      "model", "vehicle", {"wheelset", "bogie", "car"},
      "`wheelset`: one wheelset on a fixed frame; `bogie`: two wheelsets in a bogie frame; `car`: a body on two "
      "bogies (docs/model.md §29)",
      [](Scenario& s, const std::string& v) { return parse_vehicle(v, s.parameters.vehicle.vehicle); },
      [](const Scenario& s) { return std::string(to_string(s.parameters.vehicle.vehicle)); });
  // the single wheelset's files stay as they were: written for a vehicle only
  vehicle.written = is_vehicle;
  keys.push_back(std::move(vehicle));
  for (const VehicleKeyInfo& info : vehicle_key_table()) {
    const auto bogie_field = info.bogie_field;
    const auto car_field = info.car_field;
    const Rule rule = info.may_be_zero ? non_negative() : positive();
    ScenarioKey k = bogie_field != nullptr
                        ? quantity_key("bogie", std::string(info.name), std::string(info.dimension), rule,
                                       std::string(info.meaning),
                                       [bogie_field](auto& s) -> auto& { return s.parameters.vehicle.bogie.*bogie_field; })
                        : quantity_key("car", std::string(info.name), std::string(info.dimension), rule,
                                       std::string(info.meaning),
                                       [car_field](auto& s) -> auto& { return s.parameters.vehicle.car.*car_field; });
    k.written = bogie_field != nullptr ? is_vehicle : is_car;
    keys.push_back(std::move(k));
  }
  for (int i = 1; i < 4; ++i) {
    const std::string section = "wheelset" + std::to_string(i + 1);
    for (const GpeKey& g : gpe_keys) {
      const auto field = g.field;
      ScenarioKey k = quantity_key(section, g.name, g.quantity, g.non_negative ? non_negative() : finite(), g.meaning,
                                   [i, field](auto& s) -> auto& {
                                     return s.parameters.vehicle.other_wheelsets[std::size_t(i - 1)].*field;
                                   });
      k.written = [i](const Scenario& s) { return wheelset_count(s.parameters.vehicle.vehicle) > i; };
      keys.push_back(std::move(k));
    }
  }
  return keys;
}

void finish_vehicle(const Scenario& s) {
  const Vehicle v = s.parameters.vehicle.vehicle;
  const int n = wheelset_count(v);
  auto fail = [&s](const std::string& key, const std::string& why) {
    throw ScenarioError(s.source + ": " + key + ": " + why);
  };
  const std::string what = v == Vehicle::wheelset ? "the single wheelset" : std::string("the ") + std::string(to_string(v));
  for (const std::string& key : s.keys_set) {
    const std::string section = key.substr(0, key.find('.'));
    if (section.rfind("wheelset", 0) == 0 && section.size() == 9) {
      const int index = section[8] - '0';  // wheelsetK: 2, 3 or 4
      if (index > n)
        fail(key, what + " has " + std::to_string(n) + (n == 1 ? " wheelset" : " wheelsets") +
                      " (model.vehicle = \"" + std::string(to_string(v)) + "\")");
    }
    if (section == "bogie" && v == Vehicle::wheelset) fail(key, "needs model.vehicle = \"bogie\" or \"car\"");
    if (section == "car" && v != Vehicle::car) fail(key, "needs model.vehicle = \"car\"");
  }
  // a bogie or a car takes vertical = "track" too (docs/model.md §29.16); the commands that
  // run the rigid model only say so themselves
}

}  // namespace wheelset::input
