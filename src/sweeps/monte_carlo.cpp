#include "wheelset/sweeps/monte_carlo.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wheelset/model/counter_random.hpp"
#include "wheelset/sweeps/lane_blocks.hpp"
#include "wheelset/sweeps/point_on_track_realisations.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

namespace wheelset::sweeps {

namespace {

// Inverse distribution function of one eccentricity at the uniform number u in [0, 1).
double eccentricity(const MonteCarloOptions& o, double u) {
  if (o.distribution == GpeDistribution::uniform) return o.e_tol * u;
  // Rayleigh: F(e) = 1 - exp(-e^2 / (2 sigma^2)); truncated at e_tol by scaling u to F(e_tol).
  const double f_max = o.e_tol > 0.0 ? -std::expm1(-o.e_tol * o.e_tol / (2.0 * o.sigma * o.sigma)) : 1.0;
  return o.sigma * std::sqrt(-2.0 * std::log1p(-u * f_max));
}

}  // namespace

GpeDraw draw_gpe(const MonteCarloOptions& o, std::uint64_t sample) {
  GpeDraw g;
  g.e_L = eccentricity(o, counter_uniform(o.seed, sample, 0));
  g.e_R = eccentricity(o, counter_uniform(o.seed, sample, 1));
  g.beta = 2.0 * std::numbers::pi * counter_uniform(o.seed, sample, 2);
  return g;
}

ProportionInterval wilson_interval(std::uint64_t k, std::uint64_t n, double z) {
  if (n == 0) throw std::invalid_argument("wilson_interval: no samples");
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
  // At k = 0 and k = n the bounds are exactly 0 and 1 (rounding would leave ~1e-17).
  return {p, k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

namespace {

// Sample i of the sweep (speed-major) before its point is assessed, and that point's parameters.
MonteCarloSample sample_of(const Parameters& p0, const MonteCarloOptions& o, std::size_t i, Parameters& p) {
  const std::size_t n = o.samples;
  MonteCarloSample s;
  s.speed = o.speeds[i / n];
  s.sample = i % n;
  s.gpe = draw_gpe(o, s.sample);
  p = p0;
  p.e_L = s.gpe.e_L;
  p.e_R = s.gpe.e_R;
  p.beta = s.gpe.beta;
  // a bogie or a car: every other wheelset drawn as the first, each at a uniform mounting
  // angle sigma_L, from the sample's next counters (docs/model.md §29.11)
  for (int w = 1; w < wheelset_count(p0.vehicle.vehicle); ++w) {
    const std::uint64_t k = 3 + 4 * std::uint64_t(w - 1);
    const double two_pi = 2.0 * std::numbers::pi;
    p.vehicle.other_wheelsets[std::size_t(w - 1)] = {
        eccentricity(o, counter_uniform(o.seed, s.sample, k)), eccentricity(o, counter_uniform(o.seed, s.sample, k + 1)),
        two_pi * counter_uniform(o.seed, s.sample, k + 2), two_pi * counter_uniform(o.seed, s.sample, k + 3)};
  }
  return s;
}

// The sample with its assessed point; std::nullopt if the point was stopped.
std::optional<MonteCarloSample> assessed(MonteCarloSample s, const MapPoint& q) {
  if (q.map_class == MapClass::not_computed) return std::nullopt;
  s.admissible = q.admissible;
  s.limited_by = limiting_criterion(q);
  return s;
}

// The samples of a block in SIMD lanes (sweeps/point_searches_in_lanes.hpp), as the
// scalar path computes them one by one.
void assess_samples_in_lanes(const Parameters& p0, const MonteCarloOptions& o, const std::vector<std::size_t>& index,
                             std::vector<std::optional<MonteCarloSample>>& records) {
  std::vector<MonteCarloSample> samples;
  std::vector<PointTrial> points(index.size());
  for (std::size_t k = 0; k < index.size(); ++k) {
    samples.push_back(sample_of(p0, o, index[k], points[k].p));
    points[k].speed = samples[k].speed;
  }
  std::vector<MapPoint> q;
  if (is_vehicle(p0)) {  // the vehicle's lanes (sweeps/vehicle_points.hpp, docs/model.md §29.11)
    std::vector<Parameters> params;
    std::vector<double> speeds;
    for (const PointTrial& t : points) params.push_back(t.p), speeds.push_back(t.speed);
    q = assess_vehicle_points_in_lanes(params, speeds, o.point);
  } else {
    q = assess_points_in_lanes(points, o.point);
  }
  for (std::size_t k = 0; k < index.size(); ++k) records[k] = assessed(samples[k], q[k]);
}

}  // namespace

std::vector<MonteCarloSample> monte_carlo(const Parameters& p0, const MonteCarloOptions& o,
                                          const PointProgress& progress, PointRunner<MonteCarloSample>* runner) {
  if (o.samples < 1) throw std::invalid_argument("the sample count must be >= 1");
  if (o.distribution == GpeDistribution::uniform && !(o.e_tol > 0.0))
    throw std::invalid_argument("the uniform distribution needs e_tol > 0");
  if (o.distribution == GpeDistribution::rayleigh && !(o.sigma > 0.0))
    throw std::invalid_argument("the rayleigh distribution needs sigma > 0");
  const std::size_t total = o.speeds.size() * o.samples;
  ThreadPointRunner<MonteCarloSample> threads(o.point.threads, o.point.attractor.stop);
  std::optional<LaneBlocks<MonteCarloSample>> blocks;
  // blocks of up to 32 samples (64 runs for 8 lanes), as the map's
  if (total > 0 && (sweep_uses_lanes(p0, o.speeds[0], o.point) || vehicle_points_use_lanes(p0, o.speeds[0], o.point)))
    blocks.emplace(total, o.point.threads, lane_block_points(total, o.point.threads, 1, 32),
                   [&](const std::vector<std::size_t>& index, std::vector<std::optional<MonteCarloSample>>& records) {
                     assess_samples_in_lanes(p0, o, index, records);
                   });
  std::vector<std::optional<MonteCarloSample>> records;
  (runner != nullptr ? *runner : threads).run(total, [&](std::size_t i) -> std::optional<MonteCarloSample> {
    if (blocks) return blocks->point(i);
    Parameters p;
    const MonteCarloSample s = sample_of(p0, o, i, p);
    if (p.irregularity.active()) {
      // the sample's track is drawn with its wheelset, from the scenario's realisation on
      // (docs/model.md §28.8; that one alone without --track-realisations)
      const std::uint64_t r = p.irregularity.realisation +
                              draw_track_realisation(o.seed, s.sample, realisations_per_point(o.point.track_realisations));
      return assessed(s, assess_point_on_track_realisations(p, s.speed, o.point, r, 1));
    }
    return assessed(s, assess_point(p, s.speed, o.point));
  }, records, progress);
  std::vector<MonteCarloSample> kept;
  kept.reserve(total);
  for (auto& r : records)
    if (r) kept.push_back(std::move(*r));
  return kept;
}

namespace {

// Counts per speed in the order of first appearance; calls visit(speed, n, k) after each
// sample of that speed.
template <class Visit>
void count_violations(const std::vector<MonteCarloSample>& samples, Visit&& visit) {
  std::vector<double> speeds;
  std::vector<std::uint64_t> n, k;
  for (const MonteCarloSample& s : samples) {
    std::size_t j = 0;
    while (j < speeds.size() && speeds[j] != s.speed) ++j;
    if (j == speeds.size()) speeds.push_back(s.speed), n.push_back(0), k.push_back(0);
    ++n[j];
    if (!s.admissible) ++k[j];
    visit(j, s.speed, n[j], k[j]);
  }
}

}  // namespace

std::vector<ViolationProbability> violation_probability(const std::vector<MonteCarloSample>& samples) {
  std::vector<ViolationProbability> out;
  count_violations(samples, [&](std::size_t j, double speed, std::uint64_t n, std::uint64_t k) {
    if (j == out.size()) out.push_back({});
    out[j] = {speed, n, k, wilson_interval(k, n)};
  });
  return out;
}

std::vector<ViolationProbability> violation_convergence(const std::vector<MonteCarloSample>& samples) {
  std::vector<ViolationProbability> last = violation_probability(samples), out;
  count_violations(samples, [&](std::size_t j, double speed, std::uint64_t n, std::uint64_t k) {
    // 1, 2, 5 per decade, and the last sample of the speed
    std::uint64_t decade = 1;
    while (decade * 10 <= n) decade *= 10;
    const bool mark = n == decade || n == 2 * decade || n == 5 * decade;
    if (mark || n == last[j].samples) out.push_back({speed, n, k, wilson_interval(k, n)});
  });
  return out;
}

}  // namespace wheelset::sweeps
