#pragma once
// A whole `wheelset wear` run in an output directory, with checkpoint and resume.
//
// DIR/checkpoint/ holds the run while it goes: scenario.toml (a copy of the scenario file,
// or of a scenario built in code as written by results/scenario_toml.hpp),
// state.txt (the checkpoint, replaced atomically every [wear] checkpoint_interval of wall
// time, at every reprofiling and at the end), history.part and snapshots.part (rows
// appended after every step and fsync'ed before the checkpoint that counts them;
// on resume they are cut back to the counted length, so rows of a step that was killed
// before its checkpoint are recomputed, identically). The result files
//   wear_history.csv, profiles.csv, profile_snapshots.csv, frictional_work.csv, growth.csv,
//   summary.json
// are written atomically at the end from the checkpoint alone, so a resumed run's
// results equal an uninterrupted run's bit for bit (summary.json therefore holds no wall
// time). See docs/wear.md for the columns.

#include <functional>
#include <string>

#include "wheelset/config/scenario.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::study {

struct WearRunOptions {
  std::string scenario;  // scenario file (fresh run from a file; empty for a Scenario object)
  std::string out_dir;   // output directory
  bool resume = false;   // continue the run in out_dir (scenario is taken from there)
  // Called after every wear step with (distance done [m], requested distance [m]);
  // returning false stops the run cleanly: a checkpoint of that step, then the result files.
  std::function<bool(double, double)> progress;
  // Called after every wear step (before `progress`) with the state reached,
  // for a progress line that shows more than the distance (for example the OOR).
  std::function<void(const wear::WearState&)> on_step;
};

struct WearRunReport {
  std::string scenario_name;
  wear::SimulationStatus status = wear::SimulationStatus::Ok;
  bool complete = false;        // reached the requested distance and wrote the results
  bool interrupted = false;     // stopped by the progress callback
  long resumed_from_step = -1;  // -1: fresh run
  long steps = 0;
  long steps_this_session = 0;
  double distance = 0.0;        // [m]
  wear::WearState state;              // final state
};

// Throws ScenarioError (bad scenario, an output directory that cannot be created, resume of
// a directory without a checkpoint) or
// std::runtime_error (I/O) with a one-line message.
WearRunReport run_wear(const WearRunOptions& options);

// A fresh run of a validated scenario (config/scenario.hpp: validate() where it was built
// in code; options.scenario empty, no resume); it resumes
// with run_wear({.out_dir = DIR, .resume = true}) like a run from a file. Throws as above,
// and std::invalid_argument for a scenario file or resume in options.
WearRunReport run_wear(const Scenario& scenario, const WearRunOptions& options);

// The copy of a scenario built in code that a checkpoint keeps for the resume
// (results/scenario_toml.hpp), for one wheelset's run and a vehicle's; throws
// std::logic_error if it does not read back as the same scenario, value for value.
std::string checkpoint_scenario_copy(const Scenario& scenario);

}  // namespace wheelset::study
