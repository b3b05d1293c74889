#pragma once
// The resolved input every summary.json carries, and its reading back: "input", in the
// layout of the scenario file ({section: {key: value}}, docs/scenario.md), written and read
// through the scenario schema (input/scenario_schema.hpp), numbers in SI units. A run's
// summary holds run_sections(), a wear run's wear_run_sections(), a summary of a sweep or
// an analysis the sections of the model (parameters_json()). A state is an object of its components by name (non-finite as
// null, read back as NaN).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/input/scenario_schema.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/model/state.hpp"

namespace wheelset::results {

// The sections a Parameters object holds: [parameters], [contact], [model], [vertical].
const std::vector<std::string>& model_sections();
// The sections of a run: every one but [scenario] (kept under "scenario") and [wear];
// those of a wear run: every one but [scenario].
const std::vector<std::string>& run_sections();
const std::vector<std::string>& wear_run_sections();

// Every key scenario_values() gives for s in `sections`: {section: {key: value}}.
nlohmann::ordered_json scenario_json(const Scenario& s, const std::vector<std::string>& sections);

// `start` with the keys of an "input" object set (numbers as SI), rules checked, files
// not read (their paths kept). Throws std::runtime_error naming the key.
Scenario scenario_from_json(const nlohmann::json& input, Scenario start);

// scenario_json() of a Scenario holding p, in the model's sections.
nlohmann::ordered_json parameters_json(const Parameters& p);
// The Parameters of an object parameters_json() wrote.
Parameters parameters_from_json(const nlohmann::json& input);

nlohmann::ordered_json state_json(const State& x);
State state_from_json(const nlohmann::json& j);

}  // namespace wheelset::results
