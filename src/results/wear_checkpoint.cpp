#include "wheelset/results/wear_checkpoint.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wheelset::results {

std::uint64_t fnv1a(std::string_view text) noexcept {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

namespace {

// version 3 adds the reprofilings (docs/model.md §19); a version-2 file has none
constexpr std::string_view magic = "wheelset-wear-checkpoint 3";
constexpr std::string_view magic_v2 = "wheelset-wear-checkpoint 2";

void put(std::string& out, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " %a", v);
  out += buf;
}

void line(std::string& out, std::string_view key, std::initializer_list<double> values) {
  out += key;
  for (double v : values) put(out, v);
  out += '\n';
}

void line(std::string& out, std::string_view key, const std::vector<double>& values) {
  out += key;
  out += ' ';
  out += std::to_string(values.size());
  for (double v : values) put(out, v);
  out += '\n';
}

void line(std::string& out, std::string_view key, long value) {
  out += key;
  out += ' ';
  out += std::to_string(value);
  out += '\n';
}

// The reprofilings of a version-3 checkpoint (each field one array, all of one length).
template <class Doubles, class Array, class Fail>
void read_reprofilings(wear::WearState& st, const Doubles& doubles, const Array& array, const Fail& fail) {
  const std::vector<double> machined = doubles("machined_mass");
  if (machined.size() != 2) fail("'machined_mass' must hold 2 numbers");
  st.machined_mass[0] = machined[0];
  st.machined_mass[1] = machined[1];
  const char* keys[] = {"step", "trigger", "distance", "interval", "worn_mass_L", "worn_mass_R",
                        "machined_mass_L", "machined_mass_R", "radius_after"};
  std::vector<std::vector<double>> field;
  for (const char* k : keys) {
    field.push_back(array(std::string("reprofiling_") + k));
    if (field.back().size() != field.front().size()) fail("reprofiling arrays of different lengths");
  }
  st.reprofilings.clear();
  for (std::size_t i = 0; i < field.front().size(); ++i) {
    wear::Reprofiling r;
    r.step = static_cast<long>(field[0][i]);
    const auto trigger = static_cast<wear::WearEnd>(static_cast<int>(field[1][i]));
    if (trigger != wear::WearEnd::LimitOor && trigger != wear::WearEnd::LimitHarmonic) fail("bad 'reprofiling_trigger'");
    r.trigger = trigger;
    r.distance = field[2][i];
    r.interval = field[3][i];
    r.worn_mass[0] = field[4][i];
    r.worn_mass[1] = field[5][i];
    r.machined_mass[0] = field[6][i];
    r.machined_mass[1] = field[7][i];
    r.radius_after = field[8][i];
    st.reprofilings.push_back(r);
  }
}

}  // namespace

std::string checkpoint_text(const wear::WearState& st, const CheckpointMeta& meta) {
  std::string o;
  o += magic;
  o += '\n';
  o += "source " + meta.source + "\n";
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, meta.scenario_hash);
  o += "scenario_hash " + std::string(hash) + "\n";
  line(o, "history_bytes", meta.history_bytes);
  line(o, "snapshot_bytes", meta.snapshot_bytes);
  line(o, "finished", meta.finished ? 1L : 0L);
  line(o, "step", st.step);
  line(o, "status", static_cast<long>(st.status));
  o += "end " + std::string(to_string(st.end)) + "\n";
  line(o, "limit_distance", {st.limit_distance});
  line(o, "distance", {st.distance});
  line(o, "revolutions", {st.revolutions});
  line(o, "state", {st.x[0], st.x[1], st.x[2], st.x[3], st.x[4], st.x[5]});
  // the Newton start's monodromy (docs/model.md §23), column-major; optional on reading
  line(o, "has_monodromy", st.has_monodromy ? 1L : 0L);
  line(o, "monodromy", std::vector<double>(st.monodromy.data(), st.monodromy.data() + st.monodromy.size()));
  line(o, "worn_mass", {st.worn_mass[0], st.worn_mass[1]});
  line(o, "work", {st.work[0], st.work[1]});
  line(o, "machined_mass", {st.machined_mass[0], st.machined_mass[1]});
  // one array per field of the reprofilings, in order
  std::vector<double> rp_step, rp_trigger, rp_distance, rp_interval, rp_worn_L, rp_worn_R, rp_cut_L, rp_cut_R, rp_radius;
  for (const wear::Reprofiling& r : st.reprofilings) {
    rp_step.push_back(static_cast<double>(r.step));
    rp_trigger.push_back(static_cast<double>(r.trigger));
    rp_distance.push_back(r.distance);
    rp_interval.push_back(r.interval);
    rp_worn_L.push_back(r.worn_mass[0]);
    rp_worn_R.push_back(r.worn_mass[1]);
    rp_cut_L.push_back(r.machined_mass[0]);
    rp_cut_R.push_back(r.machined_mass[1]);
    rp_radius.push_back(r.radius_after);
  }
  line(o, "reprofiling_step", rp_step);
  line(o, "reprofiling_trigger", rp_trigger);
  line(o, "reprofiling_distance", rp_distance);
  line(o, "reprofiling_interval", rp_interval);
  line(o, "reprofiling_worn_mass_L", rp_worn_L);
  line(o, "reprofiling_worn_mass_R", rp_worn_R);
  line(o, "reprofiling_machined_mass_L", rp_cut_L);
  line(o, "reprofiling_machined_mass_R", rp_cut_R);
  line(o, "reprofiling_radius_after", rp_radius);
  line(o, "first_work_distance", {st.first_work_distance});
  line(o, "last_work_distance", {st.last_work_distance});
  line(o, "last_step_revolutions", {st.last_step_revolutions});
  line(o, "last_max_dr", {st.last_max_dr});
  line(o, "snapshots", st.snapshots);
  const wear::SegmentWorkStatistics& s = st.stats;
  line(o, "stat_steps", s.steps);
  line(o, "stat_rejected", s.rejected_steps);
  line(o, "stat_events", s.flange_events);
  line(o, "stat_rhs", s.rhs_evaluations);
  line(o, "stat_revolutions", s.revolutions);
  line(o, "stat_max_abs_y", {s.max_abs_y});
  line(o, "stat_wheel_lift", s.wheel_lift ? 1L : 0L);
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    const std::string sd = side[j];
    line(o, "radius_" + sd, st.radius[static_cast<std::size_t>(j)]);
    line(o, "initial_radius_" + sd, st.initial_radius[static_cast<std::size_t>(j)]);
    line(o, "first_work_" + sd, st.first_work[static_cast<std::size_t>(j)]);
    line(o, "last_work_" + sd, st.last_work[static_cast<std::size_t>(j)]);
  }
  o += "end\n";  // a truncated file lacks this line
  return o;
}

void parse_checkpoint(std::string_view text, const std::string& where, wear::WearState& st, CheckpointMeta& meta) {
  auto fail = [&](const std::string& why) -> void {
    throw std::runtime_error(where + ": corrupt checkpoint: " + why);
  };
  std::map<std::string, std::string> kv;
  std::istringstream in{std::string(text)};
  std::string l;
  bool first = true, ended = false, version2 = false;
  while (std::getline(in, l)) {
    if (first) {
      if (l != magic && l != magic_v2) fail("not a wheelset wear checkpoint");
      version2 = l == magic_v2;
      first = false;
      continue;
    }
    if (l == "end") {
      ended = true;
      break;
    }
    const std::size_t sp = l.find(' ');
    if (sp == std::string::npos) fail("malformed line '" + l + "'");
    kv[l.substr(0, sp)] = l.substr(sp + 1);
  }
  if (!ended) fail("truncated");
  auto get = [&](const std::string& key) -> const std::string& {
    auto it = kv.find(key);
    if (it == kv.end()) fail("missing '" + key + "'");
    return it->second;
  };
  auto doubles = [&](const std::string& key) {
    std::vector<double> v;
    const std::string& s = get(key);
    const char* p = s.c_str();
    while (*p) {
      char* end = nullptr;
      const double d = std::strtod(p, &end);
      if (end == p) fail("bad number in '" + key + "'");
      v.push_back(d);
      p = end;
      while (*p == ' ') ++p;
    }
    return v;
  };
  auto integer = [&](const std::string& key) {
    const std::string& s = get(key);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0') fail("bad integer in '" + key + "'");
    return v;
  };
  auto scalar = [&](const std::string& key) {
    const std::vector<double> v = doubles(key);
    if (v.size() != 1) fail("'" + key + "' must hold one number");
    return v[0];
  };
  auto array = [&](const std::string& key) {
    std::vector<double> v = doubles(key);
    if (v.empty() || static_cast<double>(v.size() - 1) != v[0]) fail("bad length of '" + key + "'");
    v.erase(v.begin());
    return v;
  };
  meta.source = get("source");
  meta.scenario_hash = std::strtoull(get("scenario_hash").c_str(), nullptr, 16);
  meta.history_bytes = integer("history_bytes");
  meta.snapshot_bytes = integer("snapshot_bytes");
  meta.finished = integer("finished") != 0;
  st.step = integer("step");
  const long status = integer("status");
  if (status < 0 || status > static_cast<long>(wear::SimulationStatus::StepUnderflow)) fail("bad 'status'");
  st.status = static_cast<wear::SimulationStatus>(status);
  if (!wear::parse_wear_end(get("end"), st.end)) fail("bad 'end'");
  st.limit_distance = scalar("limit_distance");
  st.distance = scalar("distance");
  st.revolutions = scalar("revolutions");
  const std::vector<double> x = doubles("state");
  if (x.size() != 6) fail("'state' must hold 6 numbers");
  for (int i = 0; i < 6; ++i) st.x[i] = x[static_cast<std::size_t>(i)];
  if (kv.count("monodromy") != 0) {
    const std::vector<double> m = array("monodromy");
    if (m.size() != static_cast<std::size_t>(st.monodromy.size())) fail("'monodromy' must hold 36 numbers");
    std::copy(m.begin(), m.end(), st.monodromy.data());
    st.has_monodromy = integer("has_monodromy") != 0;
  }
  const std::vector<double> wm = doubles("worn_mass"), w = doubles("work");
  if (wm.size() != 2 || w.size() != 2) fail("'worn_mass' and 'work' must hold 2 numbers");
  for (int j = 0; j < 2; ++j) {
    st.worn_mass[j] = wm[static_cast<std::size_t>(j)];
    st.work[j] = w[static_cast<std::size_t>(j)];
  }
  if (!version2) read_reprofilings(st, doubles, array, fail);
  st.first_work_distance = scalar("first_work_distance");
  st.last_work_distance = scalar("last_work_distance");
  st.last_step_revolutions = scalar("last_step_revolutions");
  st.last_max_dr = scalar("last_max_dr");
  st.snapshots = integer("snapshots");
  wear::SegmentWorkStatistics& s = st.stats;
  s.steps = integer("stat_steps");
  s.rejected_steps = integer("stat_rejected");
  s.flange_events = integer("stat_events");
  s.rhs_evaluations = integer("stat_rhs");
  s.revolutions = integer("stat_revolutions");
  s.max_abs_y = scalar("stat_max_abs_y");
  s.wheel_lift = integer("stat_wheel_lift") != 0;
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    const std::string sd = side[j];
    const std::size_t jj = static_cast<std::size_t>(j);
    st.radius[jj] = array("radius_" + sd);
    st.initial_radius[jj] = array("initial_radius_" + sd);
    st.first_work[jj] = array("first_work_" + sd);
    st.last_work[jj] = array("last_work_" + sd);
  }
}

}  // namespace wheelset::results
