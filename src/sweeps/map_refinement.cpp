#include "wheelset/sweeps/map_refinement.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace wheelset::sweeps {

int max_refine_levels(std::size_t n_speeds, std::size_t n_gpes) {
  const std::size_t extent = std::max(n_speeds, n_gpes);
  int levels = 0;
  while (extent > 1 && (std::size_t{1} << levels) < extent - 1) ++levels;
  return levels;
}

void check_refine_levels(int levels, std::size_t n_speeds, std::size_t n_gpes, const std::string& option) {
  if (levels < 0) throw std::invalid_argument(option + ": must be >= 0 (the number of levels), got " + std::to_string(levels));
  const int most = max_refine_levels(n_speeds, n_gpes);
  if (levels > most)
    throw std::invalid_argument(option + ": at most " + std::to_string(most) + " for a grid of " +
                                std::to_string(n_speeds) + " x " + std::to_string(n_gpes) + " points (2^L = " +
                                std::to_string(std::size_t{1} << most) + " spans it), got " + std::to_string(levels));
}

namespace {

// A closed range of indices along one axis of the grid.
struct Span {
  std::size_t lo = 0, hi = 0;
};

// A cell of the grid: the closed rectangle of rows x cols.
struct Cell {
  Span rows, cols;
};

// 0, step, 2 step, ... and the last index n - 1.
std::vector<std::size_t> coarse_axis(std::size_t n, std::size_t step) {
  std::vector<std::size_t> a;
  for (std::size_t i = 0; i < n; i += step) a.push_back(i);
  if (a.back() != n - 1) a.push_back(n - 1);
  return a;
}

std::vector<Span> spans_between(const std::vector<std::size_t>& a) {
  if (a.size() == 1) return {{a[0], a[0]}};
  std::vector<Span> s;
  for (std::size_t k = 0; k + 1 < a.size(); ++k) s.push_back({a[k], a[k + 1]});
  return s;
}

// A span is halved while it has a point between its ends.
std::vector<Span> halves(Span s) {
  if (s.hi - s.lo < 2) return {s};
  const std::size_t mid = s.lo + (s.hi - s.lo) / 2;
  return {{s.lo, mid}, {mid, s.hi}};
}

bool has_inner_points(const Cell& c) { return c.rows.hi - c.rows.lo >= 2 || c.cols.hi - c.cols.lo >= 2; }

class Grid {
 public:
  Grid(std::size_t n_rows, std::size_t n_cols) : n_cols_(n_cols), ran_(n_rows * n_cols, 0) {}
  std::size_t index(std::size_t row, std::size_t col) const { return row * n_cols_ + col; }
  bool ran(std::size_t i) const { return ran_[i] != 0; }
  void mark_run(const std::vector<std::size_t>& batch) {
    for (std::size_t i : batch) ran_[i] = 1;
  }

  // All run points of the closed cell agree: its corners and what its neighbours ran on its edges.
  bool uniform(const Cell& c, const SameGridPoints& same) const {
    const std::size_t first = index(c.rows.lo, c.cols.lo);
    for (std::size_t r = c.rows.lo; r <= c.rows.hi; ++r)
      for (std::size_t k = c.cols.lo; k <= c.cols.hi; ++k) {
        const std::size_t i = index(r, k);
        if (ran(i) && i != first && !same(first, i)) return false;
      }
    return true;
  }

  void add_corners_not_run(const Cell& c, std::vector<std::size_t>& batch) const {
    for (std::size_t r : {c.rows.lo, c.rows.hi})
      for (std::size_t k : {c.cols.lo, c.cols.hi})
        if (!ran(index(r, k))) batch.push_back(index(r, k));
  }

 private:
  std::size_t n_cols_;
  std::vector<char> ran_;
};

void sort_unique(std::vector<std::size_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::optional<GridRefinement> refine_grid(std::size_t n_rows, std::size_t n_cols, int levels,
                                          const RunGridPoints& run, const SameGridPoints& same) {
  check_refine_levels(levels, n_rows, n_cols, "refine_grid");
  if (n_rows == 0 || n_cols == 0) return GridRefinement{};
  Grid grid(n_rows, n_cols);
  const std::size_t step = std::size_t{1} << levels;
  const std::vector<std::size_t> rows = coarse_axis(n_rows, step), cols = coarse_axis(n_cols, step);
  std::vector<Cell> cells;
  for (Span r : spans_between(rows))
    for (Span c : spans_between(cols)) cells.push_back({r, c});
  std::vector<std::size_t> batch;
  for (std::size_t r : rows)
    for (std::size_t c : cols) batch.push_back(grid.index(r, c));
  GridRefinement out;
  for (bool split = true; split;) {
    // one level: run its points, then halve every cell whose run points differ; a cell
    // taken as uniform is checked again at the next level, as its neighbours may have run
    // points on its edges since
    if (!batch.empty()) {
      if (!run(batch)) return std::nullopt;
      grid.mark_run(batch);
      out.level_points.push_back(batch.size());
    }
    batch.clear();
    split = false;
    std::vector<Cell> next;
    for (const Cell& c : cells) {
      if (!has_inner_points(c) || grid.uniform(c, same)) {
        next.push_back(c);
        continue;
      }
      split = true;
      for (Span r : halves(c.rows))
        for (Span k : halves(c.cols)) {
          next.push_back({r, k});
          grid.add_corners_not_run(next.back(), batch);
        }
    }
    cells = std::move(next);
    sort_unique(batch);
  }
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  out.class_source.assign(n_rows * n_cols, none);
  for (std::size_t i = 0; i < out.class_source.size(); ++i)
    if (grid.ran(i)) out.class_source[i] = i;
  // the cells now cover the grid, and a point on the edge of two is in both, which agree
  for (const Cell& c : cells)
    for (std::size_t r = c.rows.lo; r <= c.rows.hi; ++r)
      for (std::size_t k = c.cols.lo; k <= c.cols.hi; ++k)
        if (out.class_source[grid.index(r, k)] == none) out.class_source[grid.index(r, k)] = grid.index(c.rows.lo, c.cols.lo);
  return out;
}

bool same_class_and_flags(const MapPoint& a, const MapPoint& b) {
  return a.map_class == b.map_class && a.from_rest.wheel_lift == b.from_rest.wheel_lift &&
         a.from_hunting_state.wheel_lift == b.from_hunting_state.wheel_lift &&
         a.hunting_from_hunting_state == b.hunting_from_hunting_state &&
         a.flag_YQ == b.flag_YQ && a.flag_SumY == b.flag_SumY && a.flag_lift == b.flag_lift &&
         a.flag_unloading == b.flag_unloading && a.admissible == b.admissible;
}

MapPoint inferred_point(const MapPoint& corner, double speed, double gpe) {
  constexpr double not_computed = std::numeric_limits<double>::quiet_NaN();
  MapPoint q = corner;
  q.speed = speed;
  q.gpe = gpe;
  for (SafetyEnvelope* e : {&q.from_rest, &q.from_hunting_state})
    e->max_abs_y = e->flange_contact_fraction = e->max_YQ = e->max_SumY = not_computed;
  if (q.has_unloading) q.max_unloading = not_computed;
  q.in_refined_map = true;
  q.inferred = true;
  return q;
}

std::vector<MapPoint> refined_stability_map(const Parameters& p, const MapOptions& o,
                                            const std::function<void(std::size_t, std::size_t)>& progress,
                                            PointRunner<MapPoint>* runner) {
  const std::size_t ng = o.gpes.size();
  std::vector<MapPoint> grid(o.speeds.size() * ng);
  std::size_t points_run = 0;
  const RunGridPoints run = [&](const std::vector<std::size_t>& batch) {
    const auto level_progress = [&](std::size_t done, std::size_t count) {
      if (progress) progress(points_run + done, points_run + count);
    };
    const std::vector<MapPoint> points = stability_map_points(p, o, batch, level_progress, runner);
    points_run += batch.size();
    for (std::size_t k = 0; k < batch.size(); ++k) {
      if (points[k].map_class == MapClass::not_computed) return false;
      grid[batch[k]] = points[k];
      grid[batch[k]].in_refined_map = true;
    }
    return true;
  };
  const std::optional<GridRefinement> plan = refine_grid(o.speeds.size(), ng, o.refine_levels, run,
      [&](std::size_t a, std::size_t b) { return same_class_and_flags(grid[a], grid[b]); });
  if (!plan) return grid;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (plan->class_source[i] != i) grid[i] = inferred_point(grid[plan->class_source[i]], o.speeds[i / ng], o.gpes[i % ng]);
  return grid;
}

}  // namespace wheelset::sweeps
