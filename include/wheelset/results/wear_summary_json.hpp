#pragma once
// summary.json of a wear run (docs/wear.md): the distance run, the final and initial
// profiles of both wheels (mean radius, out-of-roundness, harmonics), the worn mass and
// frictional work, the statistics of the simulations and the full resolved input. It holds
// no wall time, so that a resumed run's summary equals an uninterrupted run's bit for bit.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/config/scenario.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::results {

// resume_dir: the run was stopped before its end; the summary says "interrupted" and how
// to go on (`wheelset wear --resume DIR`).
// growth: the fitted OOR growth (growth.csv); its models, rates, doubling distances and
// runaway onsets go into "growth", the earliest OOR runaway onset into "runaway_onset_km".
void write_wear_summary_json(const std::string& path, const Scenario& s, const wear::WearState& st,
                             const std::optional<std::string>& resume_dir = std::nullopt,
                             const std::vector<GrowthRow>& growth = {});
// The file's JSON in memory.
nlohmann::ordered_json wear_summary_document(const Scenario& s, const wear::WearState& st,
                                             const std::optional<std::string>& resume_dir = std::nullopt,
                                             const std::vector<GrowthRow>& growth = {});

// One wheel's profile in the summary.
struct WearProfileSummary {
  double mean_radius = 0.0, oor_pp = 0.0;          // [m]
  std::vector<double> harmonic_amplitude;           // orders 1..8 [m]
  std::vector<double> harmonic_phase_deg;           // orders 1..8 [deg]
  double worn_mass = 0.0, frictional_work = 0.0, max_wear_depth = 0.0;  // final profile only [kg, J, m]
};

// A wear run's summary.json read back. Throws std::runtime_error("<path>: ...").
struct WearSummaryFile {
  Scenario scenario;  // source, name, description, parameters, speed, derail limit, initial
                      // state, integrator and the wear settings that are numbers
  std::string status;        // "ok", a reprofiling limit or validity guard (wear::to_string(WearEnd)), ... or "interrupted"
  wear::WearEnd end = wear::WearEnd::Running;
  double limit_distance_km = 0.0;  // where a limit or the OOR guard was reached [km]; NaN if none
  double runaway_onset_km = 0.0;   // earliest runaway onset of the OOR of either wheel [km]; NaN if none
  long wear_steps_done = -1;  // of an interrupted run (-1: not interrupted)
  double distance_km = 0.0, requested_distance_km = 0.0, revolutions = 0.0;
  long wear_steps = 0;
  long reprofilings = 0;   // turnings of the wheelset (docs/model.md §19)
  double life_km = 0.0;    // distance at which the wheel was worn out [km]; NaN if not (yet)
  WearProfileSummary final_profile[2], initial_profile[2];  // L, R
  wear::SegmentWorkStatistics statistics;
};
WearSummaryFile read_wear_summary_json(const std::string& path);

}  // namespace wheelset::results
