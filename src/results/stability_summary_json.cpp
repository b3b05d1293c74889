#include "wheelset/results/stability_summary_json.hpp"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"

namespace wheelset::results {

namespace {

using json = nlohmann::ordered_json;

json complex_json(std::complex<double> z) { return json::array({z.real(), z.imag()}); }

json mode_json(const Eigenmode& m) {
  json j;
  j["eigenvalue"] = complex_json(m.lambda);
  j["frequency_hz"] = m.frequency_hz;
  j["damping_ratio"] = m.damping_ratio;
  json shape;
  for (int i = 0; i < state_size; ++i)
    shape[std::string(state_names[i])] = {{"amplitude", std::abs(m.shape[i])},
                                          {"phase_deg", std::arg(m.shape[i]) * 180.0 / std::numbers::pi}};
  j["shape_relative_to_y"] = shape;
  return j;
}

json floquet_json(const FloquetMultipliers& f) {
  json mu = json::array();
  for (const auto& z : f.mu) mu.push_back(complex_json(z));
  return {{"multipliers", mu}, {"max_modulus", f.max_modulus}, {"stable", f.stable()}};
}

json continuation_json(const ContinuationResult& c) {
  json events = json::array();
  for (const auto& e : c.events)
    events.push_back({{"type", to_string(e.type)}, {"speed", e.speed}, {"amplitude", e.amplitude}, {"after_point", e.index}});
  return {{"ok", c.ok},
          {"message", c.message},
          {"hopf_speed", c.v_hopf},
          {"criticality", to_string(c.criticality)},
          {"points", c.branch.size()},
          {"fold_found", c.fold_found},
          {"v_fold", c.fold_found ? json(c.v_fold) : json(nullptr)},
          {"fold_amplitude", c.fold_found ? json(c.fold_amplitude) : json(nullptr)},
          {"v_lim", c.v_lim},
          {"events", events}};
}

json ramp_json(const RampResult& r) {
  json pts = json::array();
  for (const auto& q : r.points)
    pts.push_back({{"speed", q.speed}, {"max_abs_y", q.amplitude}, {"limit_amplitude", q.limit_amplitude},
                   {"persists", q.persists}});
  return {{"found", r.found},
          {"message", r.message},
          {"v_lim", r.found ? json(r.v_lim) : json(nullptr)},
          {"v_persist", r.v_persist},
          {"v_died", r.v_died},
          {"points", pts}};
}

json nonlinear_json(const NonlinearCriticalSpeed& n) {
  json j;
  j["continuation"] = continuation_json(n.continuation);
  j["ramp"] = ramp_json(n.ramp);
  j["v_lim_continuation"] = n.continuation.v_lim;
  j["v_lim_ramp"] = n.ramp.found ? json(n.ramp.v_lim) : json(nullptr);
  j["hopf"] = to_string(n.continuation.criticality);
  return j;
}

json forced_json(const ForcedStability& f, const Parameters& p) {
  const ForcedCriticalSpeed& fc = f.result;
  json j = {{"e_L", p.e_L},
            {"e_R", p.e_R},
            {"beta", p.beta},
            {"found", fc.found},
            {"unstable_at_range_start", fc.unstable_at_v_lo},
            {"search_range", {f.v_from, f.v_to}},
            {"tolerance", f.tolerance},
            {"v_cr", fc.found ? json(fc.v_cr) : json(nullptr)}};
  if (fc.found) j["floquet_at_v_cr"] = floquet_json(fc.at_v_cr.floquet);
  return j;
}

}  // namespace

json vertical_modes_json(const VerticalModes& v) {
  json modes = json::array();
  for (const VerticalMode& m : v.modes)
    modes.push_back({{"frequency_hz", m.frequency_hz},
                     {"natural_frequency_hz", m.natural_frequency_hz},
                     {"damping_ratio", m.damping_ratio}});
  json crossings = json::array();
  for (const ModeCrossing& c : v.crossings)
    crossings.push_back({{"mode", c.mode}, {"harmonic", c.harmonic}, {"speed", c.speed}});
  return {{"modes", modes}, {"crossings", crossings}};
}


nlohmann::ordered_json stability_summary_document(const StabilitySummary& s) {
  const LinearCriticalSpeed& lin = s.linear;
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  j["linear"] = {{"found", lin.found},
                 {"search_range", {s.vcr_min, s.vcr_max}},
                 {"tolerance", s.tolerance},
                 {"unstable_at_range_start", lin.unstable_at_v_lo}};
  j["v_cr"] = lin.found ? json(lin.v_cr) : json(nullptr);
  j["hunting_frequency_hz"] = lin.found ? json(lin.frequency_hz) : json(nullptr);
  if (lin.found) {
    j["linear"]["dRe_dv"] = lin.dRe_dv;
    j["linear"]["critical_mode"] = mode_json(lin.mode);
  }
  if (s.forced) j["forced"] = forced_json(*s.forced, s.parameters);
  if (s.nonlinear) j["nonlinear"] = nonlinear_json(*s.nonlinear);
  if (s.vertical) j["vertical"] = vertical_modes_json(*s.vertical);
  if (!s.study_parameter.empty())
    j["parameter_study"] = {{"parameter", s.study_parameter}, {"values", s.study_values}, {"file", "param_study.csv"}};
  j["speeds"] = {{"from", s.speed_from}, {"to", s.speed_to}, {"count", s.speed_count}};
  j["input"] = parameters_json(s.parameters);
  j["units"] = "SI (m, s, kg, N, rad); eigenvalues [1/s]";
  j["status"] = s.stopped_in.empty() ? "complete" : "interrupted";
  if (!s.stopped_in.empty()) {
    j["interrupted"] = {{"stage", s.stopped_in}};
    if (!s.study_parameter.empty()) {
      j["interrupted"]["param_values_done"] = s.study_values_done;
      j["interrupted"]["param_values_total"] = s.study_values;
    }
  }
  return j;
}

void write_stability_summary_json(const std::string& path, const StabilitySummary& s) { io::write_json_file(path, stability_summary_document(s)); }

}  // namespace wheelset::results
