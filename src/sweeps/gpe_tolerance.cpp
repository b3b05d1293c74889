#include "wheelset/sweeps/gpe_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wheelset/sweeps/gpe_bisection.hpp"
#include "wheelset/sweeps/guided_phase_limit.hpp"
#include "wheelset/sweeps/lane_blocks.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"

namespace wheelset::sweeps {

Parameters tolerance_parameters(const Parameters& p0, double e, double beta, WorstCase w) {
  Parameters p = p0;
  p.e_L = e;
  p.e_R = w == WorstCase::both_wheels ? e : 0.0;
  p.beta = w == WorstCase::both_wheels ? beta : 0.0;
  return p;
}

double fold_phase(double beta) {
  double b = std::fmod(beta, 2.0 * std::numbers::pi);
  if (b < 0.0) b += 2.0 * std::numbers::pi;
  return b > std::numbers::pi ? 2.0 * std::numbers::pi - b : b;
}

namespace {

// Phase searches (one bisection each) finished over all stages, for the progress callback;
// the expected total counts two refinement searches per level and speed.
struct ToleranceProgress {
  const PointProgress& callback;
  std::size_t total;
  std::atomic<std::size_t> done{0};
  void advance() {
    const std::size_t d = done.fetch_add(1) + 1;
    if (callback) callback(std::min(d, total), total);
  }
};

MapPoint tolerance_point(const Parameters& p0, double speed, double e, double beta, WorstCase w,
                         const ToleranceOptions& o) {
  return assess_point(tolerance_parameters(p0, e, beta, w), speed, o.point);
}

// The bisection of one phase limit (sweeps/gpe_bisection.hpp) at the phase beta.
class PhaseBisection {
 public:
  PhaseBisection(double beta, WorstCase w, const ToleranceOptions& o)
      : beta_(beta), worst_case_(w), bisection_(o.gpe_max, o.gpe_resolution) {}
  std::optional<double> trial() const { return bisection_.trial(); }
  void record(const MapPoint& q) { bisection_.record(q); }
  PhaseLimit limit() const {
    const BisectedLimit g = bisection_.limit();
    return PhaseLimit{beta_, worst_case_, g.e_lim, g.next_gpe, g.limited_by, g.points};
  }

 private:
  double beta_;
  WorstCase worst_case_;
  GpeBisection bisection_;
};

// Whether the reference phase is a point of the first grid (else it is searched besides).
bool reference_on_grid(const ToleranceOptions& o, double spacing) {
  return std::abs(std::remainder(fold_phase(o.reference_beta), spacing)) < 1e-12;
}

struct PhaseTask {
  std::size_t speed_index;
  double beta;
  WorstCase worst_case;
};

// The phases not yet searched at a speed next to the current worst one, half a spacing away.
void add_refinement(const std::vector<PhaseLimit>& done, double spacing, std::size_t speed_index,
                    std::vector<PhaseTask>& tasks) {
  const PhaseLimit* worst = nullptr;
  for (const PhaseLimit& l : done)
    if (l.worst_case == WorstCase::both_wheels && (worst == nullptr || l.e_lim < worst->e_lim)) worst = &l;
  if (worst == nullptr) return;
  for (double beta : {worst->beta - 0.5 * spacing, worst->beta + 0.5 * spacing}) {
    if (beta < 0.0 || beta > std::numbers::pi) continue;
    const bool present = std::any_of(done.begin(), done.end(), [&](const PhaseLimit& l) {
      return l.worst_case == WorstCase::both_wheels && std::abs(l.beta - beta) < 1e-12;
    });  // the reference phase may already sit there
    if (!present) tasks.push_back({speed_index, beta, WorstCase::both_wheels});
  }
}

// The searches of the tasks `index` side by side in SIMD lanes
// (sweeps/point_searches_in_lanes.hpp); limits[k] stays empty where a point was stopped.
// guided: each search is guided_phase_limit's (the guided points, then the bisection where
// they contradict §16.1's assumption, its points counted after them), else the bisection.
void phase_limits_in_lanes(const Parameters& p, const ToleranceOptions& o, const std::vector<PhaseTask>& tasks,
                           const std::vector<ToleranceResult>& results, const std::vector<std::size_t>& index,
                           bool guided, std::vector<std::optional<PhaseLimit>>& limits) {
  std::vector<PhaseBisection> searches;
  std::vector<std::optional<GuidedLimitSearch>> guides(index.size());
  for (std::size_t k = 0; k < index.size(); ++k) {
    const PhaseTask& t = tasks[index[k]];
    searches.emplace_back(t.beta, t.worst_case, o);
    if (guided)
      guides[k].emplace(o, linear_unloading_gpe(p, results[t.speed_index].speed, t.beta, t.worst_case));
  }
  std::vector<char> stopped(index.size(), 0);
  std::vector<int> guided_points(index.size(), 0);  // of a guided search that gave way to the bisection
  run_point_searches_in_lanes(index.size(), [&](std::size_t k, const MapPoint* last) -> std::optional<PointTrial> {
    const PhaseTask& t = tasks[index[k]];
    if (last != nullptr && last->map_class == MapClass::not_computed) {
      stopped[k] = 1;
      return std::nullopt;
    }
    std::optional<GuidedLimitSearch>& g = guides[k];
    if (g) {
      if (last != nullptr) g->record(guided_trial(*last));
      if (const std::optional<double> e = g->next())
        return PointTrial{tolerance_parameters(p, *e, t.beta, t.worst_case), results[t.speed_index].speed};
      if (g->result()) return std::nullopt;  // found
      guided_points[k] = g->points();
      g.reset();  // contradicted: the bisection from its start
      last = nullptr;
    }
    if (last != nullptr) searches[k].record(*last);
    const std::optional<double> e = searches[k].trial();
    if (!e) return std::nullopt;
    return PointTrial{tolerance_parameters(p, *e, t.beta, t.worst_case), results[t.speed_index].speed};
  }, o.point);
  for (std::size_t k = 0; k < index.size(); ++k) {
    if (stopped[k]) continue;
    if (guides[k]) {
      PhaseLimit l = *guides[k]->result();
      l.beta = tasks[index[k]].beta;
      l.worst_case = tasks[index[k]].worst_case;
      limits[k] = l;
    } else {
      limits[k] = searches[k].limit();
      limits[k]->points += guided_points[k];
    }
  }
}

// Runs the tasks as one batch of the runner, in SIMD lanes if `lanes`; appends each finished
// limit to its speed. Returns false if stopped.
// guided: each bisection steered by the unloading (guided_phase_limit), on either path.
bool run_phase_tasks(const Parameters& p, const ToleranceOptions& o, bool lanes, bool guided,
                     const std::vector<PhaseTask>& tasks, std::vector<ToleranceResult>& results,
                     PointRunner<PhaseLimit>& runner, ToleranceProgress& progress) {
  // at least 8 bisections a block (16 runs queued for 8 lanes, so that few lanes idle while
  // a bisection waits for its last point's runs; docs/performance.md), at most 16 (32 runs)
  std::optional<LaneBlocks<PhaseLimit>> blocks;
  if (lanes)
    blocks.emplace(tasks.size(), o.point.threads, lane_block_points(tasks.size(), o.point.threads, 8, 16),
                   [&](const std::vector<std::size_t>& index, std::vector<std::optional<PhaseLimit>>& limits) {
                     phase_limits_in_lanes(p, o, tasks, results, index, guided, limits);
                   });
  std::vector<std::optional<PhaseLimit>> limits;
  runner.run(tasks.size(), [&](std::size_t i) -> std::optional<PhaseLimit> {
    if (blocks) return blocks->point(i);
    bool stopped = false;
    const double v = results[tasks[i].speed_index].speed;
    PhaseLimit l = guided ? guided_phase_limit(p, v, tasks[i].beta, tasks[i].worst_case, o, stopped)
                          : phase_limit(p, v, tasks[i].beta, tasks[i].worst_case, o, stopped);
    if (stopped) return std::nullopt;
    return l;
  }, limits, [&](std::size_t, std::size_t) { progress.advance(); });
  bool all = true;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (!limits[i]) {
      all = false;
      continue;
    }
    results[tasks[i].speed_index].phases.push_back(*limits[i]);
  }
  return all;
}

// The record of the point e = 0 of a speed: its criterion ("" if admissible); std::nullopt
// if it was stopped.
std::optional<PhaseLimit> zero_gpe_record(const MapPoint& q) {
  if (q.map_class == MapClass::not_computed) return std::nullopt;
  PhaseLimit l;
  l.limited_by = limiting_criterion(q);
  l.points = 1;
  return l;
}

// The first batch: the wheelset without eccentricity at each speed (where it is not
// admissible, no GPE is). Returns the number of speeds finished.
std::size_t run_zero_gpe_points(const Parameters& p, const ToleranceOptions& o, bool lanes,
                                PointRunner<PhaseLimit>& runner, std::vector<std::optional<PhaseLimit>>& at_zero) {
  const Parameters centred = tolerance_parameters(p, 0.0, 0.0, WorstCase::both_wheels);
  std::optional<LaneBlocks<PhaseLimit>> blocks;
  if (lanes)
    blocks.emplace(o.speeds.size(), o.point.threads, lane_block_points(o.speeds.size(), o.point.threads, 1, 32),
                   [&](const std::vector<std::size_t>& index, std::vector<std::optional<PhaseLimit>>& records) {
                     std::vector<PointTrial> points;
                     for (std::size_t i : index) points.push_back({centred, o.speeds[i]});
                     const std::vector<MapPoint> q = assess_points_in_lanes(points, o.point);
                     for (std::size_t k = 0; k < index.size(); ++k) records[k] = zero_gpe_record(q[k]);
                   });
  return runner.run(o.speeds.size(), [&](std::size_t i) -> std::optional<PhaseLimit> {
    if (blocks) return blocks->point(i);
    return zero_gpe_record(assess_point(centred, o.speeds[i], o.point));
  }, at_zero, {});
}

void summarise(ToleranceResult& r, const ToleranceOptions& o) {
  std::stable_sort(r.phases.begin(), r.phases.end(), [](const PhaseLimit& a, const PhaseLimit& b) {
    if (a.worst_case != b.worst_case) return a.worst_case == WorstCase::both_wheels;
    return a.beta < b.beta;
  });
  const PhaseLimit* worst = nullptr;
  for (const PhaseLimit& l : r.phases) {
    r.points += l.points;
    if (worst == nullptr || l.e_lim < worst->e_lim) worst = &l;
    if (l.worst_case == WorstCase::both_wheels && std::abs(l.beta - fold_phase(o.reference_beta)) < 1e-12)
      r.e_limit_reference_beta = l.e_lim;
  }
  if (worst == nullptr) return;
  r.e_tol = worst->e_lim;
  r.worst_beta = worst->beta;
  r.worst_case = worst->worst_case;
  r.next_gpe = worst->next_gpe;
  r.limited_by = worst->limited_by;
}

}  // namespace

PhaseLimit phase_limit(const Parameters& p, double speed, double beta, WorstCase worst_case,
                       const ToleranceOptions& o, bool& stopped) {
  PhaseBisection search(beta, worst_case, o);
  stopped = false;
  while (const std::optional<double> e = search.trial()) {
    const MapPoint q = tolerance_point(p, speed, *e, beta, worst_case, o);
    if (q.map_class == MapClass::not_computed) return stopped = true, search.limit();
    search.record(q);
  }
  return search.limit();
}

namespace {

std::vector<ToleranceResult> tolerance_search(const Parameters& p, const ToleranceOptions& o,
                                              const PointProgress& progress, PointRunner<PhaseLimit>* runner,
                                              bool guided) {
  if (!(o.gpe_max > 0.0)) throw std::invalid_argument("gpe_max must be > 0");
  if (!(o.gpe_resolution > 0.0) || !(o.gpe_resolution < o.gpe_max))
    throw std::invalid_argument("gpe_resolution must be > 0 and below gpe_max");
  if (o.beta_points < 2) throw std::invalid_argument("beta_points must be >= 2");
  if (o.refine_levels < 0) throw std::invalid_argument("refine_levels must be >= 0");
  if (p.vehicle.vehicle != Vehicle::wheelset)  // one wheelset's phase; a vehicle's: sweeps/vehicle_tolerance.hpp
    throw std::invalid_argument("model.vehicle: the phase search of docs/model.md §16.1 is one wheelset's; a bogie or "
                                "a car searches every phase of every wheel (vehicle_gpe_tolerance, §29.10)");
  ThreadPointRunner<PhaseLimit> threads(o.point.threads, o.point.attractor.stop);
  PointRunner<PhaseLimit>& points = runner != nullptr ? *runner : threads;
  const std::size_t ns = o.speeds.size();
  std::vector<ToleranceResult> results(ns);
  const bool lanes = ns > 0 && sweep_uses_lanes(p, o.speeds[0], o.point);
  std::vector<std::optional<PhaseLimit>> at_zero;
  const std::size_t zero_done = run_zero_gpe_points(p, o, lanes, points, at_zero);
  const double reference = fold_phase(o.reference_beta);
  ToleranceProgress tracker{progress, ns * static_cast<std::size_t>(o.beta_points + 2 + 2 * o.refine_levels)};
  std::vector<PhaseTask> tasks;
  const double spacing = std::numbers::pi / (o.beta_points - 1);
  for (std::size_t i = 0; i < ns; ++i) {
    ToleranceResult& r = results[i];
    r.speed = o.speeds[i];
    r.reference_beta = o.reference_beta;
    r.points = 1;
    if (!at_zero[i]) continue;  // stopped: the search answers nothing
    r.any = at_zero[i]->limited_by == LimitingCriterion::none;
    if (!r.any) {
      r.limited_by = at_zero[i]->limited_by;
      continue;
    }
    for (int k = 0; k < o.beta_points; ++k) tasks.push_back({i, k * spacing, WorstCase::both_wheels});
    if (!reference_on_grid(o, spacing)) tasks.push_back({i, reference, WorstCase::both_wheels});
    tasks.push_back({i, 0.0, WorstCase::one_wheel});
  }
  bool complete = zero_done == ns && run_phase_tasks(p, o, lanes, guided, tasks, results, points, tracker);
  double h = spacing;
  for (int level = 0; complete && level < o.refine_levels; ++level) {
    tasks.clear();
    for (std::size_t i = 0; i < ns; ++i)
      if (results[i].any) add_refinement(results[i].phases, h, i, tasks);
    complete = run_phase_tasks(p, o, lanes, guided, tasks, results, points, tracker);
    h *= 0.5;
  }
  if (!complete) return {};
  for (ToleranceResult& r : results) summarise(r, o);
  return results;
}

}  // namespace

std::vector<ToleranceResult> gpe_tolerance(const Parameters& p, const ToleranceOptions& o,
                                           const PointProgress& progress, PointRunner<PhaseLimit>* runner) {
  return tolerance_search(p, o, progress, runner, false);
}

std::vector<ToleranceResult> guided_gpe_tolerance(const Parameters& p, const ToleranceOptions& o,
                                                  const PointProgress& progress, PointRunner<PhaseLimit>* runner) {
  return tolerance_search(p, o, progress, runner, p.vertical.model == VerticalModel::Track);
}

std::size_t first_grid_searches(const ToleranceOptions& o) {
  const double spacing = std::numbers::pi / (o.beta_points - 1);
  return o.speeds.size() * static_cast<std::size_t>(o.beta_points + (reference_on_grid(o, spacing) ? 1 : 2));
}

}  // namespace wheelset::sweeps
