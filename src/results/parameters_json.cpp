#include "wheelset/results/parameters_json.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "wheelset/results/json_file.hpp"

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

nlohmann::ordered_json state_json(const State& x) {
  nlohmann::ordered_json j;
  for (int i = 0; i < state_size; ++i) j[std::string(state_names[i])] = json_number(x[i]);
  return j;
}

State state_from_json(const nlohmann::json& j) {
  State x;
  for (int i = 0; i < state_size; ++i) {
    const nlohmann::json& v = j.at(std::string(state_names[i]));
    x[i] = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  }
  return x;
}

nlohmann::ordered_json integrator_json(const IntegratorSettings& in) {
  return {{"method", to_string(in.method)}, {"dt", in.dt},       {"rtol", in.rtol},
          {"atol", in.atol},                {"max_step", in.max_step}, {"adaptive", in.adaptive},
          {"locate_events", in.locate_events}};
}

IntegratorSettings integrator_from_json(const nlohmann::json& j) {
  IntegratorSettings in;
  if (!parse_method(j.at("method").get<std::string>(), in.method)) throw std::runtime_error("unknown integrator method");
  in.dt = number_or_nan(j, "dt");
  in.rtol = number_or_nan(j, "rtol");
  in.atol = number_or_nan(j, "atol");
  in.max_step = number_or_nan(j, "max_step");
  in.adaptive = j.at("adaptive").get<bool>();
  in.locate_events = j.at("locate_events").get<bool>();
  return in;
}

}  // namespace wheelset::io
