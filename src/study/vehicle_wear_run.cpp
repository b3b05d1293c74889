#include "wheelset/study/vehicle_wear_run.hpp"

#include <chrono>
#include <filesystem>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/text_file.hpp"
#include "wheelset/results/vehicle_wear_checkpoint.hpp"
#include "wheelset/results/wear_checkpoint.hpp"
#include "wheelset/study/wear_run.hpp"

namespace wheelset::study {
namespace fs = std::filesystem;

namespace {

struct CheckpointPaths {
  fs::path cp;
  explicit CheckpointPaths(const std::string& dir) : cp(fs::path(dir) / "checkpoint") {}
  std::string state() const { return (cp / "vehicle_state.txt").string(); }
  std::string scenario() const { return (cp / "scenario.toml").string(); }
};

// The wear steps from r's state on, until the run ends or go_on stops it; after_step is
// called after every step (empty: nothing).
void continue_vehicle_wear(const Scenario& s, VehicleWearRun& r, const std::function<bool()>& go_on,
                           const std::function<void()>& after_step = {}) {
  while (!wear::vehicle_wear_finished(s, r.state)) {
    if (go_on && !go_on()) {
      r.interrupted = true;
      break;
    }
    wear::vehicle_wear_step(s, r.state);
    // a failed simulation ends the run without a row (summary.json's status says so)
    if (r.state.status == wear::SimulationStatus::Ok) r.history.push_back(results::vehicle_wear_history_row(r.state));
    if (after_step) after_step();
  }
}

// The loop from r on with its checkpoint c in dir (docs/wear.md §5): where the checkpoints
// fall changes no result, the resumed run recomputes the steps after the last one bit for bit.
VehicleWearRun checkpointed_run(const std::string& dir, const Scenario& s, VehicleWearRun r,
                                results::VehicleWearCheckpoint c, const std::function<bool()>& go_on) {
  using Clock = std::chrono::steady_clock;
  const CheckpointPaths P(dir);
  auto write = [&](bool finished) {
    c.state = r.state;
    c.history = r.history;
    c.finished = finished;
    io::write_file_atomically(P.state(), results::vehicle_wear_checkpoint_text(c));
  };
  const auto interval = std::chrono::duration<double>(s.wear.checkpoint_interval);
  auto last = Clock::now();
  continue_vehicle_wear(s, r, go_on, [&] {
    if (Clock::now() - last < interval) return;
    write(false);
    last = Clock::now();
  });
  write(false);  // the steps done, before the files
  write_vehicle_wear_files(dir, s, r);
  if (!r.interrupted) write(true);
  return r;
}

}  // namespace

VehicleWearRun run_vehicle_wear(const Scenario& s, const std::function<bool()>& go_on) {
  VehicleWearRun r;
  r.state = wear::initial_vehicle_wear_state(s);
  r.history = {results::vehicle_wear_history_row(r.state)};
  continue_vehicle_wear(s, r, go_on);
  return r;
}

VehicleWearRun run_vehicle_wear_into(const std::string& dir, const Scenario& s, const std::string& scenario_text,
                                     const std::function<bool()>& go_on) {
  const CheckpointPaths P(dir);
  fs::create_directories(P.cp);
  io::write_file_atomically(P.scenario(), scenario_text);
  VehicleWearRun r;
  r.state = wear::initial_vehicle_wear_state(s);
  r.history = {results::vehicle_wear_history_row(r.state)};
  results::VehicleWearCheckpoint c;
  c.source = s.source;
  c.scenario_hash = results::fnv1a(scenario_text);
  c.state = r.state;
  c.history = r.history;
  io::write_file_atomically(P.state(), results::vehicle_wear_checkpoint_text(c));
  return checkpointed_run(dir, s, std::move(r), std::move(c), go_on);
}

VehicleWearRun run_vehicle_wear_into(const std::string& dir, const Scenario& s, const std::function<bool()>& go_on) {
  const std::string text = checkpoint_scenario_copy(s);
  check_fresh_vehicle_wear_directory(dir);
  try {
    io::prepare_output_directory(dir);
  } catch (const std::runtime_error& e) {
    throw ScenarioError(e.what());  // an out that cannot be used is bad input, as for one wheelset
  }
  return run_vehicle_wear_into(dir, s, text, go_on);
}

bool holds_vehicle_wear_checkpoint(const std::string& dir) {
  std::error_code ec;
  return fs::exists(CheckpointPaths(dir).state(), ec);
}

void check_fresh_vehicle_wear_directory(const std::string& dir) {
  if (!holds_vehicle_wear_checkpoint(dir)) return;
  const CheckpointPaths P(dir);
  const results::VehicleWearCheckpoint c = results::parse_vehicle_wear_checkpoint(io::read_text_file(P.state()), P.state());
  if (!c.finished)
    throw ScenarioError(dir + ": holds an unfinished wear run; continue it with --resume " + dir +
                        " or choose another --out");
}

VehicleWearRun resume_vehicle_wear(const std::string& dir, Scenario& s, const std::function<bool()>& go_on) {
  const CheckpointPaths P(dir);
  results::VehicleWearCheckpoint c = results::parse_vehicle_wear_checkpoint(io::read_text_file(P.state()), P.state());
  const std::string text = io::read_text_file(P.scenario());
  if (results::fnv1a(text) != c.scenario_hash) throw ScenarioError(P.scenario() + ": does not match the checkpoint (edited?)");
  s = input::parse_scenario(text, c.source);
  const std::size_t n = std::size_t(wheelset_count(s.parameters.vehicle.vehicle));
  if (c.state.radius.size() != n || c.state.x.size() == 0)
    throw ScenarioError(P.state() + ": corrupt checkpoint: the wheelsets differ from the scenario's vehicle");
  for (const wear::WheelsetRadii& w : c.state.radius)
    for (const std::vector<double>& side : w)
      if (int(side.size()) != s.parameters.n_seg)
        throw ScenarioError(P.state() + ": corrupt checkpoint: profile length differs from n_seg");
  VehicleWearRun r;
  r.state = c.state;
  r.history = c.history;
  return checkpointed_run(dir, s, std::move(r), std::move(c), go_on);
}

void write_vehicle_wear_files(const std::string& dir, const Scenario& s, const VehicleWearRun& r) {
  const std::filesystem::path d(dir);
  std::filesystem::create_directories(d);
  results::write_vehicle_wear_history_csv((d / "vehicle_wear_history.csv").string(), r.history);
  results::write_vehicle_profiles_csv((d / "vehicle_profiles.csv").string(), r.state);
  if (!r.state.last_work.empty())
    results::write_vehicle_frictional_work_csv((d / "vehicle_frictional_work.csv").string(), r.state);
  io::write_file_atomically((d / "summary.json").string(),
                            results::vehicle_wear_document(s, r.state, r.interrupted).dump(2) + "\n");
}

}  // namespace wheelset::study
