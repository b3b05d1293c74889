#pragma once
// The "parameters" object of every summary.json: each model parameter by name, in SI
// units (docs/model.md §2), n_seg as an integer; and its reading back.

#include <nlohmann/json.hpp>

#include "wheelset/model/parameters.hpp"

namespace wheelset::io {

nlohmann::ordered_json parameters_json(const Parameters& p);

// Sets every parameter that j names (a number); the others keep their value in p.
// Throws std::runtime_error naming a parameter whose value is not a number.
Parameters parameters_from_json(const nlohmann::json& j, Parameters p = {});

}  // namespace wheelset::io
