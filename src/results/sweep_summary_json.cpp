#include "wheelset/results/unbalance.hpp"
#include "wheelset/results/sweep_summary_json.hpp"

#include "wheelset/analysis/early_decision.hpp"
#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/track_realisations_json.hpp"

namespace wheelset::results {

namespace {

using json = nlohmann::ordered_json;

json marks_json(const std::vector<SpeedMark>& marks) {
  json a = json::array();
  for (const SpeedMark& m : marks) a.push_back({{"speed", m.speed}, {"label", m.label}});
  return a;
}

void put_progress(json& j, const SweepProgress& p) {
  j["status"] = p.interrupted ? "interrupted" : "complete";
  if (!p.interrupted) return;
  json where = {{p.unit + "_done", p.done}, {p.unit + "_total", p.total}};
  if (!p.stage.empty()) where["stage"] = p.stage;
  j["interrupted"] = where;
}

}  // namespace

nlohmann::ordered_json map_summary_document(const MapSummary& s) {
  const sweeps::MapOptions& mo = s.options;
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  put_progress(j, s.progress);
  j["grid"] = {{"speeds", mo.speeds.size()}, {"speed_from", mo.speeds.front()}, {"speed_to", mo.speeds.back()},
               {"gpes", mo.gpes.size()},     {"gpe_from", mo.gpes.front()},     {"gpe_to", mo.gpes.back()},
               {"beta", mo.beta}};
  j["settle"] = mo.attractor.settle;
  j["window"] = mo.attractor.window;
  // the early decisions the runs were stopped by (docs/model.md §20); absent: every run
  // integrated its whole window (the file as it was before early decisions)
  if (mo.attractor.early_decisions) {
    json names = json::array();
    for (EarlyClass c : early_decisions_in_use(mo.attractor.early_rules)) names.push_back(to_string(c));
    j["early_decisions"] = names;
  }
  if (s.threads) j["threads"] = *s.threads;
  if (mo.refine_levels >= 0) {
    const std::size_t points = mo.speeds.size() * mo.gpes.size();
    j["refine"] = {{"levels", mo.refine_levels}, {"points_run", points - s.points_inferred},
                   {"points_inferred", s.points_inferred}};
  }
  j["limits"] = {{"YQ", sweeps::yq_limit}, {"SumY", s.sumy_limit}};
  if (mo.track_realisations.active()) j["track_realisations"] = track_realisations_json(mo.track_realisations, false);
  if (s.gpe_limits) {
    json jl = json::array();
    for (const sweeps::GpeLimit& g : *s.gpe_limits)
      jl.push_back({{"speed", g.speed}, {"gpe_limit", g.any ? json(g.gpe_limit) : json(nullptr)},
                    {"limited_by", to_string(g.limited_by)},
                    {"unbalance_limit_g_m", g.any ? json(unbalance_g_m(g.gpe_limit, s.m_w)) : json(nullptr)}});
    j["gpe_limit"] = jl;
    j["m_w"] = s.m_w;
  }
  if (s.marks) j["marks"] = marks_json(*s.marks);
  return j;
}

void write_map_summary_json(const std::string& path, const MapSummary& s) { io::write_json_file(path, map_summary_document(s)); }

nlohmann::ordered_json sweep_summary_document(const SweepSummary& s) {
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  put_progress(j, s.progress);
  j["section"] = s.forced ? "stroboscopic at the rotation period" : "ydot = 0, y > 0";
  j["settle"] = s.settle;
  j["window"] = s.window;
  if (s.branch) {
    const ContinuationResult& c = *s.branch;
    j["branch"] = {{"hopf_speed", c.v_hopf}, {"criticality", to_string(c.criticality)}, {"v_lim", c.v_lim},
                   {"fold_found", c.fold_found}, {"points", c.branch.size()}, {"message", c.message}};
  }
  if (s.parameters) j["input"] = parameters_json(*s.parameters);
  if (s.marks) j["marks"] = marks_json(*s.marks);
  return j;
}

void write_sweep_summary_json(const std::string& path, const SweepSummary& s) { io::write_json_file(path, sweep_summary_document(s)); }

std::vector<SpeedMark> read_speed_marks(const nlohmann::json& summary) {
  std::vector<SpeedMark> v;
  if (!summary.contains("marks") || !summary["marks"].is_array()) return v;
  for (const nlohmann::json& m : summary["marks"])
    if (m.contains("speed") && m["speed"].is_number()) v.push_back({m["speed"].get<double>(), m.value("label", "")});
  return v;
}

namespace {

json attractor_json(const sweeps::MapOptions& o, double sumy_limit, bool sampled = false) {
  json j = {{"settle", o.attractor.settle}, {"window", o.attractor.window},
            {"limits", {{"YQ", sweeps::yq_limit}, {"SumY", sumy_limit}}}};
  if (o.track_realisations.active()) j["track_realisations"] = track_realisations_json(o.track_realisations, sampled);
  return j;
}

}  // namespace

nlohmann::ordered_json tolerance_summary_document(const ToleranceSummary& s) {
  const sweeps::ToleranceOptions& o = s.options;
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  put_progress(j, s.progress);
  j["search"] = {{"speeds", o.speeds.size()},      {"gpe_max", o.gpe_max},
                 {"gpe_resolution", o.gpe_resolution}, {"beta_points", o.beta_points},
                 {"refine_levels", o.refine_levels}, {"reference_beta", o.reference_beta}};
  j["runs"] = attractor_json(o.point, s.sumy_limit);
  j["threads"] = s.threads;
  json a = json::array();
  for (const sweeps::ToleranceResult& r : s.results)
    a.push_back({{"speed", r.speed}, {"e_tol", r.any ? json(r.e_tol) : json(nullptr)}, {"worst_beta", r.worst_beta},
                 {"worst_case", to_string(r.worst_case)}, {"limited_by", to_string(r.limited_by)},
                 {"e_limit_reference_beta", r.any ? json(r.e_limit_reference_beta) : json(nullptr)},
                 {"unbalance_tol_g_m", r.any ? json(unbalance_g_m(r.e_tol, s.m_w)) : json(nullptr)},
                 {"unbalance_limit_reference_beta_g_m",
                  r.any ? json(unbalance_g_m(r.e_limit_reference_beta, s.m_w)) : json(nullptr)}});
  j["tolerance"] = a;
  j["m_w"] = s.m_w;
  return j;
}

void write_tolerance_summary_json(const std::string& path, const ToleranceSummary& s) { io::write_json_file(path, tolerance_summary_document(s)); }

nlohmann::ordered_json life_summary_document(const LifeSummary& s) {
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  put_progress(j, s.progress);
  if (s.vehicle != Vehicle::wheelset) j["vehicle"] = std::string(to_string(s.vehicle));
  j["speed"] = s.speed;
  j["grid"] = {{"gpe", s.gpes}, {"beta", s.betas}};
  j["limits"] = {{"limit_oor", s.limits.oor}, {"limit_harmonic", s.limits.harmonic},
                 {"limit_radius_loss", s.limits.radius_loss}, {"distance", s.distance}};
  // which wear loop the points ran, and for the life map's own what it costs in accuracy
  // (docs/wear.md §8)
  j["wear_loop"] = {{"newton_resettle", s.wear.newton_resettle}, {"n_rev", s.wear.n_rev},
                    {"resettle_revolutions", s.wear.resettle_revolutions},
                    {"settle_revolutions", s.wear.settle_revolutions},
                    {"chosen_by", s.life_wear_loop ? "the life map: the Newton start with n_rev = 1 "
                                                         "(docs/wear.md §8: distances to the limits within 1.2e-6 relative of "
                                                         "the [wear] defaults' on the 12 points measured)"
                                                       : "the scenario (or --exact)"}};
  const wear::LifePoint* shortest = nullptr;  // of the points that reached a limit
  std::size_t reached = 0;
  for (const wear::LifePoint& q : s.points) {
    if (!wear::is_reprofiling_limit(q.end)) continue;
    ++reached;
    if (shortest == nullptr || q.distance < shortest->distance) shortest = &q;
  }
  j["points_reaching_a_limit"] = reached;
  if (shortest != nullptr) {
    j["shortest"] = {{"gpe", shortest->gpe}, {"beta", shortest->beta}, {"end", wear::to_string(shortest->end)},
                     {"distance_km", shortest->distance / 1000.0}};
    if (s.vehicle != Vehicle::wheelset) j["shortest"]["limit_wheelset"] = shortest->limit_wheelset;
  } else
    j["shortest"] = nullptr;
  return j;
}

void write_life_summary_json(const std::string& path, const LifeSummary& s) { io::write_json_file(path, life_summary_document(s)); }

nlohmann::ordered_json monte_carlo_summary_document(const MonteCarloSummary& s) {
  const sweeps::MonteCarloOptions& o = s.options;
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}};
  put_progress(j, s.progress);
  j["monte_carlo"] = {{"samples", o.samples}, {"distribution", to_string(o.distribution)}, {"e_tol", o.e_tol},
                      {"sigma", o.sigma}, {"seed", o.seed}, {"beta", "uniform on [0, 2 pi)"},
                      {"interval", "Wilson score, 95 %"}, {"m_w", s.m_w},
                      {"unbalance_tol_g_m", unbalance_g_m(o.e_tol, s.m_w)},
                      {"sigma_unbalance_g_m", unbalance_g_m(o.sigma, s.m_w)}};
  j["runs"] = attractor_json(o.point, s.sumy_limit, true);
  j["threads"] = s.threads;
  json a = json::array();
  for (const sweeps::ViolationProbability& q : s.probability)
    a.push_back({{"speed", q.speed}, {"samples", q.samples}, {"violations", q.violations},
                 {"probability", q.probability.p}, {"wilson_lo", q.probability.lo}, {"wilson_hi", q.probability.hi}});
  j["violation_probability"] = a;
  return j;
}

void write_monte_carlo_summary_json(const std::string& path, const MonteCarloSummary& s) { io::write_json_file(path, monte_carlo_summary_document(s)); }

}  // namespace wheelset::results
