// The tolerance search and the Monte Carlo sweep in SIMD lanes (sweeps/point_searches_in_lanes.hpp)
// against their scalar path. The claim is bitwise equality (docs/performance.md, "Sweeps in
// SIMD lanes"): every comparison here is of the bits, with no tolerance. The runs are short
// (settle and window 0.4-0.5 s): the claim does not depend on their length, and the points
// still span the classes (stable, lifted wheel, flange contact, hunting above v_cr = 201.65 m/s).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"

#include "lanes_test_support.hpp"

namespace wheelset {
namespace {

using wheelset::lanes_test::bits;

void expect_same_point(const sweeps::MapPoint& a, const sweeps::MapPoint& b, const std::string& what) {
  EXPECT_EQ(a.map_class, b.map_class) << what;
  for (auto [x, y] : {std::pair{a.speed, b.speed}, {a.gpe, b.gpe}, {a.beta, b.beta}, {a.max_unloading, b.max_unloading}})
    EXPECT_EQ(bits(x), bits(y)) << what;
  for (auto [e, f] : {std::pair{&a.from_rest, &b.from_rest}, {&a.from_hunting_state, &b.from_hunting_state}}) {
    for (auto [x, y] : {std::pair{e->max_abs_y, f->max_abs_y}, {e->flange_contact_fraction, f->flange_contact_fraction},
                        {e->max_YQ, f->max_YQ}, {e->max_SumY, f->max_SumY}})
      EXPECT_EQ(bits(x), bits(y)) << what;
    EXPECT_EQ(e->wheel_lift, f->wheel_lift) << what;
  }
  for (auto [x, y] : {std::pair{a.hunting_from_hunting_state, b.hunting_from_hunting_state},
                      {a.flag_YQ, b.flag_YQ}, {a.flag_SumY, b.flag_SumY}, {a.flag_lift, b.flag_lift},
                      {a.has_unloading, b.has_unloading}, {a.flag_unloading, b.flag_unloading},
                      {a.admissible, b.admissible}})
    EXPECT_EQ(x, y) << what;
}

sweeps::MapOptions short_runs(int threads, bool lanes) {
  sweeps::MapOptions o;
  o.attractor.settle = 0.4;
  o.attractor.window = 0.4;
  o.threads = threads;
  o.simd_lanes = lanes;
  return o;
}

sweeps::PointTrial trial(double speed, double e_L, double e_R, double beta_deg) {
  sweeps::PointTrial t;
  t.p.e_L = e_L;
  t.p.e_R = e_R;
  t.p.beta = beta_deg * std::numbers::pi / 180.0;
  t.speed = speed;
  return t;
}

// Points of every kind: at rest-like small GPE, a lifted wheel (e above N0 r0^2 / (m_w v^2),
// 2.7 mm at 100 m/s), flange contact, hunting above v_cr, one wheel alone.
std::vector<sweeps::PointTrial> mixed_points() {
  return {trial(120.0, 0.1e-3, 0.1e-3, 45.0), trial(230.0, 0.0, 0.0, 0.0),    trial(190.0, 1.2e-3, 0.4e-3, 90.0),
          trial(100.0, 3.0e-3, 3.0e-3, 180.0), trial(215.0, 0.5e-3, 0.5e-3, 30.0), trial(160.0, 2.0e-3, 0.0, 0.0),
          trial(200.0, 0.8e-3, 0.8e-3, 135.0), trial(140.0, 1.5e-3, 1.5e-3, 10.0)};
}

// Searches of different lengths (search k takes k + 1 points, each chosen after the last has
// ended), so that lanes wait for runs that other lanes' ends add to the queue: each point
// equals assess_point's, whatever ran beside it.
TEST(PointSearchesInLanes, EachPointEqualsAssessPoint) {
  const std::vector<sweeps::PointTrial> pool = mixed_points();
  const sweeps::MapOptions o = short_runs(1, true);
  const std::size_t searches = 6;
  std::vector<std::vector<sweeps::MapPoint>> got(searches);
  std::vector<std::vector<std::size_t>> asked(searches);
  sweeps::run_point_searches_in_lanes(searches, [&](std::size_t k, const sweeps::MapPoint* last) -> std::optional<sweeps::PointTrial> {
    if (last != nullptr) got[k].push_back(*last);
    if (asked[k].size() == k + 1) return std::nullopt;
    asked[k].push_back((3 * k + asked[k].size()) % pool.size());
    return pool[asked[k].back()];
  }, o);
  std::vector<std::string> classes;
  for (std::size_t k = 0; k < searches; ++k) {
    ASSERT_EQ(got[k].size(), k + 1);
    for (std::size_t j = 0; j <= k; ++j) {
      const sweeps::PointTrial& t = pool[asked[k][j]];
      expect_same_point(got[k][j], sweeps::assess_point(t.p, t.speed, o), "search " + std::to_string(k) + " point " +
                                                                      std::to_string(j));
      classes.push_back(to_string(got[k][j].map_class));
    }
  }
  // the points do span the classes they are meant to (else the test would compare easy cases)
  for (const char* c : {"stable", "hunting"})
    EXPECT_NE(std::find(classes.begin(), classes.end(), c), classes.end()) << c;
}

// A stop flag set while the lanes run: every search still in flight gets a point without a
// class (the run was stopped), and the lanes return.
TEST(PointSearchesInLanes, StopEndsEverySearch) {
  std::atomic<bool> stop{false};
  sweeps::MapOptions o = short_runs(1, true);
  o.attractor.stop = &stop;
  const std::vector<sweeps::PointTrial> pool = mixed_points();
  std::vector<int> stopped(pool.size(), 0), finished(pool.size(), 0);
  sweeps::run_point_searches_in_lanes(pool.size(), [&](std::size_t k, const sweeps::MapPoint* last) -> std::optional<sweeps::PointTrial> {
    if (last == nullptr) return pool[k];
    stop = true;  // after the first point that ends
    (last->map_class == sweeps::MapClass::not_computed ? stopped : finished)[k] = 1;
    return std::nullopt;
  }, o);
  int ended = 0, cut = 0;
  for (std::size_t k = 0; k < pool.size(); ++k) ended += finished[k], cut += stopped[k];
  EXPECT_GE(ended, 1);
  EXPECT_GE(cut, 1);
  EXPECT_EQ(ended + cut, static_cast<int>(pool.size()));
}

sweeps::ToleranceOptions coarse_search(int threads, bool lanes) {
  sweeps::ToleranceOptions t;
  t.speeds = {130.0, 195.0, 230.0};  // 230 m/s: above v_cr, no GPE is admissible
  t.gpe_max = 3e-3;
  t.gpe_resolution = 2e-4;
  t.beta_points = 3;
  t.refine_levels = 1;
  t.reference_beta = std::numbers::pi / 4.0;  // off the grid: searched besides
  t.point = short_runs(threads, lanes);
  return t;
}

// The search in lanes on 1 and 3 threads (other blocks) equals the scalar search.
TEST(GpeToleranceInLanes, EqualsTheScalarPathOnAnyThreadCount) {
  const Parameters p;
  const auto scalar = sweeps::gpe_tolerance(p, coarse_search(1, false));
  ASSERT_EQ(scalar.size(), 3u);
  EXPECT_FALSE(scalar[2].any);
  std::size_t phases = 0;
  for (int threads : {1, 3}) {
    const auto lanes = sweeps::gpe_tolerance(p, coarse_search(threads, true));
    ASSERT_EQ(lanes.size(), scalar.size());
    for (std::size_t i = 0; i < scalar.size(); ++i) {
      const sweeps::ToleranceResult &a = scalar[i], &b = lanes[i];
      const std::string what = "speed " + std::to_string(a.speed) + ", " + std::to_string(threads) + " threads";
      EXPECT_EQ(a.any, b.any) << what;
      EXPECT_EQ(a.limited_by, b.limited_by) << what;
      EXPECT_EQ(a.points, b.points) << what;
      EXPECT_EQ(a.worst_case, b.worst_case) << what;
      for (auto [x, y] : {std::pair{a.e_tol, b.e_tol}, {a.worst_beta, b.worst_beta}, {a.next_gpe, b.next_gpe},
                          {a.e_limit_reference_beta, b.e_limit_reference_beta}})
        EXPECT_EQ(bits(x), bits(y)) << what;
      ASSERT_EQ(a.phases.size(), b.phases.size()) << what;
      for (std::size_t k = 0; k < a.phases.size(); ++k) {
        const sweeps::PhaseLimit &x = a.phases[k], &y = b.phases[k];
        EXPECT_EQ(bits(x.beta), bits(y.beta)) << what;
        EXPECT_EQ(bits(x.e_lim), bits(y.e_lim)) << what;
        EXPECT_EQ(bits(x.next_gpe), bits(y.next_gpe)) << what;
        EXPECT_EQ(x.limited_by, y.limited_by) << what;
        EXPECT_EQ(x.points, y.points) << what;
        EXPECT_EQ(x.worst_case, y.worst_case) << what;
      }
      phases += a.phases.size();
    }
  }
  // at the two speeds with a search, on both thread counts: 3 grid phases, the reference
  // phase and the one-wheel vertex, and the refinement's phases not searched before
  EXPECT_GE(phases, 2u * 2u * 5u);
}

// Monte Carlo in lanes on 1 and 2 threads equals the scalar samples, below and above v_cr.
TEST(MonteCarloInLanes, EqualsTheScalarPathOnAnyThreadCount) {
  sweeps::MonteCarloOptions o;
  o.speeds = {150.0, 230.0};
  o.samples = 9;
  o.e_tol = 2.5e-3;  // straddles the lift limit at 150 m/s (1.2 mm)
  o.point = short_runs(1, false);
  const auto scalar = sweeps::monte_carlo(Parameters{}, o);
  ASSERT_EQ(scalar.size(), 18u);
  std::size_t violations = 0;
  for (int threads : {1, 2}) {
    o.point = short_runs(threads, true);
    const auto lanes = sweeps::monte_carlo(Parameters{}, o);
    ASSERT_EQ(lanes.size(), scalar.size());
    for (std::size_t i = 0; i < scalar.size(); ++i) {
      EXPECT_EQ(bits(lanes[i].speed), bits(scalar[i].speed)) << i;
      EXPECT_EQ(lanes[i].sample, scalar[i].sample) << i;
      EXPECT_EQ(bits(lanes[i].gpe.e_L), bits(scalar[i].gpe.e_L)) << i;
      EXPECT_EQ(lanes[i].admissible, scalar[i].admissible) << i;
      EXPECT_EQ(lanes[i].limited_by, scalar[i].limited_by) << i;
      violations += lanes[i].admissible ? 0 : 1;
    }
  }
  EXPECT_GT(violations, 0u);
}

}  // namespace
}  // namespace wheelset
