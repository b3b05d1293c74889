#pragma once
// Checkpoint of a wear run: everything needed to continue after any wear step so that
// the resumed run is bit for bit the uninterrupted one. Every double is written as a
// C99 hexadecimal float (%a), which round-trips exactly. The file is plain text
// ("key value ..." lines) and is always replaced atomically (write, fsync, rename).

#include <cstdint>
#include <string>
#include <string_view>

#include "wheelset/results/checkpoint_format.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::results {

struct CheckpointMeta {
  std::string source;              // the scenario file as the user named it
  std::uint64_t scenario_hash = 0; // FNV-1a of the scenario text (copied next to the checkpoint)
  long history_bytes = 0;          // valid length of the appended history rows
  long snapshot_bytes = 0;         // valid length of the appended profile snapshots
  bool finished = false;           // all result files were written
};

std::uint64_t fnv1a(std::string_view text) noexcept;

std::string checkpoint_text(const wear::WearState& st, const CheckpointMeta& meta);

// Reads a checkpoint; throws std::runtime_error("<where>: corrupt checkpoint: ...").
void parse_checkpoint(std::string_view text, const std::string& where, wear::WearState& st, CheckpointMeta& meta);

// The simulations' statistics as the single wheelset's and the vehicle's checkpoints hold them
// (the stat_* lines).
void write_segment_statistics(CheckpointWriter& w, const wear::SegmentWorkStatistics& s);
wear::SegmentWorkStatistics read_segment_statistics(const CheckpointReader& r);

}  // namespace wheelset::results
