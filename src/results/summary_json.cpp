#include "wheelset/results/summary_json.hpp"
#include "wheelset/config/scenario.hpp"

#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"

namespace wheelset::results {

namespace {
nlohmann::ordered_json num(double v) { return io::json_number(v); }
}  // namespace

std::string summary_json(const Scenario& s, const RunSummary& r) { return run_summary_document(s, r).dump(2) + "\n"; }

void safety_envelope_json(nlohmann::ordered_json& j, const SafetyEnvelope& e, const std::string& prefix) {
  j[prefix + "max_abs_y"] = num(e.max_abs_y);
  j[prefix + "flange_contact_fraction"] = num(e.flange_contact_fraction);
  j[prefix + "max_YQ"] = num(e.max_YQ);
  j[prefix + "max_SumY"] = num(e.max_SumY);
  j[prefix + "wheel_lift"] = e.wheel_lift;
  j[prefix + "wheel_lift_time"] = e.wheel_lift ? num(e.wheel_lift_time) : nlohmann::ordered_json(nullptr);
}

void vertical_envelope_json(nlohmann::ordered_json& j, const SafetyEnvelope& e, const std::string& prefix) {
  j[prefix + "max_unloading"] = num(e.max_unloading);
  j[prefix + "contact_loss_time"] = num(e.contact_loss_time);
  j[prefix + "max_wheel_load"] = num(e.max_wheel_load);
}

nlohmann::ordered_json run_summary_document(const Scenario& s, const RunSummary& r) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  j["status"] = to_string(r.status);
  j["status_time"] = num(r.status_time);
  const SafetyEnvelope& e = r.envelope;
  safety_envelope_json(j, e);
  if (s.parameters.vertical.model == VerticalModel::Track) vertical_envelope_json(j, e);  // docs/model.md §17
  j["derailed"] = r.derailed;
  j["t_end"] = num(r.t_end);
  j["steps"] = r.steps;
  j["rejected_steps"] = r.rejected_steps;
  j["flange_events"] = r.flange_events;
  j["rhs_evaluations"] = r.rhs_evaluations;
  j["samples"] = r.samples;
  j["wall_time_s"] = r.wall_time_s;
  j["final_state"] = state_json(r.final_state);
  j["input"] = scenario_json(s, run_sections());
  j["units"] = "SI (m, s, kg, N, rad)";
  return j;
}

}  // namespace wheelset::results

namespace wheelset::results {

namespace {

RunStatus run_status(const std::string& text) {
  if (const std::optional<RunStatus> s = parse<RunStatus>(text)) return *s;
  throw std::runtime_error("unknown status '" + text + "'");
}

double number(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  return v.get<double>();
}

void read_scenario(const nlohmann::json& j, Scenario& s) {
  Scenario start;
  start.source = j.at("scenario").at("source").get<std::string>();
  start.name = j.at("scenario").at("name").get<std::string>();
  start.description = j.at("scenario").at("description").get<std::string>();
  s = scenario_from_json(j.at("input"), std::move(start));
}

void read_results(const nlohmann::json& j, RunSummary& r) {
  r.status = run_status(j.at("status").get<std::string>());
  r.status_time = number(j, "status_time");
  r.envelope.max_abs_y = number(j, "max_abs_y");
  r.envelope.flange_contact_fraction = number(j, "flange_contact_fraction");
  r.envelope.max_YQ = number(j, "max_YQ");
  r.envelope.max_SumY = number(j, "max_SumY");
  r.envelope.wheel_lift = j.at("wheel_lift").get<bool>();
  r.envelope.wheel_lift_time = r.envelope.wheel_lift ? number(j, "wheel_lift_time") : -1.0;
  if (j.contains("max_unloading")) {
    r.envelope.max_unloading = number(j, "max_unloading");
    r.envelope.contact_loss_time = number(j, "contact_loss_time");
    r.envelope.max_wheel_load = number(j, "max_wheel_load");
  }
  r.derailed = j.at("derailed").get<bool>();
  r.t_end = number(j, "t_end");
  r.steps = j.at("steps").get<long>();
  r.rejected_steps = j.at("rejected_steps").get<long>();
  r.flange_events = j.at("flange_events").get<long>();
  r.rhs_evaluations = j.at("rhs_evaluations").get<long>();
  r.samples = j.at("samples").get<long>();
  r.wall_time_s = number(j, "wall_time_s");
  r.final_state = state_from_json(j.at("final_state"));
}

}  // namespace

RunSummaryFile read_summary_json(const std::string& path) {
  const nlohmann::json j = io::read_json_file(path);
  RunSummaryFile f;
  try {
    read_scenario(j, f.scenario);
    read_results(j, f.summary);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a run summary: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return f;
}

}  // namespace wheelset::results
