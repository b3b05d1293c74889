// Adaptive refinement of the stability map (`map --refine L`, docs/model.md §24): the
// refinement of a grid against classes known in closed form, and a small map refined
// against the same map with every point run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "wheelset/sweeps/map_refinement.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/results/map_csv.hpp"

namespace wheelset {
namespace {

TEST(MapRefinement, LevelsAreBoundedByTheGrid) {
  // 2^L reaches the longer axis' extent n - 1 at L = ceil(log2(n - 1))
  EXPECT_EQ(sweeps::max_refine_levels(100, 100), 7);  // 2^7 = 128 >= 99
  EXPECT_EQ(sweeps::max_refine_levels(9, 9), 3);      // 2^3 = 8 = 8
  EXPECT_EQ(sweeps::max_refine_levels(3, 100), 7);
  EXPECT_EQ(sweeps::max_refine_levels(2, 2), 0);
  EXPECT_EQ(sweeps::max_refine_levels(1, 1), 0);
  EXPECT_NO_THROW(sweeps::check_refine_levels(3, 9, 9, "--refine"));
  EXPECT_THROW(sweeps::check_refine_levels(4, 9, 9, "--refine"), std::invalid_argument);
  EXPECT_THROW(sweeps::check_refine_levels(-1, 9, 9, "--refine"), std::invalid_argument);
}

// A grid whose class is known everywhere: refine it, with run() recording the points.
struct Synthetic {
  Synthetic(std::size_t n_rows, std::size_t n_cols, std::function<int(std::size_t, std::size_t)> classes)
      : rows(n_rows), cols(n_cols), truth(std::move(classes)) {}
  std::size_t rows, cols;
  std::function<int(std::size_t, std::size_t)> truth;
  std::vector<std::size_t> run_points;
  int batches = 0;

  sweeps::GridRefinement refine(int levels) {
    const auto plan = sweeps::refine_grid(rows, cols, levels, [&](const std::vector<std::size_t>& batch) {
      ++batches;
      run_points.insert(run_points.end(), batch.begin(), batch.end());
      return true;
    }, [&](std::size_t a, std::size_t b) { return class_of(a) == class_of(b); });
    EXPECT_TRUE(plan.has_value());
    return *plan;
  }
  int class_of(std::size_t i) const { return truth(i / cols, i % cols); }
  // the point and its 8 neighbours (inside the grid) have one class
  bool neighbours_agree(std::size_t r, std::size_t c) const {
    for (std::size_t a = r == 0 ? 0 : r - 1; a <= std::min(r + 1, rows - 1); ++a)
      for (std::size_t b = c == 0 ? 0 : c - 1; b <= std::min(c + 1, cols - 1); ++b)
        if (truth(a, b) != truth(r, c)) return false;
    return true;
  }
};

TEST(MapRefinement, RegionsWiderThanACellComeOutRight) {
  // two smooth regions (a disc and a band) on grids of 2^k + 1 and of other sizes: every
  // point whose neighbours share its class gets it, and a point is never run twice
  for (const auto& [n_rows, n_cols, levels] : {std::tuple{65, 65, 3}, std::tuple{100, 37, 3}, std::tuple{100, 100, 2}}) {
    const int rows = n_rows, cols = n_cols;
    Synthetic g{std::size_t(rows), std::size_t(cols), [rows, cols](std::size_t r, std::size_t c) {
      const double x = double(r) / rows - 0.4, y = double(c) / cols - 0.55;
      return (x * x + y * y < 0.09 ? 1 : 0) + (double(c) / cols > 0.8 - 0.3 * double(r) / rows ? 2 : 0);
    }};
    const sweeps::GridRefinement plan = g.refine(levels);
    const std::set<std::size_t> unique(g.run_points.begin(), g.run_points.end());
    EXPECT_EQ(unique.size(), g.run_points.size());
    std::size_t wrong = 0;
    for (std::size_t r = 0; r < g.rows; ++r)
      for (std::size_t c = 0; c < g.cols; ++c) {
        const std::size_t i = r * g.cols + c;
        if (g.neighbours_agree(r, c)) wrong += g.class_of(plan.class_source[i]) != g.class_of(i);
        if (plan.class_source[i] == i) EXPECT_TRUE(unique.count(i));
        else EXPECT_TRUE(unique.count(plan.class_source[i]) && !unique.count(i));
      }
    EXPECT_EQ(wrong, 0u) << rows << " x " << cols;
    // the boundaries are lines, so the runs are far fewer than the points
    EXPECT_LT(double(unique.size()), 0.5 * double(g.rows * g.cols)) << rows << " x " << cols;
    EXPECT_GE(g.batches, levels + 1);
  }
}

TEST(MapRefinement, LevelZeroRunsEveryPointAtOnce) {
  Synthetic g{7, 5, [](std::size_t r, std::size_t c) { return int(r + c) % 2; }};
  const sweeps::GridRefinement plan = g.refine(0);
  EXPECT_EQ(g.batches, 1);
  EXPECT_EQ(g.run_points.size(), 35u);
  for (std::size_t i = 0; i < 35; ++i) EXPECT_EQ(plan.class_source[i], i);
}

TEST(MapRefinement, AnIslandInsideACellIsMissed) {
  // the stated limit (docs/model.md §24): one point of another class inside a cell whose
  // corners agree is never run; from 17 x 17 at L = 3 only the 3 x 3 coarse grid runs
  Synthetic g{17, 17, [](std::size_t r, std::size_t c) { return r == 4 && c == 5 ? 1 : 0; }};
  const sweeps::GridRefinement plan = g.refine(3);
  EXPECT_EQ(g.run_points.size(), 9u);
  EXPECT_EQ(g.class_of(plan.class_source[4 * 17 + 5]), 0);
  // on the coarse grid it would be found and its cells refined down to it
  Synthetic on_grid{17, 17, [](std::size_t r, std::size_t c) { return r == 8 && c == 8 ? 1 : 0; }};
  const sweeps::GridRefinement found = on_grid.refine(3);
  for (std::size_t i = 0; i < 17 * 17; ++i) EXPECT_EQ(on_grid.class_of(found.class_source[i]), on_grid.class_of(i));
}

TEST(MapRefinement, AnEdgePointRunByANeighbourRefinesTheCell) {
  // the cell [0,8] x [0,8] has equal corners, but its neighbour [0,8] x [8,16] is refined
  // and runs (4, 8) on the shared edge, of the other class: the first cell is then refined too
  Synthetic g{9, 17, [](std::size_t r, std::size_t c) { return (c >= 8 && r >= 3 && r <= 5) || c == 16 ? 1 : 0; }};
  const sweeps::GridRefinement plan = g.refine(3);
  for (std::size_t r = 0; r < 9; ++r) EXPECT_EQ(g.class_of(plan.class_source[r * 17 + 7]), g.truth(r, 7)) << r;
  EXPECT_TRUE(std::count(g.run_points.begin(), g.run_points.end(), std::size_t(4 * 17 + 4)));
}

// A map.csv row with its `inferred` column, as the file holds it.
std::string refined_rows(const std::vector<sweeps::MapPoint>& map, const std::string& name) {
  const std::string path = testing::TempDir() + name;
  results::write_map_csv(path, map);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// 9 x 9 over the example map's range (20-240 m/s x 0-1 mm, beta = 45 deg) with short runs at
// rtol 1e-6: cheap (CTest, 0.5 s), with the example's boundaries (hunting above v_cr, lift
// at large GPE and speed).
sweeps::MapOptions small_map(int threads) {
  sweeps::MapOptions o;
  for (int i = 0; i < 9; ++i) o.speeds.push_back(20.0 + 220.0 * i / 8);
  for (int j = 0; j < 9; ++j) o.gpes.push_back(1e-3 * j / 8);
  o.beta = std::numbers::pi / 4;
  o.attractor.flow = dopri5_settings(1e-6, 1e-10, 2e-3);
  o.attractor.settle = 1.5;
  o.attractor.window = 1.0;
  o.threads = threads;
  return o;
}

TEST(MapRefinement, SmallMapAgreesWithTheFullMap) {
  const std::vector<sweeps::MapPoint> full = sweeps::stability_map(Parameters{}, small_map(2));
  sweeps::MapOptions o = small_map(2);
  o.refine_levels = 2;
  const std::vector<sweeps::MapPoint> refined = sweeps::stability_map(Parameters{}, o);
  o.threads = 1;
  const std::vector<sweeps::MapPoint> one_thread = sweeps::stability_map(Parameters{}, o);
  // the refined map does not depend on the threads
  EXPECT_EQ(refined_rows(refined, "refined_2.csv"), refined_rows(one_thread, "refined_1.csv"));
  ASSERT_EQ(refined.size(), full.size());
  std::set<std::string> classes;
  std::size_t inferred = 0, wrong = 0;
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = 0; j < 9; ++j) {
      const sweeps::MapPoint& a = refined[i * 9 + j];
      const sweeps::MapPoint& b = full[i * 9 + j];
      classes.insert(std::string(to_string(b.map_class)) + (b.flag_lift ? " lift" : "") + (b.flag_YQ ? " YQ" : "") + (b.flag_SumY ? " SumY" : ""));
      EXPECT_TRUE(a.in_refined_map);
      if (!a.inferred) {
        // a run point is the full map's point (docs/model.md §18)
        EXPECT_EQ(results::map_point_record(a), results::map_point_record(b));
        continue;
      }
      ++inferred;
      EXPECT_TRUE(std::isnan(a.from_rest.max_abs_y) && std::isnan(a.from_hunting_state.max_SumY));
      bool neighbours_agree = true;
      for (std::size_t k = i == 0 ? 0 : i - 1; k <= std::min<std::size_t>(i + 1, 8); ++k)
        for (std::size_t l = j == 0 ? 0 : j - 1; l <= std::min<std::size_t>(j + 1, 8); ++l)
          neighbours_agree = neighbours_agree && sweeps::same_class_and_flags(full[k * 9 + l], b);
      if (neighbours_agree) wrong += !sweeps::same_class_and_flags(a, b);
    }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(inferred, 0u);
  // where every point agrees, gpe_limit.csv is the full map's
  std::size_t differ = 0;
  for (std::size_t i = 0; i < full.size(); ++i) differ += !sweeps::same_class_and_flags(refined[i], full[i]);
  if (differ == 0) {
    const auto a = sweeps::gpe_limits(refined, o), b = sweeps::gpe_limits(full, o);
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_TRUE(a[i].any == b[i].any && a[i].gpe_limit == b[i].gpe_limit && a[i].limited_by == b[i].limited_by);
  }
  // the map is not one class (stable, hunting above v_cr, lift at large GPE and speed), so
  // refinement had work to do
  EXPECT_GE(classes.size(), 3u);
  for (const std::string& c : classes) std::printf("%s; ", c.c_str());
  std::printf("%zu of 81 inferred\n", inferred);
  // map.csv keeps the column: read back, the inferred points are marked and their numbers nan
  const std::string path = testing::TempDir() + "refined_read.csv";
  results::write_map_csv(path, refined);
  const std::vector<sweeps::MapPoint> back = results::read_map_csv(path);
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].inferred, refined[i].inferred);
    EXPECT_EQ(back[i].map_class, refined[i].map_class);
    EXPECT_EQ(std::isnan(back[i].from_rest.max_YQ), refined[i].inferred);
  }
}

}  // namespace
}  // namespace wheelset
