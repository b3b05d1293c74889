#include "wheelset/study/wear_run.hpp"
#include "wheelset/input/scenario_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "wheelset/results/atomic_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/wear_csv.hpp"
#include "wheelset/results/wear_checkpoint.hpp"
#include "wheelset/wear/initial_profile.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::wear {

namespace fs = std::filesystem;

namespace {

constexpr double rad2deg = 180.0 / std::numbers::pi;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read");
  return buf.str();
}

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
                              "summary.json"};

void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(e.path(), ec);
}

nlohmann::ordered_json profile_json(const std::vector<double>& r) {
  const ProfileStats a = analyse_profile(r);
  nlohmann::ordered_json amp = nlohmann::ordered_json::array(), ph = nlohmann::ordered_json::array();
  for (int h = 1; h <= harmonic_orders; ++h) {
    amp.push_back(a.amplitude[static_cast<std::size_t>(h)]);
    ph.push_back(a.phase[static_cast<std::size_t>(h)] * rad2deg);
  }
  return {{"mean_radius", a.mean}, {"oor_pp", a.oor_pp}, {"harmonic_amplitude", amp}, {"harmonic_phase_deg", ph}};
}

nlohmann::ordered_json summary_json(const Scenario& s, const WearState& st) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  j["status"] = to_string(st.status);
  j["distance_km"] = st.distance / 1000.0;
  j["requested_distance_km"] = s.wear.distance / 1000.0;
  j["revolutions"] = st.revolutions;
  j["wear_steps"] = st.step;
  const char* side[2] = {"L", "R"};
  nlohmann::ordered_json fin, ini;
  for (int w = 0; w < 2; ++w) {
    const std::size_t ww = static_cast<std::size_t>(w);
    nlohmann::ordered_json f = profile_json(st.radius[ww]);
    f["worn_mass"] = st.worn_mass[w];
    f["frictional_work"] = st.work[w];
    double depth = 0.0;
    for (std::size_t k = 0; k < st.radius[ww].size(); ++k)
      depth = std::max(depth, st.initial_radius[ww][k] - st.radius[ww][k]);
    f["max_wear_depth"] = depth;
    fin[side[w]] = f;
    ini[side[w]] = profile_json(st.initial_radius[ww]);
  }
  j["final"] = fin;
  j["initial"] = ini;
  const SegmentWorkStatistics& t = st.stats;
  j["statistics"] = {{"simulated_revolutions", t.revolutions}, {"integrator_steps", t.steps},
                     {"rejected_steps", t.rejected_steps},      {"flange_events", t.flange_events},
                     {"rhs_evaluations", t.rhs_evaluations},    {"max_abs_y", t.max_abs_y},
                     {"wheel_lift", t.wheel_lift}};
  const WearSettings& w = s.wear;
  j["wear_settings"] = {{"distance", w.distance},
                        {"max_depth_per_step", w.max_depth},
                        {"n_rev", w.n_rev},
                        {"settle_revolutions", w.settle_revolutions},
                        {"resettle_revolutions", w.resettle_revolutions},
                        {"output_interval", snapshot_interval(s)},
                        {"gpe_angle", w.gpe_angle},
                        {"radius_offset_L", w.radius_offset[0]},
                        {"radius_offset_R", w.radius_offset[1]},
                        {"profile_L", w.measured_profile[0]},
                        {"profile_R", w.measured_profile[1]}};
  j["parameters"] = io::parameters_json(s.parameters);
  j["speed"] = s.speed;
  j["derail_limit"] = s.derail_limit;
  nlohmann::ordered_json init;
  for (int i = 0; i < state_size; ++i) init[std::string(state_names[i])] = s.initial[i];
  j["initial_state"] = init;
  j["integrator"] = {{"method", to_string(s.integrator.method)}, {"dt", s.integrator.dt},
                     {"rtol", s.integrator.rtol},                {"atol", s.integrator.atol},
                     {"max_step", s.integrator.max_step},        {"adaptive", s.integrator.adaptive},
                     {"locate_events", s.integrator.locate_events}};
  j["units"] = "SI (m, kg, J, rad); distance_km in km";
  return j;
}

std::string summary_text(const Scenario& s, const WearState& st) { return summary_json(s, st).dump(2) + "\n"; }

// The summary of a run stopped by its progress callback: the results so far, and how to
// go on. The run resumed to its end replaces it.
std::string interrupted_summary_text(const Scenario& s, const WearState& st, const std::string& dir) {
  nlohmann::ordered_json j = summary_json(s, st);
  j["status"] = "interrupted";
  j["interrupted"] = {{"wear_steps_done", st.step}, {"resume", "wheelset wear --resume " + dir}};
  return j.dump(2) + "\n";
}

void write_results(const Paths& P, const Scenario& s, const WearState& st, const CheckpointMeta& meta) {
  const std::string hist = read_text(P.history()).substr(0, static_cast<std::size_t>(meta.history_bytes));
  const std::string snaps = read_text(P.snapshots()).substr(0, static_cast<std::size_t>(meta.snapshot_bytes));
  io::write_wear_history_csv(P.out("wear_history.csv"), hist);
  io::write_profile_snapshots_csv(P.out("profile_snapshots.csv"), snaps);
  io::write_profiles_csv(P.out("profiles.csv"), st);
  io::write_frictional_work_csv(P.out("frictional_work.csv"), st);
  io::write_file_atomically(P.out("summary.json"), summary_text(s, st));
}

}  // namespace

WearRunReport run_wear(const WearRunOptions& o) {
  Paths P{fs::path(o.out_dir), fs::path(o.out_dir) / "checkpoint"};
  Scenario s;
  WearState st;
  CheckpointMeta meta;
  WearRunReport rep;

  if (o.resume) {
    std::error_code ec;
    if (!fs::exists(P.state(), ec))
      throw ScenarioError(o.out_dir + ": no wear checkpoint to resume (checkpoint/state.txt is missing)");
    parse_checkpoint(read_text(P.state()), P.state(), st, meta);
    const std::string text = read_text(P.scenario());
    if (fnv1a(text) != meta.scenario_hash)
      throw ScenarioError(P.scenario() + ": does not match the checkpoint (edited?)");
    s = parse_scenario(text, meta.source);
    const int n = s.parameters.n_seg;
    for (int j = 0; j < 2; ++j)
      if (static_cast<int>(st.radius[static_cast<std::size_t>(j)].size()) != n)
        throw ScenarioError(P.state() + ": corrupt checkpoint: profile length differs from n_seg");
    remove_stale_temporaries(P.dir);
    remove_stale_temporaries(P.cp);
    rep.resumed_from_step = st.step;
  } else {
    const std::string text = read_text(o.scenario);
    s = parse_scenario(text, o.scenario);
    validate_for_wear(s);
    try {
      io::prepare_output_directory(o.out_dir);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(e.what());  // an --out that cannot be used is bad input, like a bad key
    }
    std::error_code ec;
    if (fs::exists(P.state(), ec)) {
      WearState old;
      CheckpointMeta old_meta;
      bool unfinished = true;
      try {
        parse_checkpoint(read_text(P.state()), P.state(), old, old_meta);
        unfinished = !old_meta.finished;
      } catch (const std::exception&) {
      }
      if (unfinished)
        throw ScenarioError(o.out_dir + ": holds an unfinished wear run; continue it with --resume " + o.out_dir +
                            " or choose another --out");
    }
    for (const char* f : result_files) fs::remove(P.out(f), ec);
    fs::remove_all(P.cp, ec);
    fs::create_directories(P.cp, ec);
    if (ec) throw std::runtime_error(P.cp.string() + ": cannot create: " + ec.message());
    st = initial_wear_state(s);
    io::write_file_atomically(P.scenario(), text);
    meta.source = o.scenario;
    meta.scenario_hash = fnv1a(text);
    {
      AppendLog hist(P.history(), 0);
      hist.sync();
      AppendLog snaps(P.snapshots(), 0);
      snaps.append(io::profile_snapshot_rows(st, 0.0));
      snaps.sync();
      meta.snapshot_bytes = snaps.length();
    }
    io::write_file_atomically(P.state(), checkpoint_text(st, meta));
  }
  rep.scenario_name = s.name;

  if (!meta.finished) {
    AppendLog hist(P.history(), meta.history_bytes);
    AppendLog snaps(P.snapshots(), meta.snapshot_bytes);
    while (!wear_finished(s, st)) {
      const WearStepResult r = wear_step(s, st);
      if (st.status == SimulationStatus::Ok) {
        hist.append(io::wear_history_row(st));
        if (r.on_snapshot) snaps.append(io::profile_snapshot_rows(st, st.distance));
        hist.sync();
        snaps.sync();
      }
      meta.history_bytes = hist.length();
      meta.snapshot_bytes = snaps.length();
      io::write_file_atomically(P.state(), checkpoint_text(st, meta));
      ++rep.steps_this_session;
      if (o.progress && !o.progress(st.distance, s.wear.distance) && !wear_finished(s, st)) {
        rep.interrupted = true;
        write_results(P, s, st, meta);  // what is finished, in the result files' own format
        io::write_file_atomically(P.out("summary.json"), interrupted_summary_text(s, st, o.out_dir));
        break;
      }
    }
    if (!rep.interrupted) {
      write_results(P, s, st, meta);
      meta.finished = true;
      io::write_file_atomically(P.state(), checkpoint_text(st, meta));
    }
  } else {
    write_results(P, s, st, meta);  // idempotent: the same bytes again
  }
  rep.status = st.status;
  rep.complete = meta.finished;
  rep.steps = st.step;
  rep.distance = st.distance;
  rep.state = std::move(st);
  return rep;
}

}  // namespace wheelset::wear
