#pragma once
// summary.json of `wheelset stability` (docs/stability.md): the linear critical speed and
// critical mode, the forced response's v_cr(e) and Floquet multipliers, the nonlinear
// critical speed two ways, the parameter study, the parameters, and whether the command
// finished. Optional parts are written only when set.

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/nonlinear_critical_speed.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/shooting.hpp"
#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/analysis/vertical_modes.hpp"
#include "wheelset/model/parameters.hpp"

namespace wheelset::results {

struct ForcedStability {
  ForcedCriticalSpeed result;
  double v_from = 0.0, v_to = 0.0;  // search range [m/s]
  double tolerance = 0.0;           // [m/s]
};

struct StabilitySummary {
  std::string source, name;  // of the scenario
  LinearCriticalSpeed linear;
  double vcr_min = 0.0, vcr_max = 0.0, tolerance = 0.0;  // v_cr search range and tolerance [m/s]
  std::optional<ForcedStability> forced;                 // the scenario has a GPE
  std::optional<NonlinearCriticalSpeed> nonlinear;       // --nonlinear, finished
  std::string study_parameter;                           // --param NAME ("" none)
  std::size_t study_values = 0, study_values_done = 0;
  double speed_from = 0.0, speed_to = 0.0;               // root-locus speeds [m/s]
  std::size_t speed_count = 0;
  Parameters parameters;
  std::string stopped_in;  // the stage an interrupt stopped ("" finished)
  std::optional<VerticalModes> vertical;  // the track model's resonances (docs/model.md §17.4)
};

void write_stability_summary_json(const std::string& path, const StabilitySummary& s);
nlohmann::ordered_json stability_summary_document(const StabilitySummary& s);  // the file's JSON in memory
// The "vertical" object of that file: the track model's modes and their crossings (docs/model.md §17.4).
nlohmann::ordered_json vertical_modes_json(const VerticalModes& v);

}  // namespace wheelset::results
