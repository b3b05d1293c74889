#include "wheelset/results/wear_checkpoint.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wheelset/results/checkpoint_format.hpp"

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

// The reprofilings of a version-3 checkpoint (each field one array, all of one length).
void read_reprofilings(wear::WearState& st, const CheckpointReader& r) {
  const std::vector<double> machined = r.values("machined_mass");
  if (machined.size() != 2) r.fail("'machined_mass' must hold 2 numbers");
  st.machined_mass[0] = machined[0];
  st.machined_mass[1] = machined[1];
  const char* keys[] = {"step", "trigger", "distance", "interval", "worn_mass_L", "worn_mass_R",
                        "machined_mass_L", "machined_mass_R", "radius_after"};
  std::vector<std::vector<double>> field;
  for (const char* k : keys) {
    field.push_back(r.array(std::string("reprofiling_") + k));
    if (field.back().size() != field.front().size()) r.fail("reprofiling arrays of different lengths");
  }
  st.reprofilings.clear();
  for (std::size_t i = 0; i < field.front().size(); ++i) {
    wear::Reprofiling rp;
    rp.step = static_cast<long>(field[0][i]);
    const auto trigger = static_cast<wear::WearEnd>(static_cast<int>(field[1][i]));
    if (trigger != wear::WearEnd::LimitOor && trigger != wear::WearEnd::LimitHarmonic) r.fail("bad 'reprofiling_trigger'");
    rp.trigger = trigger;
    rp.distance = field[2][i];
    rp.interval = field[3][i];
    rp.worn_mass[0] = field[4][i];
    rp.worn_mass[1] = field[5][i];
    rp.machined_mass[0] = field[6][i];
    rp.machined_mass[1] = field[7][i];
    rp.radius_after = field[8][i];
    st.reprofilings.push_back(rp);
  }
}

}  // namespace

void write_segment_statistics(CheckpointWriter& w, const wear::SegmentWorkStatistics& s) {
  w.integer("stat_steps", s.steps);
  w.integer("stat_rejected", s.rejected_steps);
  w.integer("stat_events", s.flange_events);
  w.integer("stat_rhs", s.rhs_evaluations);
  w.integer("stat_revolutions", s.revolutions);
  w.values("stat_max_abs_y", {s.max_abs_y});
  w.integer("stat_wheel_lift", s.wheel_lift ? 1L : 0L);
}

wear::SegmentWorkStatistics read_segment_statistics(const CheckpointReader& r) {
  wear::SegmentWorkStatistics s;
  s.steps = r.integer("stat_steps");
  s.rejected_steps = r.integer("stat_rejected");
  s.flange_events = r.integer("stat_events");
  s.rhs_evaluations = r.integer("stat_rhs");
  s.revolutions = r.integer("stat_revolutions");
  s.max_abs_y = r.scalar("stat_max_abs_y");
  s.wheel_lift = r.integer("stat_wheel_lift") != 0;
  return s;
}

std::string checkpoint_text(const wear::WearState& st, const CheckpointMeta& meta) {
  CheckpointWriter o(magic);
  o.text("source", meta.source);
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, meta.scenario_hash);
  o.text("scenario_hash", hash);
  o.integer("history_bytes", meta.history_bytes);
  o.integer("snapshot_bytes", meta.snapshot_bytes);
  o.integer("finished", meta.finished ? 1L : 0L);
  o.integer("step", st.step);
  o.integer("status", static_cast<long>(st.status));
  o.text("end", to_string(st.end));
  o.values("limit_distance", {st.limit_distance});
  o.values("distance", {st.distance});
  o.values("revolutions", {st.revolutions});
  o.values("state", {st.x[0], st.x[1], st.x[2], st.x[3], st.x[4], st.x[5]});
  // the Newton start's monodromy (docs/model.md §23), column-major; optional on reading
  o.integer("has_monodromy", st.has_monodromy ? 1L : 0L);
  o.array("monodromy", std::vector<double>(st.monodromy.data(), st.monodromy.data() + st.monodromy.size()));
  o.values("worn_mass", {st.worn_mass[0], st.worn_mass[1]});
  o.values("work", {st.work[0], st.work[1]});
  o.values("machined_mass", {st.machined_mass[0], st.machined_mass[1]});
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
  o.array("reprofiling_step", rp_step);
  o.array("reprofiling_trigger", rp_trigger);
  o.array("reprofiling_distance", rp_distance);
  o.array("reprofiling_interval", rp_interval);
  o.array("reprofiling_worn_mass_L", rp_worn_L);
  o.array("reprofiling_worn_mass_R", rp_worn_R);
  o.array("reprofiling_machined_mass_L", rp_cut_L);
  o.array("reprofiling_machined_mass_R", rp_cut_R);
  o.array("reprofiling_radius_after", rp_radius);
  o.values("first_work_distance", {st.first_work_distance});
  o.values("last_work_distance", {st.last_work_distance});
  o.values("last_step_revolutions", {st.last_step_revolutions});
  o.values("last_max_dr", {st.last_max_dr});
  o.integer("snapshots", st.snapshots);
  write_segment_statistics(o, st.stats);
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    const std::string sd = side[j];
    o.array("radius_" + sd, st.radius[static_cast<std::size_t>(j)]);
    o.array("initial_radius_" + sd, st.initial_radius[static_cast<std::size_t>(j)]);
    o.array("first_work_" + sd, st.first_work[static_cast<std::size_t>(j)]);
    o.array("last_work_" + sd, st.last_work[static_cast<std::size_t>(j)]);
  }
  return std::move(o).finish();  // its "end" line: a truncated file lacks it
}

void parse_checkpoint(std::string_view text, const std::string& where, wear::WearState& st, CheckpointMeta& meta) {
  const CheckpointReader r(text, {magic, magic_v2}, "wheelset wear checkpoint", where);
  const bool version2 = r.magic() == magic_v2;
  meta.source = r.text("source");
  meta.scenario_hash = std::strtoull(r.text("scenario_hash").c_str(), nullptr, 16);
  meta.history_bytes = r.integer("history_bytes");
  meta.snapshot_bytes = r.integer("snapshot_bytes");
  meta.finished = r.integer("finished") != 0;
  st.step = r.integer("step");
  const long status = r.integer("status");
  if (status < 0 || status > static_cast<long>(wear::SimulationStatus::StepUnderflow)) r.fail("bad 'status'");
  st.status = static_cast<wear::SimulationStatus>(status);
  if (!wear::parse_wear_end(r.text("end"), st.end)) r.fail("bad 'end'");
  st.limit_distance = r.scalar("limit_distance");
  st.distance = r.scalar("distance");
  st.revolutions = r.scalar("revolutions");
  const std::vector<double> x = r.values("state");
  if (x.size() != 6) r.fail("'state' must hold 6 numbers");
  for (int i = 0; i < 6; ++i) st.x[i] = x[static_cast<std::size_t>(i)];
  if (r.has("monodromy")) {
    const std::vector<double> m = r.array("monodromy");
    if (m.size() != static_cast<std::size_t>(st.monodromy.size())) r.fail("'monodromy' must hold 36 numbers");
    std::copy(m.begin(), m.end(), st.monodromy.data());
    st.has_monodromy = r.integer("has_monodromy") != 0;
  }
  const std::vector<double> wm = r.values("worn_mass"), w = r.values("work");
  if (wm.size() != 2 || w.size() != 2) r.fail("'worn_mass' and 'work' must hold 2 numbers");
  for (int j = 0; j < 2; ++j) {
    st.worn_mass[j] = wm[static_cast<std::size_t>(j)];
    st.work[j] = w[static_cast<std::size_t>(j)];
  }
  if (!version2) read_reprofilings(st, r);
  st.first_work_distance = r.scalar("first_work_distance");
  st.last_work_distance = r.scalar("last_work_distance");
  st.last_step_revolutions = r.scalar("last_step_revolutions");
  st.last_max_dr = r.scalar("last_max_dr");
  st.snapshots = r.integer("snapshots");
  st.stats = read_segment_statistics(r);
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    const std::string sd = side[j];
    const std::size_t jj = static_cast<std::size_t>(j);
    st.radius[jj] = r.array("radius_" + sd);
    st.initial_radius[jj] = r.array("initial_radius_" + sd);
    st.first_work[jj] = r.array("first_work_" + sd);
    st.last_work[jj] = r.array("last_work_" + sd);
  }
}

}  // namespace wheelset::results
