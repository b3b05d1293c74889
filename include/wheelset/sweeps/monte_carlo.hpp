#pragma once
// Monte Carlo tolerance analysis (docs/model.md §16.2): wheels made to a tolerance, mounted
// at a random phase. Each sample draws e_L and e_R from the manufacturing distribution and
// beta uniformly on [0, 2 pi), and is run as one point of the stability map at each speed
// (sweeps/stability_map.hpp: stable from rest and from the hunting state, no flange
// contact, Y/Q, SumY, no lift). The probability that any criterion is violated is given with
// its 95 % Wilson score interval. Sample i is the same wheelset at every speed (common random
// numbers), and its draws come from a counter-based stream, so results do not depend on the
// thread count.

#include <cstdint>
#include <string>
#include <vector>

#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/model/enum_names.hpp"

namespace wheelset::sweeps {

enum class GpeDistribution {
  uniform,   // e uniform on [0, e_tol]
  rayleigh,  // e = |(X, Y)| with X, Y normal (0, sigma); truncated at e_tol if e_tol > 0 (the shop rejects larger)
};
inline constexpr EnumName<GpeDistribution> gpe_distribution_names[] = {{GpeDistribution::uniform, "uniform"},
                                                                       {GpeDistribution::rayleigh, "rayleigh"}};
constexpr std::span<const EnumName<GpeDistribution>> enum_names(GpeDistribution) noexcept {
  return gpe_distribution_names;
}
// throws std::invalid_argument "unknown distribution 'x' (uniform, rayleigh)"
inline GpeDistribution parse_gpe_distribution(const std::string& text) {
  return parse_or_throw<GpeDistribution>(text, "distribution");
}

struct MonteCarloOptions {
  std::vector<double> speeds;   // [m/s]
  std::uint64_t samples = 1000;  // per speed (>= 1)
  GpeDistribution distribution = GpeDistribution::uniform;
  double e_tol = 0.0;           // [m]: uniform's upper end, rayleigh's truncation (0: none)
  double sigma = 0.0;           // [m]: rayleigh's scale
  std::uint64_t seed = 1;
  MapOptions point;             // attractor settings, hunting start, threads, stop flag
};

// The wheelset of sample i: a pure function of (options, i).
struct GpeDraw {
  double e_L = 0.0, e_R = 0.0;  // [m]
  double beta = 0.0;            // [rad], in [0, 2 pi)
};
GpeDraw draw_gpe(const MonteCarloOptions& o, std::uint64_t sample);

struct MonteCarloSample {
  double speed = 0.0;           // [m/s]
  std::uint64_t sample = 0;
  GpeDraw gpe;
  bool admissible = false;
  LimitingCriterion limited_by = LimitingCriterion::none;  // limiting_criterion(); none if admissible
};

// 95 % (z = 1.959964) Wilson score interval of a binomial proportion k/n.
struct ProportionInterval {
  double p = 0.0, lo = 0.0, hi = 0.0;
};
ProportionInterval wilson_interval(std::uint64_t k, std::uint64_t n, double z = 1.959963984540054);

struct ViolationProbability {
  double speed = 0.0;           // [m/s]
  std::uint64_t samples = 0, violations = 0;
  ProportionInterval probability;
};

// Speed-major (index = i_speed * samples + i_sample). When o.point.attractor.stop is set the
// samples not finished are left out. The samples run on runner (one batch; default:
// o.point.threads threads of this process).
std::vector<MonteCarloSample> monte_carlo(const Parameters& p, const MonteCarloOptions& o,
                                          const PointProgress& progress = {},
                                          PointRunner<MonteCarloSample>* runner = nullptr);

// Per speed over all its samples, in the order of first appearance.
std::vector<ViolationProbability> violation_probability(const std::vector<MonteCarloSample>& samples);

// The estimate after the first n samples of each speed (ViolationProbability::samples = n),
// for n = 1, 2, 5, 10, 20, 50, ... and the last: how it converges.
std::vector<ViolationProbability> violation_convergence(const std::vector<MonteCarloSample>& samples);

}  // namespace wheelset::sweeps
