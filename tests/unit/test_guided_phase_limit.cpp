// sweeps::guided_limit_search and guided_phase_limit against the bisection of docs/model.md
// §16.1 that they shortcut: the same e_lim, next_gpe and criterion bit for bit, from fewer
// points. First on synthetic monotone assessments (every threshold and prediction, the
// reference bisection written here from §16.1), then on the track model against
// sweeps::phase_limit (docs/model.md §21.4).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "wheelset/sweeps/guided_phase_limit.hpp"

using namespace wheelset;
using sweeps::GuidedTrial;
using sweeps::LimitingCriterion;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

sweeps::ToleranceOptions range() {
  sweeps::ToleranceOptions o;
  o.gpe_max = 3e-3;  // the paper study's search [m]
  o.gpe_resolution = 1e-5;
  return o;
}

// §16.1's bisection: gpe_max first (admissible: the search ends), then midpoints of [lo, hi]
// until the bracket is no wider than the resolution; e = 0 admissible.
sweeps::PhaseLimit reference_bisection(const sweeps::ToleranceOptions& o, const std::function<GuidedTrial(double)>& f) {
  sweeps::PhaseLimit l;
  double lo = 0.0, hi = o.gpe_max;
  GuidedTrial q = f(hi);
  l.points = 1;
  if (q.admissible) {
    l.e_lim = hi;
    l.limited_by = LimitingCriterion::search_end;
    return l;
  }
  LimitingCriterion at_hi = q.criterion;
  while (hi - lo > o.gpe_resolution) {
    const double mid = 0.5 * (lo + hi);
    q = f(mid);
    ++l.points;
    if (q.admissible)
      lo = mid;
    else
      hi = mid, at_hi = q.criterion;
  }
  l.e_lim = lo;
  l.next_gpe = hi;
  l.limited_by = at_hi;
  return l;
}

// A wheel unloading that reaches the limit 0.6 at e_star [m], softening as the Hertz
// contact does (the power 1.15: §21.2's "within some 20 %" of the linear estimate).
std::function<GuidedTrial(double)> unloading_assessment(double e_star) {
  return [e_star](double e) {
    GuidedTrial t;
    t.has_unloading = true;
    t.max_unloading = sweeps::unloading_limit * std::pow(e / e_star, 1.15);
    t.admissible = !(t.max_unloading > sweeps::unloading_limit);
    t.criterion = t.admissible ? LimitingCriterion::none : LimitingCriterion::unloading;
    return t;
  };
}

void expect_same(const sweeps::PhaseLimit& a, const sweeps::PhaseLimit& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.e_lim, b.e_lim)) << what << ": " << a.e_lim << " vs " << b.e_lim;
  EXPECT_TRUE(same_bits(a.next_gpe, b.next_gpe)) << what << ": " << a.next_gpe << " vs " << b.next_gpe;
  EXPECT_EQ(a.limited_by, b.limited_by) << what;
}

}  // namespace

TEST(GuidedPhaseLimit, SyntheticUnloadingGivesTheBisectionsBracket) {
  const sweeps::ToleranceOptions o = range();
  int guided_points = 0, bisection_points = 0, searches = 0;
  for (int i = 1; i <= 400; ++i) {
    const double e_star = 3.3e-3 * i / 400.0;  // also beyond gpe_max: the search's end
    const auto f = unloading_assessment(e_star);
    const sweeps::PhaseLimit ref = reference_bisection(o, f);
    // predictions from exact to a factor 3 off, and none (the plain bisection)
    for (double factor : {1.0, 0.8, 1.2, 0.5, 3.0, std::numeric_limits<double>::quiet_NaN()}) {
      bool stopped = false;
      const std::optional<sweeps::PhaseLimit> g = sweeps::guided_limit_search(o, factor * e_star, f, stopped);
      ASSERT_FALSE(stopped);
      ASSERT_TRUE(g.has_value()) << e_star;
      expect_same(*g, ref, "e* = " + std::to_string(e_star) + ", prediction x" + std::to_string(factor));
      // never dearer than the bisection by more than its two guided misses
      EXPECT_LE(g->points, ref.points + 2) << e_star << " x" << factor;
      if (factor == 1.0 || factor == 0.8 || factor == 1.2) {
        // within §21.2's 20 %: the prediction's bracket, then at most two corrections
        EXPECT_LE(g->points, 5) << e_star << " x" << factor;
        guided_points += g->points, bisection_points += ref.points, ++searches;
      }
    }
  }
  std::printf("points per search within 20 %% of the prediction: guided %.2f, bisection %.2f\n",
              double(guided_points) / searches, double(bisection_points) / searches);
  EXPECT_LT(guided_points * 2, bisection_points);
}

TEST(GuidedPhaseLimit, AnotherCriterionFallsBackToTheBisection) {
  // hunting from e_star on, the unloading far below its limit: no steer, same bracket
  const sweeps::ToleranceOptions o = range();
  for (double e_star : {0.2e-3, 1.234e-3, 2.9e-3}) {
    auto f = [e_star](double e) {
      GuidedTrial t;
      t.has_unloading = true;
      t.max_unloading = 0.1 * e / e_star;
      t.admissible = e < e_star;
      t.criterion = t.admissible ? LimitingCriterion::none : LimitingCriterion::hunting;
      return t;
    };
    bool stopped = false;
    const std::optional<sweeps::PhaseLimit> g = sweeps::guided_limit_search(o, 0.3 * e_star, f, stopped);
    ASSERT_TRUE(g.has_value());
    const sweeps::PhaseLimit ref = reference_bisection(o, f);
    expect_same(*g, ref, "hunting");
    EXPECT_EQ(g->limited_by, LimitingCriterion::hunting);
    EXPECT_LE(g->points, ref.points + 1);
  }
}

TEST(GuidedPhaseLimit, EqualsPhaseLimitOnTheTrackModel) {
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  sweeps::ToleranceOptions o = range();
  o.gpe_resolution = 2e-5;         // the quick study's resolution: fewer points to run
  o.point.attractor.settle = 1.0;  // the forced vertical response settles within it below v_cr
  o.point.attractor.window = 0.6;
  struct Case {
    double speed, beta;
    sweeps::WorstCase w;
  };
  // the bounce resonance in and out of phase (86 m/s, docs/model.md §17.4), one wheel, and
  // a speed away from it (the search's end admissible)
  for (const Case& c : {Case{86.0, 0.0, sweeps::WorstCase::both_wheels},
                        Case{86.0, std::numbers::pi, sweeps::WorstCase::both_wheels},
                        Case{86.0, 0.0, sweeps::WorstCase::one_wheel},
                        Case{150.0, 0.25 * std::numbers::pi, sweeps::WorstCase::both_wheels}}) {
    bool stopped = false;
    const sweeps::PhaseLimit ref = sweeps::phase_limit(p, c.speed, c.beta, c.w, o, stopped);
    ASSERT_FALSE(stopped);
    const sweeps::PhaseLimit g = sweeps::guided_phase_limit(p, c.speed, c.beta, c.w, o, stopped);
    ASSERT_FALSE(stopped);
    const std::string what = std::to_string(c.speed) + " m/s, beta " + std::to_string(c.beta);
    expect_same(g, ref, what);
    EXPECT_EQ(g.beta, ref.beta);
    EXPECT_EQ(g.worst_case, ref.worst_case);
    std::printf("%s: e_lim %.5g mm (%s), guided %d points, bisection %d\n", what.c_str(), ref.e_lim * 1e3,
                std::string(to_string(ref.limited_by)).c_str(), g.points, ref.points);
    if (ref.limited_by == LimitingCriterion::unloading)
      EXPECT_LE(g.points, 3) << what;  // the linear prediction's bracket, at most one correction
    else
      EXPECT_LE(g.points, ref.points) << what;
  }
}

TEST(GuidedPhaseLimit, GuidedToleranceEqualsTheToleranceOnTheTrackModel) {
  // the whole search (phase grid, one wheel, a refinement) at the resonance and below it:
  // every result but the count of points bit for bit
  Parameters p;
  p.vertical.model = VerticalModel::Track;
  sweeps::ToleranceOptions o = range();
  o.gpe_resolution = 2e-5;
  o.beta_points = 3;
  o.refine_levels = 1;
  o.speeds = {60.0, 86.0};
  o.point.attractor.settle = 1.0;
  o.point.attractor.window = 0.6;
  o.point.threads = 2;
  const std::vector<sweeps::ToleranceResult> ref = sweeps::gpe_tolerance(p, o);
  const std::vector<sweeps::ToleranceResult> g = sweeps::guided_gpe_tolerance(p, o);
  ASSERT_EQ(g.size(), ref.size());
  int points_ref = 0, points_g = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_TRUE(same_bits(g[i].e_tol, ref[i].e_tol)) << ref[i].speed;
    EXPECT_TRUE(same_bits(g[i].next_gpe, ref[i].next_gpe));
    EXPECT_TRUE(same_bits(g[i].worst_beta, ref[i].worst_beta));
    EXPECT_EQ(g[i].worst_case, ref[i].worst_case);
    EXPECT_EQ(g[i].limited_by, ref[i].limited_by);
    EXPECT_TRUE(same_bits(g[i].e_limit_reference_beta, ref[i].e_limit_reference_beta));
    ASSERT_EQ(g[i].phases.size(), ref[i].phases.size());
    for (std::size_t k = 0; k < ref[i].phases.size(); ++k) {
      EXPECT_TRUE(same_bits(g[i].phases[k].beta, ref[i].phases[k].beta));
      expect_same(g[i].phases[k], ref[i].phases[k], std::to_string(ref[i].speed) + " m/s, phase " + std::to_string(k));
    }
    points_ref += ref[i].points, points_g += g[i].points;
  }
  std::printf("points: guided %d, bisection %d\n", points_g, points_ref);
  EXPECT_LT(points_g, points_ref);
}
