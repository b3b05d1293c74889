#pragma once
// Adaptive refinement of the stability map, `wheelset map --refine L` (docs/model.md §24).
// The grid subsampled by 2^L in each axis (its last row and column included) runs first;
// then, level by level, every cell whose run points (its corners, and any point on its
// edges that a neighbouring cell ran) differ in class or flags is halved in each axis and
// the new corners run, down to the grid's own spacing. A point never run takes the class
// and flags of its cell's (equal) corners and is marked inferred. Each level is one batch
// of the point runner planned from the records of the levels before, so the refined map
// depends only on the points' results (docs/model.md §18): not on threads, ranks or resume.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "wheelset/sweeps/stability_map.hpp"

namespace wheelset::sweeps {

// The largest L for a grid of n_speeds x n_gpes points: the first L whose step 2^L reaches
// the extent n - 1 of the longer axis (a larger L gives the same coarse grid, its corners).
int max_refine_levels(std::size_t n_speeds, std::size_t n_gpes);

// Throws std::invalid_argument naming `option` unless 0 <= levels <= max_refine_levels.
void check_refine_levels(int levels, std::size_t n_speeds, std::size_t n_gpes, const std::string& option);

// The refinement of an n_rows x n_cols grid (point index row * n_cols + col), whatever a
// point is. run(indices) runs the points of one level (ascending indices) and returns false
// if it was stopped; same(a, b) says whether two run points agree in class and flags.
using RunGridPoints = std::function<bool(const std::vector<std::size_t>&)>;
using SameGridPoints = std::function<bool(std::size_t, std::size_t)>;

struct GridRefinement {
  // per point: the run point whose class it takes (the point itself if it ran)
  std::vector<std::size_t> class_source;
  // points run by each level, the coarse grid first
  std::vector<std::size_t> level_points;
};

// std::nullopt if a level was stopped. levels must pass check_refine_levels.
std::optional<GridRefinement> refine_grid(std::size_t n_rows, std::size_t n_cols, int levels,
                                          const RunGridPoints& run, const SameGridPoints& same);

// Whether two points agree in everything a refinement compares: the class and every flag
// of map.csv (lift and h_lift, h_hunting, flag_YQ, flag_SumY, flag_lift, flag_unloading,
// admissible), so that an inferred point's map.csv row has only measured flags.
bool same_class_and_flags(const MapPoint& a, const MapPoint& b);

// A point not run, at (speed, gpe), from its cell's corner `corner`: the class and flags of
// the corner, the numbers nan (not computed), inferred.
MapPoint inferred_point(const MapPoint& corner, double speed, double gpe);

// The map over o's grid refined from o.refine_levels (stability_map with refine_levels >= 0
// calls it). progress gets (points run so far, that plus the rest of the current level).
// When stopped, only the points run so far have a class.
std::vector<MapPoint> refined_stability_map(const Parameters& p, const MapOptions& o,
                                            const std::function<void(std::size_t, std::size_t)>& progress = {},
                                            PointRunner<MapPoint>* runner = nullptr);

}  // namespace wheelset::sweeps
