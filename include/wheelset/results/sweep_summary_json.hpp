#pragma once
// summary.json of a stability map (`wheelset map`, the paper's Fig. 5) and of a bifurcation
// sweep (`wheelset bifurcation`, the paper's Fig. 6), docs/stability.md. Optional parts are
// written only when set, so that each front end writes what it knows.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/continuation.hpp"
#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/model/vehicle/parameters.hpp"
#include "wheelset/wear/life_map.hpp"

namespace wheelset::results {

// A dashed vertical line a figure draws at a speed (v_cr, v_lim).
struct SpeedMark {
  double speed = 0.0;  // [m/s]
  std::string label;
};

// How far a sweep got: "complete", or "interrupted" after `done` of `total` units.
struct SweepProgress {
  bool interrupted = false;
  std::string unit = "points";  // what done and total count: "points", "speeds"
  std::size_t done = 0, total = 0;
  std::string stage;            // the stage it stopped in ("" for none)
};

struct MapSummary {
  std::string source, name;          // of the scenario
  SweepProgress progress;
  sweeps::MapOptions options;                // grid, beta, settle and window
  double sumy_limit = 0.0;           // [N] (docs/model.md §10)
  std::optional<int> threads;        // worker threads used
  std::optional<std::vector<sweeps::GpeLimit>> gpe_limits;
  std::optional<std::vector<SpeedMark>> marks;
  std::size_t points_inferred = 0;   // of a refined map (options.refine_levels >= 0, docs/model.md §24)
  double m_w = 0.0;                  // [kg]: each gpe_limit also as U = m_w e in g m (docs/model.md §5.1)
};
void write_map_summary_json(const std::string& path, const MapSummary& s);
nlohmann::ordered_json map_summary_document(const MapSummary& s);  // the file's JSON in memory

struct SweepSummary {
  std::string source, name;  // of the scenario
  SweepProgress progress;
  bool forced = false;       // a GPE: stroboscopic section, else ydot = 0
  double settle = 0.0, window = 0.0;  // per speed [s]
  std::optional<ContinuationResult> branch;  // the continued hunting cycle (its summary only)
  std::optional<Parameters> parameters;
  std::optional<std::vector<SpeedMark>> marks;
};
void write_sweep_summary_json(const std::string& path, const SweepSummary& s);
nlohmann::ordered_json sweep_summary_document(const SweepSummary& s);  // the file's JSON in memory

// summary.json of `wheelset tolerance` (the search over every phase).
struct ToleranceSummary {
  std::string source, name;          // of the scenario
  SweepProgress progress;
  sweeps::ToleranceOptions options;          // search settings (speeds, gpe_max, resolution, phases)
  double sumy_limit = 0.0;           // [N]
  int threads = 1;
  std::vector<sweeps::ToleranceResult> results;
  double m_w = 0.0;                  // [kg]: each limit also as U = m_w e in g m (docs/model.md §5.1)
};
void write_tolerance_summary_json(const std::string& path, const ToleranceSummary& s);
nlohmann::ordered_json tolerance_summary_document(const ToleranceSummary& s);  // the file's JSON in memory

// summary.json of `wheelset tolerance --monte-carlo`.
struct MonteCarloSummary {
  std::string source, name;          // of the scenario
  SweepProgress progress;
  sweeps::MonteCarloOptions options;
  double sumy_limit = 0.0;           // [N]
  int threads = 1;
  std::vector<sweeps::ViolationProbability> probability;
  double m_w = 0.0;                  // [kg]: e_tol and sigma also as U = m_w e in g m (docs/model.md §5.1)
};
void write_monte_carlo_summary_json(const std::string& path, const MonteCarloSummary& s);
nlohmann::ordered_json monte_carlo_summary_document(const MonteCarloSummary& s);  // the file's JSON in memory

// summary.json of `wheelset life` (docs/model.md §19): the grid, the scenario's speed and
// wear limits, and the point with the shortest distance to a reprofiling limit. It holds no
// thread count, so that the files do not depend on --threads.
struct LifeSummary {
  std::string source, name;  // of the scenario
  SweepProgress progress;
  double speed = 0.0;        // [m/s]
  std::vector<double> gpes, betas;  // [m], [rad]
  WearLimits limits;
  double distance = 0.0;     // the requested distance of each point's run [m]
  std::vector<wear::LifePoint> points;  // the finished points
  Vehicle vehicle = Vehicle::wheelset;  // a bogie or a car: "vehicle" and the limiting wheelset (§29.15)
  WearSettings wear;         // its loop settings ("wear_loop": n_rev, newton_resettle, resettle_revolutions)
  bool life_wear_loop = false;  // they are the life map's own (config/vehicle_wear.hpp use_life_wear_loop)
};
void write_life_summary_json(const std::string& path, const LifeSummary& s);
nlohmann::ordered_json life_summary_document(const LifeSummary& s);  // the file's JSON in memory

// The speed marks of any summary.json (none if it has no "marks").
std::vector<SpeedMark> read_speed_marks(const nlohmann::json& summary);

}  // namespace wheelset::results
