#include "wheelset/results/parameters_json.hpp"

#include <stdexcept>
#include <string>

namespace wheelset::io {

nlohmann::ordered_json parameters_json(const Parameters& p) {
  nlohmann::ordered_json j;
  for (const ParameterInfo& info : parameter_table()) {
    if (info.field == nullptr)
      j[std::string(info.name)] = p.n_seg;
    else
      j[std::string(info.name)] = p.*(info.field);
  }
  return j;
}

Parameters parameters_from_json(const nlohmann::json& j, Parameters p) {
  if (!j.is_object()) throw std::runtime_error("parameters: not a JSON object");
  for (const ParameterInfo& info : parameter_table()) {
    const std::string k(info.name);
    if (!j.contains(k)) continue;
    if (!j[k].is_number()) throw std::runtime_error("parameters: '" + k + "' is not a number");
    set_parameter(p, k, j[k].get<double>());
  }
  return p;
}

}  // namespace wheelset::io
