#include "wheelset/results/summary_json.hpp"
#include "wheelset/config/scenario.hpp"

#include <nlohmann/json.hpp>

#include "wheelset/results/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"

namespace wheelset::io {

namespace {
nlohmann::ordered_json num(double v) { return json_number(v); }
}  // namespace

std::string summary_json(const Scenario& s, const RunSummary& r) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  j["status"] = to_string(r.status);
  j["status_time"] = num(r.status_time);
  j["max_abs_y"] = num(r.max_abs_y);
  j["flange_contact_fraction"] = num(r.flange_contact_fraction);
  j["max_YQ"] = num(r.max_YQ);
  j["max_SumY"] = num(r.max_SumY);
  j["wheel_lift"] = r.wheel_lift;
  j["wheel_lift_time"] = r.wheel_lift ? num(r.wheel_lift_time) : nlohmann::ordered_json(nullptr);
  j["derailed"] = r.derailed;
  j["derail_limit"] = s.derail_limit;
  j["t_end"] = num(r.t_end);
  j["steps"] = r.steps;
  j["rejected_steps"] = r.rejected_steps;
  j["flange_events"] = r.flange_events;
  j["rhs_evaluations"] = r.rhs_evaluations;
  j["samples"] = r.samples;
  j["wall_time_s"] = r.wall_time_s;
  j["parameters"] = parameters_json(s.parameters);
  j["speed"] = s.speed;
  j["duration"] = s.duration;
  nlohmann::ordered_json init, fin;
  for (int i = 0; i < state_size; ++i) {
    init[std::string(state_names[i])] = s.initial[i];
    fin[std::string(state_names[i])] = num(r.final_state[i]);
  }
  j["initial_state"] = init;
  j["final_state"] = fin;
  j["integrator"] = {{"method", to_string(s.integrator.method)},
                     {"dt", s.integrator.dt},
                     {"rtol", s.integrator.rtol},
                     {"atol", s.integrator.atol},
                     {"max_step", s.integrator.max_step},
                     {"adaptive", s.integrator.adaptive},
                     {"locate_events", s.integrator.locate_events}};
  j["output_interval"] = s.output_interval;
  j["units"] = "SI (m, s, kg, N, rad)";
  return j.dump(2) + "\n";
}

}  // namespace wheelset::io
