#pragma once
// The JSON result files (summary.json, analysis.json, study.json, ...): written pretty
// (two-space indent, one trailing line break) and atomically; read with one error style.
// JSON has no NaN or infinity: a non-finite number is written as null and read back as NaN.

#include <string>

#include <nlohmann/json.hpp>

namespace wheelset::io {

void write_json_file(const std::string& path, const nlohmann::ordered_json& j);

// Throws std::runtime_error("<path>: cannot open" / "<path>: not JSON: ...").
nlohmann::json read_json_file(const std::string& path);

// v, or null if v is not finite.
nlohmann::ordered_json json_number(double v);

// j[key] as a number: NaN if j has no such key, or it is null or not a number.
double number_or_nan(const nlohmann::json& j, const char* key);

}  // namespace wheelset::io
