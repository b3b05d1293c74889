#pragma once
// Checkpoint of a bogie's or a car's wear run (docs/wear.md §5, docs/model.md §29.14): the
// whole VehicleWearState and the history rows so far, so that a run resumed from any wear
// step is bit for bit the uninterrupted one. The format is checkpoint_format.hpp's.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/results/vehicle_wear_csv.hpp"
#include "wheelset/wear/vehicle_wear.hpp"

namespace wheelset::results {

struct VehicleWearCheckpoint {
  std::string source;               // the scenario file as the user named it
  std::uint64_t scenario_hash = 0;  // FNV-1a of the scenario text (copied next to the checkpoint)
  bool finished = false;            // the run ended and its files were written
  wear::VehicleWearState state;
  std::vector<VehicleWearHistoryRow> history;  // the start and every step done
};

std::string vehicle_wear_checkpoint_text(const VehicleWearCheckpoint& c);

// Reads a checkpoint; throws std::runtime_error("<where>: corrupt checkpoint: ...").
VehicleWearCheckpoint parse_vehicle_wear_checkpoint(std::string_view text, const std::string& where);

}  // namespace wheelset::results
