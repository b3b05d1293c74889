#include "wheelset/results/wear_summary_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::results {

namespace {

using ojson = nlohmann::ordered_json;
constexpr double rad2deg = 180.0 / std::numbers::pi;

ojson profile_json(const std::vector<double>& r) {
  const wear::ProfileStats a = wear::analyse_profile(r);
  ojson amp = ojson::array(), ph = ojson::array();
  for (int h = 1; h <= wear::harmonic_orders; ++h) {
    amp.push_back(a.amplitude[static_cast<std::size_t>(h)]);
    ph.push_back(a.phase[static_cast<std::size_t>(h)] * rad2deg);
  }
  return {{"mean_radius", a.mean}, {"oor_pp", a.oor_pp}, {"harmonic_amplitude", amp}, {"harmonic_phase_deg", ph}};
}

ojson profiles_json(const wear::WearState& st, bool final_profiles) {
  const char* side[2] = {"L", "R"};
  ojson out;
  for (int w = 0; w < 2; ++w) {
    const std::size_t ww = static_cast<std::size_t>(w);
    if (!final_profiles) {
      out[side[w]] = profile_json(st.initial_radius[ww]);
      continue;
    }
    ojson f = profile_json(st.radius[ww]);
    f["worn_mass"] = st.worn_mass[w];
    f["frictional_work"] = st.work[w];
    double depth = 0.0;
    for (std::size_t k = 0; k < st.radius[ww].size(); ++k) depth = std::max(depth, st.initial_radius[ww][k] - st.radius[ww][k]);
    f["max_wear_depth"] = depth;
    out[side[w]] = f;
  }
  return out;
}

ojson growth_json(const std::vector<GrowthRow>& growth, double& onset) {
  ojson out = ojson::array();
  onset = std::numeric_limits<double>::quiet_NaN();
  for (const GrowthRow& g : growth) {
    const wear::GrowthFit& f = g.fit;
    out.push_back({{"wheel", g.wheel == 0 ? "L" : "R"},
                   {"order", g.order},
                   {"model", wear::to_string(f.model)},
                   {"growth_rate", f.growth_rate},
                   {"doubling_distance_km", f.doubling_distance_km},
                   {"runaway_onset_km", f.runaway_onset_km}});
    if (g.order == 0 && (std::isnan(onset) || f.runaway_onset_km < onset)) onset = f.runaway_onset_km;
  }
  return out;
}

// The reprofiling cycles (docs/model.md §19): how many, the mean distance between them, the
// mass cut on the lathe, and the life: the distance at which the wheel was worn out.
ojson reprofiling_json(const Scenario& s, const wear::WearState& st) {
  const std::size_t n = st.reprofilings.size();
  const bool worn_out = s.wear.reprofile && st.end == wear::WearEnd::LimitRadiusLoss;
  ojson j = {{"enabled", s.wear.reprofile}, {"reprofilings", n}};
  j["mean_interval_km"] = n > 0 ? ojson(st.reprofilings.back().distance / 1000.0 / static_cast<double>(n)) : ojson(nullptr);
  j["life_km"] = worn_out ? ojson(st.distance / 1000.0) : ojson(nullptr);
  j["machined_mass"] = {{"L", st.machined_mass[0]}, {"R", st.machined_mass[1]}};
  return j;
}

}  // namespace

nlohmann::ordered_json wear_summary_document(const Scenario& s, const wear::WearState& st,
                                             const std::optional<std::string>& resume_dir,
                                             const std::vector<GrowthRow>& growth) {
  ojson j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  // a limit or the validity guard names the end; otherwise the simulation's status ("ok")
  const bool named_end = wear::is_reprofiling_limit(st.end) || wear::is_validity_guard(st.end);
  j["status"] = resume_dir ? "interrupted" : named_end ? wear::to_string(st.end) : to_string(st.status);
  j["end"] = wear::to_string(st.end);
  j["end_message"] = wear::describe(st.end);
  if (wear::is_reprofiling_limit(st.end) || st.end == wear::WearEnd::GuardOor)
    j["limit_distance_km"] = st.limit_distance / 1000.0;
  else
    j["limit_distance_km"] = nullptr;
  j["distance_km"] = st.distance / 1000.0;
  j["requested_distance_km"] = s.wear.distance / 1000.0;
  j["revolutions"] = st.revolutions;
  j["wear_steps"] = st.step;
  j["reprofiling"] = reprofiling_json(s, st);
  j["final"] = profiles_json(st, true);
  j["initial"] = profiles_json(st, false);
  const wear::SegmentWorkStatistics& t = st.stats;
  j["statistics"] = {{"simulated_revolutions", t.revolutions}, {"integrator_steps", t.steps},
                     {"rejected_steps", t.rejected_steps},      {"flange_events", t.flange_events},
                     {"rhs_evaluations", t.rhs_evaluations},    {"max_abs_y", t.max_abs_y},
                     {"wheel_lift", t.wheel_lift}};
  double onset = 0.0;
  j["growth"] = growth_json(growth, onset);
  j["runaway_onset_km"] = onset;  // NaN is written as null
  j["runaway_threshold_per_km"] = wear::runaway_rate();
  j["snapshot_interval"] = wear::snapshot_interval(s);  // [m]: wear.output_interval resolved
  j["input"] = scenario_json(s, wear_run_sections());
  j["units"] = "SI (m, kg, J, rad); distance_km in km";
  if (resume_dir) j["interrupted"] = {{"wear_steps_done", st.step}, {"resume", "wheelset wear --resume " + *resume_dir}};
  return j;
}

void write_wear_summary_json(const std::string& path, const Scenario& s, const wear::WearState& st,
                             const std::optional<std::string>& resume_dir, const std::vector<GrowthRow>& growth) {
  io::write_json_file(path, wear_summary_document(s, st, resume_dir, growth));
}

namespace {

WearProfileSummary profile_of(const nlohmann::json& j) {
  WearProfileSummary p;
  p.mean_radius = io::number_or_nan(j, "mean_radius");
  p.oor_pp = io::number_or_nan(j, "oor_pp");
  p.harmonic_amplitude = j.at("harmonic_amplitude").get<std::vector<double>>();
  p.harmonic_phase_deg = j.at("harmonic_phase_deg").get<std::vector<double>>();
  p.worn_mass = io::number_or_nan(j, "worn_mass");
  p.frictional_work = io::number_or_nan(j, "frictional_work");
  p.max_wear_depth = io::number_or_nan(j, "max_wear_depth");
  return p;
}

void read_input(const nlohmann::json& j, Scenario& s) {
  Scenario start;
  start.source = j.at("scenario").at("source").get<std::string>();
  start.name = j.at("scenario").at("name").get<std::string>();
  start.description = j.at("scenario").at("description").get<std::string>();
  s = scenario_from_json(j.at("input"), std::move(start));
}

}  // namespace

WearSummaryFile read_wear_summary_json(const std::string& path) {
  const nlohmann::json j = io::read_json_file(path);
  WearSummaryFile f;
  try {
    read_input(j, f.scenario);
    f.status = j.at("status").get<std::string>();
    if (!wear::parse_wear_end(j.at("end").get<std::string>(), f.end))
      throw std::runtime_error(path + ": not a wear summary: unknown end '" + j.at("end").get<std::string>() + "'");
    f.limit_distance_km = io::number_or_nan(j, "limit_distance_km");
    f.runaway_onset_km = io::number_or_nan(j, "runaway_onset_km");
    if (j.contains("interrupted")) f.wear_steps_done = j.at("interrupted").at("wear_steps_done").get<long>();
    f.distance_km = io::number_or_nan(j, "distance_km");
    f.requested_distance_km = io::number_or_nan(j, "requested_distance_km");
    f.revolutions = io::number_or_nan(j, "revolutions");
    f.wear_steps = j.at("wear_steps").get<long>();
    // summaries written before the reprofiling cycles have no "reprofiling"
    const nlohmann::json rp = j.contains("reprofiling") ? j.at("reprofiling") : nlohmann::json::object();
    f.reprofilings = rp.contains("reprofilings") ? rp.at("reprofilings").get<long>() : 0;
    f.life_km = io::number_or_nan(rp, "life_km");
    const char* side[2] = {"L", "R"};
    for (int w = 0; w < 2; ++w) {
      f.final_profile[w] = profile_of(j.at("final").at(side[w]));
      f.initial_profile[w] = profile_of(j.at("initial").at(side[w]));
    }
    const nlohmann::json& t = j.at("statistics");
    f.statistics.revolutions = t.at("simulated_revolutions").get<long>();
    f.statistics.steps = t.at("integrator_steps").get<long>();
    f.statistics.rejected_steps = t.at("rejected_steps").get<long>();
    f.statistics.flange_events = t.at("flange_events").get<long>();
    f.statistics.rhs_evaluations = t.at("rhs_evaluations").get<long>();
    f.statistics.max_abs_y = io::number_or_nan(t, "max_abs_y");
    f.statistics.wheel_lift = t.at("wheel_lift").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a wear summary: " + e.what());
  }
  return f;
}

}  // namespace wheelset::results
