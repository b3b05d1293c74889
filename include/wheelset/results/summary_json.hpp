#pragma once
// summary.json of a run: the results, the run statistics and the full resolved input
// (every parameter in SI units), so that a run can be reproduced from its summary.
// Non-finite results are written as null and read back as NaN.

#include <string>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/config/scenario.hpp"

namespace wheelset::results {

std::string summary_json(const Scenario& s, const RunSummary& r);
nlohmann::ordered_json run_summary_document(const Scenario& s, const RunSummary& r);  // the same JSON in memory

// The safety criteria of one envelope (docs/model.md §10) as summary.json names them, each
// key after `prefix` ("" for a wheelset alone, "wheelset2." for one of a vehicle's):
// max_abs_y, flange_contact_fraction, max_YQ, max_SumY, wheel_lift, wheel_lift_time.
void safety_envelope_json(nlohmann::ordered_json& j, const SafetyEnvelope& e, const std::string& prefix = "");
// The track model's quantities of e (docs/model.md §17, §21): max_unloading, contact_loss_time,
// max_wheel_load, each key prefixed.
void vertical_envelope_json(nlohmann::ordered_json& j, const SafetyEnvelope& e, const std::string& prefix = "");

// A run's summary.json read back: the run part of the scenario (parameters, speed,
// duration, derail limit, initial state, integrator, output interval, source, name,
// description) and the results. Throws std::runtime_error("<path>: ...").
struct RunSummaryFile {
  Scenario scenario;  // its wear settings keep their defaults
  RunSummary summary;
};
RunSummaryFile read_summary_json(const std::string& path);

}  // namespace wheelset::results
