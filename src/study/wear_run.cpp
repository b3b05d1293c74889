#include "wheelset/study/wear_run.hpp"
#include "wheelset/input/scenario_file.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/results/reprofiling_csv.hpp"
#include "wheelset/results/scenario_toml.hpp"
#include "wheelset/results/wear_csv.hpp"
#include "wheelset/results/wear_checkpoint.hpp"
#include "wheelset/results/wear_summary_json.hpp"
#include "wheelset/study/wear_run_memory.hpp"
#include "wheelset/io/text_file.hpp"

namespace wheelset::study {

namespace fs = std::filesystem;

namespace {

// A file that only grows by whole appended blocks; its valid length is kept by the
// checkpoint, and anything beyond it (a step killed before its checkpoint) is cut off.
class AppendLog {
 public:
  AppendLog(const std::string& path, long valid_length) : path_(path), length_(valid_length) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
    if (::ftruncate(fd_, valid_length) != 0 || ::lseek(fd_, valid_length, SEEK_SET) < 0)
      throw std::runtime_error(path + ": cannot truncate: " + std::strerror(errno));
  }
  ~AppendLog() {
    if (fd_ >= 0) ::close(fd_);
  }
  AppendLog(const AppendLog&) = delete;
  AppendLog& operator=(const AppendLog&) = delete;
  void append(std::string_view text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t w = ::write(fd_, text.data() + done, text.size() - done);
      if (w < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
      }
      done += static_cast<std::size_t>(w);
    }
    length_ += static_cast<long>(text.size());
  }
  void sync() {
    if (::fsync(fd_) != 0) throw std::runtime_error(path_ + ": fsync failed: " + std::strerror(errno));
  }
  long length() const noexcept { return length_; }

 private:
  std::string path_;
  int fd_ = -1;
  long length_ = 0;
};

struct Paths {
  fs::path dir, cp;
  std::string state() const { return (cp / "state.txt").string(); }
  std::string scenario() const { return (cp / "scenario.toml").string(); }
  std::string history() const { return (cp / "history.part").string(); }
  std::string snapshots() const { return (cp / "snapshots.part").string(); }
  std::string out(const char* name) const { return (dir / name).string(); }
};

const char* result_files[] = {"wear_history.csv", "profiles.csv", "profile_snapshots.csv", "frictional_work.csv",
                              "growth.csv",       "reprofiling.csv", "summary.json"};

void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(e.path(), ec);
}

// The OOR growth of each wheel and order over the history (wear/growth_analysis.hpp). An
// amplitude below 1e-3 of the wear step's depth is round-off of the step, not growth.
std::vector<results::GrowthRow> growth_of(const std::vector<results::WearHistoryRow>& history, double max_depth) {
  std::vector<double> d, y(history.size());
  for (const results::WearHistoryRow& h : history) d.push_back(h.distance_km);
  std::vector<results::GrowthRow> rows;
  for (int w = 0; w < 2; ++w)
    for (int order = 0; order <= wear::harmonic_orders; ++order) {
      const std::size_t ww = static_cast<std::size_t>(w);
      for (std::size_t i = 0; i < history.size(); ++i)
        y[i] = order == 0 ? history[i].oor_pp[ww] : history[i].harmonic[ww][static_cast<std::size_t>(order - 1)];
      rows.push_back({w, order, wear::fit_growth(d, y, 1e-3 * max_depth)});
    }
  return rows;
}

void write_results(const Paths& P, const Scenario& s, const wear::WearState& st, const results::CheckpointMeta& meta,
                   const std::optional<std::string>& resume_dir = std::nullopt) {
  const std::string hist = io::read_text_file(P.history()).substr(0, static_cast<std::size_t>(meta.history_bytes));
  const std::string snaps = io::read_text_file(P.snapshots()).substr(0, static_cast<std::size_t>(meta.snapshot_bytes));
  results::write_wear_history_csv(P.out("wear_history.csv"), hist);
  results::write_profile_snapshots_csv(P.out("profile_snapshots.csv"), snaps);
  results::write_profiles_csv(P.out("profiles.csv"), st);
  results::write_frictional_work_csv(P.out("frictional_work.csv"), st);
  const std::vector<results::GrowthRow> growth = growth_of(results::read_wear_history_csv(P.out("wear_history.csv")), s.wear.max_depth);
  results::write_growth_csv(P.out("growth.csv"), growth);
  if (s.wear.reprofile) results::write_reprofiling_csv(P.out("reprofiling.csv"), st.reprofilings);
  results::write_wear_summary_json(P.out("summary.json"), s, st, resume_dir, growth);
}

// Reads the run in P back from its checkpoint and its copy of the scenario.
void resume_checkpoint(const Paths& P, const std::string& out_dir, Scenario& s, wear::WearState& st, results::CheckpointMeta& meta) {
  std::error_code ec;
  if (!fs::exists(P.state(), ec))
    throw ScenarioError(out_dir + ": no wear checkpoint to resume (checkpoint/state.txt is missing)");
  results::parse_checkpoint(io::read_text_file(P.state()), P.state(), st, meta);
  const std::string text = io::read_text_file(P.scenario());
  if (results::fnv1a(text) != meta.scenario_hash) throw ScenarioError(P.scenario() + ": does not match the checkpoint (edited?)");
  s = input::parse_scenario(text, meta.source);
  const int n = s.parameters.n_seg;
  for (int j = 0; j < 2; ++j)
    if (static_cast<int>(st.radius[static_cast<std::size_t>(j)].size()) != n)
      throw ScenarioError(P.state() + ": corrupt checkpoint: profile length differs from n_seg");
  remove_stale_temporaries(P.dir);
  remove_stale_temporaries(P.cp);
}

// A fresh checkpoint in P for scenario s, whose text `scenario_text` is kept for resume.
void start_checkpoint(const Paths& P, const std::string& out_dir, const Scenario& s, const std::string& scenario_text,
                      wear::WearState& st, results::CheckpointMeta& meta) {
  try {
    io::prepare_output_directory(out_dir);
  } catch (const std::runtime_error& e) {
    throw ScenarioError(e.what());  // an --out that cannot be used is bad input, like a bad key
  }
  std::error_code ec;
  if (fs::exists(P.state(), ec)) {
    wear::WearState old;
    results::CheckpointMeta old_meta;
    bool unfinished = true;
    try {
      results::parse_checkpoint(io::read_text_file(P.state()), P.state(), old, old_meta);
      unfinished = !old_meta.finished;
    } catch (const std::exception&) {
    }
    if (unfinished)
      throw ScenarioError(out_dir + ": holds an unfinished wear run; continue it with --resume " + out_dir +
                          " or choose another --out");
  }
  for (const char* f : result_files) fs::remove(P.out(f), ec);
  fs::remove_all(P.cp, ec);
  fs::create_directories(P.cp, ec);
  if (ec) throw std::runtime_error(P.cp.string() + ": cannot create: " + ec.message());
  st = wear::initial_wear_state(s);
  io::write_file_atomically(P.scenario(), scenario_text);
  meta.source = s.source;
  meta.scenario_hash = results::fnv1a(scenario_text);
  {
    AppendLog hist(P.history(), 0);
    hist.sync();
    AppendLog snaps(P.snapshots(), 0);
    snaps.append(results::profile_snapshot_rows(st, 0.0));
    snaps.sync();
    meta.snapshot_bytes = snaps.length();
  }
  io::write_file_atomically(P.state(), results::checkpoint_text(st, meta));
}

// Writes the checkpoint: first the rows appended since the last one are made durable, then
// state.txt, which counts them, is replaced (docs/wear.md §5).
void write_checkpoint(const Paths& P, const wear::WearState& st, results::CheckpointMeta& meta, AppendLog& hist, AppendLog& snaps) {
  hist.sync();
  snaps.sync();
  meta.history_bytes = hist.length();
  meta.snapshot_bytes = snaps.length();
  io::write_file_atomically(P.state(), results::checkpoint_text(st, meta));
}

// The wear steps from the checkpoint on, then the result files. A checkpoint is written
// when wear.checkpoint_interval of wall time has passed since the last one, after a
// reprofiling, before an interruption and at the end; the steps in between are recomputed
// bit for bit by a resumed run, so where the checkpoints fall changes no result.
void run_steps(const Paths& P, const WearRunOptions& o, const Scenario& s, wear::WearState& st, results::CheckpointMeta& meta,
               WearRunReport& rep) {
  if (meta.finished) {
    write_results(P, s, st, meta);  // idempotent: the same bytes again
    return;
  }
  AppendLog hist(P.history(), meta.history_bytes);
  AppendLog snaps(P.snapshots(), meta.snapshot_bytes);
  using Clock = std::chrono::steady_clock;
  const auto interval = std::chrono::duration<double>(s.wear.checkpoint_interval);
  auto last_checkpoint = Clock::now();
  while (!wear::wear_finished(s, st)) {
    const std::size_t turnings = st.reprofilings.size();
    const wear::WearStepResult r = wear::wear_step(s, st);
    if (st.status == wear::SimulationStatus::Ok) {
      hist.append(results::wear_history_row(st));
      if (r.on_snapshot) snaps.append(results::profile_snapshot_rows(st, st.distance));
    }
    ++rep.steps_this_session;
    if (o.on_step) o.on_step(st);
    const bool stop = o.progress && !o.progress(st.distance, s.wear.distance) && !wear::wear_finished(s, st);
    const auto now = Clock::now();
    if (stop || st.reprofilings.size() != turnings || now - last_checkpoint >= interval) {
      write_checkpoint(P, st, meta, hist, snaps);
      last_checkpoint = now;
    }
    if (stop) {
      rep.interrupted = true;
      write_results(P, s, st, meta, o.out_dir);  // what is finished, in the result files' own format
      return;
    }
  }
  write_checkpoint(P, st, meta, hist, snaps);
  write_results(P, s, st, meta);
  meta.finished = true;
  io::write_file_atomically(P.state(), results::checkpoint_text(st, meta));
}

WearRunReport run_from(const Paths& P, const WearRunOptions& o, const Scenario& s, wear::WearState& st, results::CheckpointMeta& meta,
                       long resumed_from_step) {
  WearRunReport rep;
  rep.resumed_from_step = resumed_from_step;
  rep.scenario_name = s.name;
  run_steps(P, o, s, st, meta, rep);
  rep.status = st.status;
  rep.complete = meta.finished;
  rep.steps = st.step;
  rep.distance = st.distance;
  rep.state = std::move(st);
  return rep;
}

}  // namespace

std::vector<results::GrowthRow> wear_growth(const std::vector<results::WearHistoryRow>& history, double max_depth) {
  return growth_of(history, max_depth);
}

WearRunReport run_wear(const WearRunOptions& o) {
  const Paths P{fs::path(o.out_dir), fs::path(o.out_dir) / "checkpoint"};
  Scenario s;
  wear::WearState st;
  results::CheckpointMeta meta;
  if (o.resume) {
    resume_checkpoint(P, o.out_dir, s, st, meta);
    return run_from(P, o, s, st, meta, st.step);
  }
  const std::string text = io::read_text_file(o.scenario);
  s = input::parse_scenario(text, o.scenario);
  validate_for_wear(s);
  start_checkpoint(P, o.out_dir, s, text, st, meta);
  return run_from(P, o, s, st, meta, -1);
}

std::string checkpoint_scenario_copy(const Scenario& s) {
  // resume reads the checkpoint's copy: it must give this scenario again, value for value
  const std::string text = results::scenario_toml(s);
  if (results::scenario_toml(input::parse_scenario(text, s.source)) != text)
    throw std::logic_error("wear: the scenario does not read back from its TOML copy");
  return text;
}

WearRunReport run_wear(const Scenario& s, const WearRunOptions& o) {
  if (o.resume || !o.scenario.empty())
    throw std::invalid_argument("run_wear(Scenario): a fresh run of the given scenario (no file, no resume)");
  validate_for_wear(s);
  const std::string text = checkpoint_scenario_copy(s);
  const Paths P{fs::path(o.out_dir), fs::path(o.out_dir) / "checkpoint"};
  wear::WearState st;
  results::CheckpointMeta meta;
  start_checkpoint(P, o.out_dir, s, text, st, meta);
  return run_from(P, o, s, st, meta, -1);
}

}  // namespace wheelset::study
