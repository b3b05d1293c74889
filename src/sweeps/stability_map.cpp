#include "wheelset/sweeps/stability_map.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/sweeps/lane_blocks.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/sweeps/map_refinement.hpp"
#include "wheelset/sweeps/point_on_track_realisations.hpp"
#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::sweeps {

double sumy_limit(const Parameters& p) { return 10e3 + 2.0 * p.N0 / 3.0; }

namespace {

Parameters point_parameters(const Parameters& p0, double gpe, const MapOptions& o) {
  if (is_vehicle(p0)) return with_gpe_on_every_wheelset(p0, gpe, gpe, o.beta);  // docs/model.md §29.9
  Parameters p = p0;
  p.e_L = gpe;
  p.e_R = gpe;
  p.beta = o.beta;
  return p;
}

}  // namespace

MapPoint classify_point(const Parameters& p0, double speed, double gpe, const MapOptions& o) {
  return assess_point(point_parameters(p0, gpe, o), speed, o);
}

MapPoint assess_point(const Parameters& p, double speed, const MapOptions& o) {
  // on an irregular track: stability on the ideal track, safety on the statistics of the
  // realisations (docs/model.md §28.8), on one wheelset as on a vehicle (§29.12)
  if (p.irregularity.active())
    return assess_point_on_track_realisations(p, speed, o, p.irregularity.realisation,
                                              realisations_per_point(o.track_realisations));
  if (is_vehicle(p)) return assess_vehicle_point(p, speed, o);
  const Model m = make_model(p, speed);
  const AttractorResult rest = run_attractor_on_vertical_model(m, rest_state(), o.attractor);
  const AttractorResult hunt = run_attractor_on_vertical_model(m, hunting_state(p, o.hunting_y0), o.attractor);
  return map_point_from_runs(p, speed, rest, hunt);
}

MapPoint map_point_from_runs(const Parameters& p, double speed, const AttractorResult& rest, const AttractorResult& hunt) {
  if (rest.stopped || hunt.stopped) return MapPoint{};
  MapPoint q;
  q.speed = speed;
  q.gpe = std::max(p.e_L, p.e_R);
  q.beta = p.beta;
  q.from_rest = rest.envelope;
  q.from_hunting_state = hunt.envelope;
  q.hunting_from_hunting_state = hunt.hunting;
  if (rest.derailed || rest.blow_up) q.map_class = MapClass::derailed;
  else if (rest.hunting) q.map_class = MapClass::hunting;
  else if (hunt.hunting || hunt.derailed || hunt.blow_up) q.map_class = MapClass::bistable;
  else if (rest.envelope.flange_contact_fraction > 0.0) q.map_class = MapClass::forced_flange;
  else q.map_class = MapClass::stable;
  const double sl = sumy_limit(p);
  const SafetyEnvelope &a = rest.envelope, &b = hunt.envelope;
  q.flag_YQ = a.max_YQ > yq_limit || b.max_YQ > yq_limit;
  q.flag_SumY = a.max_SumY > sl || b.max_SumY > sl;
  q.flag_lift = a.wheel_lift || b.wheel_lift;
  if (p.vertical.model == VerticalModel::Track) {
    q.has_unloading = true;
    q.max_unloading = std::max(a.max_unloading, b.max_unloading);
    q.flag_unloading = q.max_unloading > unloading_limit;
  }
  q.admissible = q.map_class == MapClass::stable && !q.flag_YQ && !q.flag_SumY && !q.flag_lift && !q.flag_unloading &&
                 b.flange_contact_fraction == 0.0;
  return q;
}

LimitingCriterion limiting_criterion(const MapPoint& q) {
  if (q.admissible) return LimitingCriterion::none;
  if (q.map_class != MapClass::stable) return criterion_of_class(q.map_class);
  if (q.flag_YQ) return LimitingCriterion::yq;
  if (q.flag_SumY) return LimitingCriterion::sum_y;
  if (q.flag_lift) return LimitingCriterion::lift;
  if (q.flag_unloading) return LimitingCriterion::unloading;
  return LimitingCriterion::flange_from_hunting_state;
}

namespace {

// The map's points of one lane block (sweeps/lane_blocks.hpp): both runs of every point in
// SIMD lanes (lanes/attractor_lanes.hpp); `index` are positions in grid_indices.
void map_block_in_lanes(const Parameters& p, const MapOptions& o, const std::vector<std::size_t>& grid_indices,
                        const std::vector<std::size_t>& index, std::vector<std::optional<MapPoint>>& records) {
  const std::size_t ng = o.gpes.size();
  if (is_vehicle(p)) {  // docs/model.md §29.9
    std::vector<Parameters> params;
    std::vector<double> speeds;
    for (std::size_t i : index) {
      params.push_back(point_parameters(p, o.gpes[grid_indices[i] % ng], o));
      speeds.push_back(o.speeds[grid_indices[i] / ng]);
    }
    std::vector<MapPoint> q = assess_vehicle_points_in_lanes(params, speeds, o);
    for (std::size_t k = 0; k < index.size(); ++k)
      if (q[k].map_class != MapClass::not_computed) records[k] = std::move(q[k]);
    return;
  }
  std::vector<Parameters> params;
  std::vector<Model> models;
  models.reserve(index.size());
  for (std::size_t i : index) {
    params.push_back(point_parameters(p, o.gpes[grid_indices[i] % ng], o));
    models.push_back(make_model(params.back(), o.speeds[grid_indices[i] / ng]));
  }
  std::vector<lanes::AttractorJob> jobs;
  for (std::size_t k = 0; k < index.size(); ++k) {
    jobs.push_back({&models[k], rest_state()});
    jobs.push_back({&models[k], hunting_state(params[k], o.hunting_y0)});
  }
  const std::vector<AttractorResult> runs = lanes::run_attractors_in_lanes(jobs, o.attractor, lanes::max_lanes);
  for (std::size_t k = 0; k < index.size(); ++k) {
    MapPoint q = map_point_from_runs(params[k], o.speeds[grid_indices[index[k]] / ng], runs[2 * k], runs[2 * k + 1]);
    if (q.map_class != MapClass::not_computed) records[k] = std::move(q);  // empty class: a run was stopped
  }
}

bool map_uses_lanes(const Parameters& p, const MapOptions& o) {
  if (!o.simd_lanes || o.speeds.empty() || o.gpes.empty()) return false;
  if (p.irregularity.active()) return false;  // its points run on the realisations, docs/model.md §28.8
  if (is_vehicle(p)) return vehicle_points_use_lanes(point_parameters(p, o.gpes[0], o), o.speeds[0], o);
  return lanes::lanes_apply(make_model(point_parameters(p, o.gpes[0], o), o.speeds[0]), o.attractor);
}

}  // namespace

std::vector<MapPoint> stability_map(const Parameters& p, const MapOptions& o,
                                    const std::function<void(std::size_t, std::size_t)>& progress,
                                    PointRunner<MapPoint>* runner) {
  if (o.refine_levels >= 0) return refined_stability_map(p, o, progress, runner);
  std::vector<std::size_t> every_point(o.speeds.size() * o.gpes.size());
  std::iota(every_point.begin(), every_point.end(), std::size_t{0});
  return stability_map_points(p, o, every_point, progress, runner);
}

std::vector<MapPoint> stability_map_points(const Parameters& p, const MapOptions& o,
                                           const std::vector<std::size_t>& grid_indices,
                                           const std::function<void(std::size_t, std::size_t)>& progress,
                                           PointRunner<MapPoint>* runner) {
  const std::size_t ng = o.gpes.size(), total = grid_indices.size();
  ThreadPointRunner<MapPoint> threads(o.threads, o.attractor.stop);
  std::vector<std::optional<MapPoint>> records;
  std::optional<LaneBlocks<MapPoint>> blocks;
  if (map_uses_lanes(p, o))  // up to 32 points (64 runs for 8 lanes) a block
    blocks.emplace(total, o.threads, lane_block_points(total, o.threads, 1, 32),
                   [&](const std::vector<std::size_t>& index, std::vector<std::optional<MapPoint>>& block) {
                     map_block_in_lanes(p, o, grid_indices, index, block);
                   });
  (runner != nullptr ? *runner : threads).run(total, [&](std::size_t k) -> std::optional<MapPoint> {
    if (blocks) return blocks->point(k);
    const std::size_t i = grid_indices[k];
    MapPoint q = classify_point(p, o.speeds[i / ng], o.gpes[i % ng], o);
    if (q.map_class == MapClass::not_computed) return std::nullopt;
    return q;
  }, records, progress);
  std::vector<MapPoint> out(total);
  for (std::size_t i = 0; i < total; ++i)
    if (records[i]) out[i] = std::move(*records[i]);
  return out;
}

std::vector<GpeLimit> gpe_limits(const std::vector<MapPoint>& map, const MapOptions& o) {
  const std::size_t ng = o.gpes.size();
  std::vector<GpeLimit> out;
  for (std::size_t i = 0; i < o.speeds.size(); ++i) {
    GpeLimit g;
    g.speed = o.speeds[i];
    g.limited_by = LimitingCriterion::grid_end;
    for (std::size_t j = 0; j < ng; ++j) {
      const MapPoint& q = map[i * ng + j];
      if (q.admissible) {
        g.any = true;
        g.gpe_limit = q.gpe;
        continue;
      }
      g.next_gpe = q.gpe;
      g.limited_by = limiting_criterion(q);
      break;
    }
    out.push_back(g);
  }
  return out;
}

}  // namespace wheelset::sweeps
