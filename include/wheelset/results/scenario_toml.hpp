#pragma once
// A scenario written back out from the schema (input/scenario_schema.hpp): as TOML text
// (docs/scenario.md) that the scenario reader reads back to the same values bit for bit,
// and as the key tables of docs/scenario.md.
//
// A wear run keeps the TOML copy in its checkpoint when its scenario was built in code, so
// that `wheelset wear --resume` reads it like a copied scenario file; a sweep's checkpoint
// identifies its scenario by it.

#include <string>
#include <string_view>
#include <vector>

#include "wheelset/input/scenario_schema.hpp"

namespace wheelset::results {

// Every key a writer writes for s (scenario_values()), as a toml++ table printed by
// toml++: sections and keys in toml++'s (alphabetical) order; a quantity as the string
// quantity_text() gives, so that it reads back exactly and keeps its unit in view. A
// measured profile is written as the CSV file it came from (read again relative to
// s.source); harmonics as text.
std::string scenario_toml(const Scenario& s, const std::vector<input::ScenarioKey>& keys = input::scenario_keys());

// A quantity as text that reads back to the same double: "<shortest> <SI unit>" ("0.0002 m";
// a dimensionless one without a unit). An SI unit has the factor 1, so the value reads back
// exactly.
std::string quantity_text(double value, std::string_view quantity);

// The key tables of docs/scenario.md, one per documented section: key, type and unit,
// default (that of a default Scenario, SI), rule, meaning. test_scenario_schema checks that
// the document holds exactly this text between its markers; `wheelset keys --markdown`
// prints it.
std::string scenario_keys_markdown(const std::vector<input::ScenarioKey>& keys = input::scenario_keys());

}  // namespace wheelset::results
