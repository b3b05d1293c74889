#pragma once
// `wheelset wear` on a bogie or a car (docs/model.md §29.14), for the command line and the
// Python module alike: the vehicle's wear loop (wear/vehicle_wear.hpp) to its end, with the
// history rows of its files, and those files written by results/vehicle_wear_csv.hpp's
// writers. Into a directory the run keeps a checkpoint (docs/wear.md §5: DIR/checkpoint/
// vehicle_state.txt and the scenario's copy scenario.toml), from which --resume continues bit
// for bit; in memory (Python without a directory) it keeps none.

#include <functional>
#include <string>
#include <vector>

#include "wheelset/config/scenario.hpp"
#include "wheelset/results/vehicle_wear_csv.hpp"
#include "wheelset/wear/vehicle_wear.hpp"

namespace wheelset::study {

struct VehicleWearRun {
  wear::VehicleWearState state;                         // the final state
  std::vector<results::VehicleWearHistoryRow> history;  // the start and every step
  bool interrupted = false;                             // stopped by go_on before the end
};

// The loop on s (validated by validate_for_vehicle_wear, config/vehicle_wear.hpp); go_on is
// asked before every wear step (empty: always on) and false stops the run there.
VehicleWearRun run_vehicle_wear(const Scenario& s, const std::function<bool()>& go_on = {});

// The loop on s into dir (created) with a checkpoint in dir/checkpoint: written at the start,
// every wear.checkpoint_interval of wall time after a step, when go_on stops the run and at
// the end (finished); scenario_text is s's file text, kept for the resume. The files are
// written when the run ends or stops.
VehicleWearRun run_vehicle_wear_into(const std::string& dir, const Scenario& s, const std::string& scenario_text,
                                     const std::function<bool()>& go_on = {});

// The same for s built in code (Python's wear(s, out=dir)): dir is refused (ScenarioError) where
// it holds an unfinished run or cannot be used, and the checkpoint keeps s's TOML copy
// (study/wear_run.hpp's checkpoint_scenario_copy).
VehicleWearRun run_vehicle_wear_into(const std::string& dir, const Scenario& s, const std::function<bool()>& go_on = {});

// Whether dir holds a bogie's or a car's wear checkpoint.
bool holds_vehicle_wear_checkpoint(const std::string& dir);
// Throws ScenarioError (exit 2) if dir holds an unfinished vehicle wear run: a fresh run there
// would overwrite it.
void check_fresh_vehicle_wear_directory(const std::string& dir);

// Continues the run in dir from its checkpoint to its end, as run_vehicle_wear_into; s is the
// scenario read back from the checkpoint's copy (its source the file the user named).
VehicleWearRun resume_vehicle_wear(const std::string& dir, Scenario& s, const std::function<bool()>& go_on = {});

// Writes the run's files into dir (created): vehicle_wear_history.csv, vehicle_profiles.csv,
// vehicle_frictional_work.csv (once a step ran) and summary.json.
void write_vehicle_wear_files(const std::string& dir, const Scenario& s, const VehicleWearRun& r);

}  // namespace wheelset::study
