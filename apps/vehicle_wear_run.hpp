#pragma once
// `wheelset wear` on a bogie or a car (docs/model.md §29.14): the vehicle's wear loop to its
// end, vehicle_wear_history.csv, vehicle_profiles.csv, vehicle_frictional_work.csv and
// summary.json, with a checkpoint in DIR/checkpoint from which `--resume DIR` continues
// (docs/wear.md §5).

#include <string>

#include "wheelset/config/scenario.hpp"

namespace wheelset::app {

// Runs s (validated by validate_for_vehicle_wear; scenario_text its file's text, kept for the
// resume) and writes its files to out; returns the exit code.
int run_vehicle_wear(const Scenario& s, const std::string& scenario_text, const std::string& out, bool quiet);
// Continues the vehicle's wear run in dir (study::holds_vehicle_wear_checkpoint); returns the
// exit code.
int resume_vehicle_wear(const std::string& dir, bool quiet);

}  // namespace wheelset::app
