#pragma once
// The checkpoint of a sweep (map, tolerance, Monte Carlo; docs/scaling.md) in DIR/checkpoint/:
//  - sweep.txt: what the sweep is (its kind and a hash of its scenario and settings) and
//    whether it finished; always replaced atomically;
//  - points.part: every finished point appended as one line
//      "<batch> <index> <checksum> <record>\n"
//    where the record is the point's row of its result file (results/*_csv.hpp) and the
//    checksum is FNV-1a of "<batch> <index> <record>" in hexadecimal. A line counts only if
//    it is whole and its checksum holds, so a run killed within a write (kill -9, a full
//    disk) loses at most that point, and resume cuts the torn rest off.
// The lines are written with write(2), one call per line, and synced at most once a second
// and at the end: a killed process loses nothing written, a machine that loses power loses at
// most the last second of points.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wheelset::results {

struct SweepIdentity {
  std::string kind;          // "map", "tolerance", "monte_carlo"
  std::uint64_t hash = 0;    // FNV-1a of the scenario (as scenario_toml) and the sweep settings
};

// One point read back at resume.
struct SweepCheckpointRecord {
  int batch = 0;
  std::size_t index = 0;
  std::string record;
};

class SweepCheckpoint {
 public:
  // Starts afresh in dir/checkpoint, removing what an older sweep left there.
  static SweepCheckpoint start(const std::string& dir, const SweepIdentity& id);
  // Continues the checkpoint in dir/checkpoint. Throws ScenarioError (bad input: exit 2,
  // nothing touched) if there is none or it belongs to another kind, scenario or settings.
  static SweepCheckpoint resume(const std::string& dir, const SweepIdentity& id);

  SweepCheckpoint(SweepCheckpoint&& other) noexcept;
  SweepCheckpoint& operator=(SweepCheckpoint&&) = delete;
  SweepCheckpoint(const SweepCheckpoint&) = delete;
  ~SweepCheckpoint();

  // The points of a batch read at resume (every valid line of points.part).
  std::vector<std::pair<std::size_t, std::string>> records(int batch) const;
  bool was_finished() const noexcept { return finished_; }
  // Appends a point. A write that fails (a full disk) is remembered, and no more points are
  // kept; finish() then throws it.
  void append(int batch, std::size_t index, std::string_view record);
  // Syncs the points and marks the sweep finished (its result files are written); throws
  // std::runtime_error if a point could not be appended.
  void finish();

 private:
  SweepCheckpoint(std::string dir, SweepIdentity id);
  void open_points(long valid_length);
  void write_state(bool finished) const;
  std::string dir_;
  SweepIdentity id_;
  int fd_ = -1;
  bool finished_ = false;
  std::vector<SweepCheckpointRecord> resumed_;
  std::chrono::steady_clock::time_point last_sync_;
  std::string error_;  // the first failed append; empty if none
};

// The hash of a sweep: FNV-1a of the kind, the scenario text and the settings text.
std::uint64_t sweep_hash(std::string_view kind, std::string_view scenario_text, std::string_view settings_text);

}  // namespace wheelset::results
