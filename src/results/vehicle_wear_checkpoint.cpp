// Checkpoint of a bogie's or a car's wear run (docs/wear.md §5).
#include "wheelset/results/vehicle_wear_checkpoint.hpp"

#include <cinttypes>
#include <cstdio>

#include "wheelset/results/checkpoint_format.hpp"
#include "wheelset/results/wear_checkpoint.hpp"

namespace wheelset::results {
namespace {

constexpr std::string_view magic = "wheelset-vehicle-wear-checkpoint 1";
constexpr const char* side[2] = {"L", "R"};

std::string key(const char* name, std::size_t i, int j) { return std::string(name) + "_" + std::to_string(i + 1) + "_" + side[j]; }
std::string key(const char* name, std::size_t i) { return std::string(name) + "_" + std::to_string(i + 1); }

// per wheelset and wheel pairs, as one array L1 R1 L2 R2 ...
std::vector<double> flatten(const std::vector<std::array<double, 2>>& v) {
  std::vector<double> out;
  for (const auto& a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}
std::vector<std::array<double, 2>> pairs(const CheckpointReader& r, const std::string& k, std::size_t n) {
  const std::vector<double> v = r.array(k);
  if (v.size() != 2 * n) r.fail("'" + k + "' must hold 2 numbers per wheelset");
  std::vector<std::array<double, 2>> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
}

void write_state(CheckpointWriter& w, const wear::VehicleWearState& st) {
  const std::size_t n = st.radius.size();
  w.integer("wheelsets", long(n));
  w.integer("step", st.step);
  w.values("distance", {st.distance});
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 2; ++j) {
      w.array(key("radius", i, j), st.radius[i][std::size_t(j)]);
      w.array(key("initial_radius", i, j), st.initial_radius[i][std::size_t(j)]);
      if (!st.first_work.empty()) w.array(key("first_work", i, j), st.first_work[i][std::size_t(j)]);
      if (!st.last_work.empty()) w.array(key("last_work", i, j), st.last_work[i][std::size_t(j)]);
    }
  w.integer("has_work", st.last_work.empty() ? 0L : 1L);
  w.array("state", std::vector<double>(st.x.data(), st.x.data() + st.x.size()));
  w.array("worn_mass", flatten(st.worn_mass));
  w.array("work", flatten(st.work));
  w.values("last_step_distance", {st.last_step_distance});
  w.values("last_max_dr", {st.last_max_dr});
  w.integer("snapshots", st.snapshots);
  w.integer("status", long(st.status));
  w.text("end", wear::to_string(st.end));
  w.values("limit_distance", {st.limit_distance});
  w.integer("limit_wheelset", st.limit_wheelset);
  write_segment_statistics(w, st.stats);
}

wear::VehicleWearState read_state(const CheckpointReader& r) {
  wear::VehicleWearState st;
  const long nw = r.integer("wheelsets");
  if (nw != 2 && nw != 4) r.fail("'wheelsets' must be 2 or 4");
  const std::size_t n = std::size_t(nw);
  st.step = r.integer("step");
  st.distance = r.scalar("distance");
  const bool has_work = r.integer("has_work") != 0;
  st.radius.resize(n);
  st.initial_radius.resize(n);
  if (has_work) {
    st.first_work.resize(n);
    st.last_work.resize(n);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 2; ++j) {
      st.radius[i][std::size_t(j)] = r.array(key("radius", i, j));
      st.initial_radius[i][std::size_t(j)] = r.array(key("initial_radius", i, j));
      if (has_work) {
        st.first_work[i][std::size_t(j)] = r.array(key("first_work", i, j));
        st.last_work[i][std::size_t(j)] = r.array(key("last_work", i, j));
      }
    }
  const std::vector<double> x = r.array("state");
  st.x = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()));
  st.worn_mass = pairs(r, "worn_mass", n);
  st.work = pairs(r, "work", n);
  st.last_step_distance = r.scalar("last_step_distance");
  st.last_max_dr = r.scalar("last_max_dr");
  st.snapshots = r.integer("snapshots");
  const long status = r.integer("status");
  if (status < 0 || status > long(wear::SimulationStatus::StepUnderflow)) r.fail("bad 'status'");
  st.status = wear::SimulationStatus(status);
  if (!wear::parse_wear_end(r.text("end"), st.end)) r.fail("bad 'end'");
  st.limit_distance = r.scalar("limit_distance");
  st.limit_wheelset = int(r.integer("limit_wheelset"));
  st.stats = read_segment_statistics(r);
  return st;
}

}  // namespace

std::string vehicle_wear_checkpoint_text(const VehicleWearCheckpoint& c) {
  CheckpointWriter w(magic);
  w.text("source", c.source);
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, c.scenario_hash);
  w.text("scenario_hash", hash);
  w.integer("finished", c.finished ? 1L : 0L);
  write_state(w, c.state);
  w.integer("history_rows", long(c.history.size()));
  for (std::size_t k = 0; k < c.history.size(); ++k) {
    const VehicleWearHistoryRow& h = c.history[k];
    w.integer(key("row_step", k), h.step);
    w.values(key("row_numbers", k), {h.distance, h.step_distance, h.max_dr_per_rev});
    w.array(key("row_worn_mass", k), flatten(h.worn_mass));
    w.array(key("row_mean_radius", k), flatten(h.mean_radius));
    w.array(key("row_oor_pp", k), flatten(h.oor_pp));
  }
  return std::move(w).finish();
}

VehicleWearCheckpoint parse_vehicle_wear_checkpoint(std::string_view text, const std::string& where) {
  const CheckpointReader r(text, {magic}, "wheelset vehicle wear checkpoint", where);
  VehicleWearCheckpoint c;
  c.source = r.text("source");
  c.scenario_hash = std::strtoull(r.text("scenario_hash").c_str(), nullptr, 16);
  c.finished = r.integer("finished") != 0;
  c.state = read_state(r);
  const long rows = r.integer("history_rows");
  if (rows < 1) r.fail("'history_rows' must be >= 1");
  const std::size_t n = c.state.radius.size();
  for (std::size_t k = 0; k < std::size_t(rows); ++k) {
    VehicleWearHistoryRow h;
    h.step = r.integer(key("row_step", k));
    const std::vector<double> v = r.values(key("row_numbers", k));
    if (v.size() != 3) r.fail("'" + key("row_numbers", k) + "' must hold 3 numbers");
    h.distance = v[0];
    h.step_distance = v[1];
    h.max_dr_per_rev = v[2];
    h.worn_mass = pairs(r, key("row_worn_mass", k), n);
    h.mean_radius = pairs(r, key("row_mean_radius", k), n);
    h.oor_pp = pairs(r, key("row_oor_pp", k), n);
    c.history.push_back(std::move(h));
  }
  return c;
}

}  // namespace wheelset::results
