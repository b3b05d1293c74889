// A stage of the paper's study beyond the paper: §2's wheelsets under a car (docs/model.md
// §29: Cooperrider's car body and bogie frames, the default of [car] and [bogie]) on the
// rigid model and the paper's cone, against the single wheelset of the tolerance stage. Per
// speed the tolerance over every phase of every wheel of §29.10, its candidates (the aligned
// phases of the single-wheel responses, and §16.1's grid of same_phase_candidates) judged as
// there, found with fewer points (min_over_candidates): e_tol is the smallest e_lim of the
// candidates, and a candidate admissible at the smallest e_lim found so far is not bisected
// (re-checked whenever that falls). Writes car/vehicle_tolerance.csv in the format of `wheelset tolerance` on a
// car (not the candidates' file: the candidates not bisected have a lower bound, not e_lim).
#include <algorithm>
#include <cmath>
#include <string>

#include "paper/stages.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/results/unbalance.hpp"
#include "wheelset/results/vehicle_tolerance_csv.hpp"
#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

namespace wheelset::paper {

namespace {

// The phases of the first grid of same_phase_candidates (0 and 180 deg): the rigid
// tolerance's grid is 5 or 9, but a car's candidates per phase are 1 + 4 (every wheelset,
// each alone) and each point is a car's.
int car_beta_points(const Context&) { return 2; }

bool stopped(const Context& c) { return c.stop_requested(); }

}  // namespace

sweeps::VehicleToleranceResult min_over_candidates(const Parameters& p, double speed,
                                                   const std::vector<sweeps::WheelPhases>& candidates,
                                                   const sweeps::ToleranceOptions& o, int& checks) {
  sweeps::VehicleToleranceResult r;
  r.speed = speed;
  r.any = true;
  r.candidates.resize(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) r.candidates[k].phases = candidates[k];
  const int threads = std::max(1, o.point.threads);
  checks = 0;
  // Rounds: `threads` of the open candidates bisected in full beside each other, then every
  // candidate not bisected assessed at the smallest e_lim so far, `best` (again whenever
  // `best` falls: admissibility is not monotone in e everywhere, a candidate admissible at a
  // larger e may fail at a smaller one, measured on §29.10's bogie at 100 m/s). `best` is a
  // point of the grid that every bisection ends on (the same halvings of [0, gpe_max]); a
  // candidate admissible there is set to e_lim = best (limited_by none, not bisected), one
  // that fails is bisected in a later round. It ends when every candidate not bisected is
  // admissible at the final `best`.
  std::vector<std::size_t> open(candidates.size());
  for (std::size_t k = 0; k < open.size(); ++k) open[k] = k;
  std::vector<char> bisected(candidates.size(), 0);
  std::vector<double> passed_at(candidates.size(), -1.0);  // the best each was last admissible at
  double best = o.gpe_max;
  while (!open.empty()) {
    const std::size_t now = std::min<std::size_t>(std::size_t(threads), open.size());
    sweeps::run_point_pool(now, threads, o.point.attractor.stop, [&](std::size_t i) {
      const int checked = r.candidates[open[i]].points;
      r.candidates[open[i]] = sweeps::vehicle_phase_limit(p, speed, candidates[open[i]], o);
      r.candidates[open[i]].points += checked;
      return true;
    });
    for (std::size_t i = 0; i < now; ++i) best = std::min(best, r.candidates[open[i]].e_lim), bisected[open[i]] = 1;
    if (o.point.attractor.stop != nullptr && o.point.attractor.stop->load()) break;
    std::vector<std::size_t> check;
    for (std::size_t k = 0; k < candidates.size(); ++k)
      if (!bisected[k] && passed_at[k] != best) check.push_back(k);
    std::vector<char> fails(check.size(), 1);
    sweeps::run_point_pool(best > 0.0 ? check.size() : 0, threads, o.point.attractor.stop, [&](std::size_t i) {
      sweeps::VehiclePhaseLimit& l = r.candidates[check[i]];
      const sweeps::MapPoint q = sweeps::assess_point(
          sweeps::with_wheel_phases(p, best, candidates[check[i]].phase, candidates[check[i]].loaded), speed, o.point);
      ++l.points;
      fails[i] = q.admissible ? 0 : 1;
      if (q.admissible) l.e_lim = best, l.limited_by = sweeps::LimitingCriterion::none;
      return true;
    });
    checks += best > 0.0 ? static_cast<int>(check.size()) : 0;
    open.clear();
    for (std::size_t i = 0; i < check.size(); ++i)
      if (fails[i] || best <= 0.0) open.push_back(check[i]);
      else passed_at[check[i]] = best;
  }
  // the smallest e_lim; on a tie a bisected candidate (whose criterion is known) first
  const auto full = [](const sweeps::VehiclePhaseLimit& l) { return l.limited_by != sweeps::LimitingCriterion::none; };
  const auto worst = std::min_element(r.candidates.begin(), r.candidates.end(),
                                      [&](const sweeps::VehiclePhaseLimit& a, const sweeps::VehiclePhaseLimit& b) {
                                        return a.e_lim < b.e_lim || (a.e_lim == b.e_lim && full(a) && !full(b));
                                      });
  r.e_tol = worst->e_lim;
  r.next_gpe = worst->next_gpe;
  r.limited_by = worst->limited_by;
  r.worst = worst->phases;
  for (const sweeps::VehiclePhaseLimit& l : r.candidates) r.points += l.points;
  return r;
}

bool run_car(Context& c, CarStage& r) {
  const int stage = car_stage;
  c.progress(stage, "the car", 0.0);
  const fs::path d = c.out / dir_car;
  fresh_dir(d);
  Parameters p = with_gpe(c.p0, 0.0, 0.0);
  p.vehicle.vehicle = Vehicle::car;
  r.lin = vehicle_linear_critical_speed(p, p.vehicle, vcr_scan_from, vcr_scan_to, vcr_scan_points, vcr_tolerance);
  sweeps::ToleranceOptions& t = r.search;
  t = paper_tolerance_search(c);
  t.beta_points = car_beta_points(c);
  // the quick study's runs in both (short_settle): a car's point costs four wheelsets' and more
  t.point.attractor.settle = short_settle, t.point.attractor.window = short_window;
  t.speeds.assign(tolerance_named_speeds.begin(), tolerance_named_speeds.end());
  const int n = wheelset_count(p.vehicle.vehicle);
  json allowable = json::array();
  for (std::size_t k = 0; k < t.speeds.size(); ++k) {
    const double v = t.speeds[k];
    c.progress(stage, "the car at " + g(v, 4) + " m/s", double(k) / double(t.speeds.size()));
    const std::vector<double> zero_phase(std::size_t(2 * n), 0.0);
    const sweeps::MapPoint zero = sweeps::assess_point(sweeps::with_wheel_phases(p, 0.0, zero_phase), v, t.point);
    if (stopped(c)) return false;
    sweeps::VehicleToleranceResult x;
    int checks = 0;
    if (!zero.admissible) {
      x.speed = v;
      x.limited_by = sweeps::limiting_criterion(zero);
    } else {
      const sweeps::SingleWheelResponses resp = sweeps::single_wheel_responses(p, v, t.point, car_probe_gpe);
      std::vector<sweeps::WheelPhases> candidates = sweeps::worst_phase_candidates(resp);
      for (sweeps::WheelPhases& w : sweeps::same_phase_candidates(n, t.beta_points)) candidates.push_back(std::move(w));
      x = min_over_candidates(p, v, candidates, t, checks);
      if (stopped(c)) return false;
    }
    x.points += 1;
    allowable.push_back({{"speed", v},
                         {"any", x.any},
                         {"e_tol", x.any ? json(x.e_tol) : json(nullptr)},
                         {"unbalance_tol_g_m", x.any ? json(results::unbalance_g_m(x.e_tol, p.m_w)) : json(nullptr)},
                         {"limited_by", to_string(x.limited_by)},
                         {"worst_output", x.worst.aligned_output},
                         {"candidates", x.candidates.size()},
                         {"checked_at_best", checks},
                         {"points", x.points}});
    r.tolerance.push_back(std::move(x));
  }
  results::write_vehicle_tolerance_csv((d / "vehicle_tolerance.csv").string(), r.tolerance, n, p.m_w);
  c.numbers["car"] = {{"vehicle", "car: Cooperrider's body and bogie frames (docs/model.md §29.4), §2's wheelsets"},
                      {"units", "SI: m, m/s, Hz"},
                      {"v_cr", r.lin.found ? json(r.lin.v_cr) : json(nullptr)},
                      {"hunting_frequency_hz", r.lin.found ? json(r.lin.frequency_hz) : json(nullptr)},
                      {"moves_most", r.lin.moves_most},
                      {"gpe_resolution", t.gpe_resolution},
                      {"beta_points", t.beta_points},
                      {"probe_gpe", car_probe_gpe},
                      {"settle", t.point.attractor.settle},
                      {"window", t.point.attractor.window},
                      {"allowable", allowable}};
  return true;
}

}  // namespace wheelset::paper
