#pragma once
// The GPE tolerance over every phase (docs/model.md §16): per speed, the largest e_tol such
// that every wheelset with e_L, e_R <= e_tol and any phase beta passes every criterion of the
// stability map (stable from rest and from the hunting state, no flange contact, Y/Q, SumY,
// no wheel lift; sweeps/stability_map.hpp).
//
// The search (docs/model.md §16.1):
//  - below instability the response is, to first order, linear in the two unbalance forces,
//    and a convex measure of a linear response takes its maximum over the square
//    0 <= e_L, e_R <= e at a vertex: (e, e) at some beta, or one wheel alone, (e, 0) (whose
//    mirror image (0, e) is equivalent and which does not depend on beta);
//  - beta and -beta are mirror images (left and right swap), so beta in [0, pi] suffices;
//  - for each beta of a grid, and for the one-wheel vertex, the limit e_lim is found by
//    bisection in e; the grid is refined around its minimum; e_tol is the smallest e_lim.
// Every bisection is independent of the others, so they run on the point pool and the
// result does not depend on the thread count. The stages (the wheelset without eccentricity
// at each speed, the first phase grid, each refinement level) are batches of one runner,
// each batch's record a PhaseLimit.

#include <atomic>
#include <string>
#include <vector>

#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/model/enum_names.hpp"

namespace wheelset::sweeps {

struct ToleranceOptions {
  std::vector<double> speeds;     // [m/s]
  double gpe_max = 2e-3;          // upper end of the search in e [m]
  double gpe_resolution = 1e-5;   // bisection ends when the bracket is narrower [m]
  int beta_points = 13;           // phases of the first grid over [0, pi] (>= 2)
  int refine_levels = 3;          // halvings of the grid spacing around its minimum
  double reference_beta = 0.0;    // the single phase of `wheelset map` to compare with [rad]
  MapOptions point;               // attractor settings, hunting start, threads, stop flag
};

// How the worst case of a speed is built.
enum class WorstCase { both_wheels, one_wheel };
inline constexpr EnumName<WorstCase> worst_case_names[] = {{WorstCase::both_wheels, "both_wheels"},
                                                          {WorstCase::one_wheel, "one_wheel"}};
constexpr std::span<const EnumName<WorstCase>> enum_names(WorstCase) noexcept { return worst_case_names; }
// throws std::invalid_argument "unknown worst case 'x' (both_wheels, one_wheel)"
inline WorstCase parse_worst_case(const std::string& text) { return parse_or_throw<WorstCase>(text, "worst case"); }

// The parameters of one point of the search: e on both wheels at the phase beta, or on the
// left wheel alone (e [m], beta [rad]).
Parameters tolerance_parameters(const Parameters& p0, double e, double beta, WorstCase w);

// The limit of one phase (or of the one-wheel vertex): e_lim is admissible, next_gpe is not.
struct PhaseLimit {
  double beta = 0.0;            // [rad] (one wheel: 0)
  WorstCase worst_case = WorstCase::both_wheels;
  double e_lim = 0.0;           // largest admissible e found [m]
  double next_gpe = 0.0;        // smallest inadmissible e found [m] (0: none up to gpe_max)
  LimitingCriterion limited_by = LimitingCriterion::none;  // at next_gpe (limiting_criterion), search_end if none
  int points = 0;               // map points evaluated
};

struct ToleranceResult {
  double speed = 0.0;           // [m/s]
  bool any = false;             // e = 0 is admissible at this speed
  double e_tol = 0.0;           // [m]
  double worst_beta = 0.0;      // phase of the binding limit [rad]
  WorstCase worst_case = WorstCase::both_wheels;
  double next_gpe = 0.0;        // [m]
  LimitingCriterion limited_by = LimitingCriterion::none;  // the criterion that binds
  double reference_beta = 0.0;  // [rad]
  double e_limit_reference_beta = 0.0;  // the single-phase limit, e_L = e_R [m]
  int points = 0;               // map points evaluated for this speed
  std::vector<PhaseLimit> phases;  // every phase searched, in order of beta, then the one-wheel vertex
};

// The phase folded into [0, pi] by the mirror symmetry beta -> -beta [rad].
double fold_phase(double beta);

// Bisection for one phase limit at one speed, starting from e = 0 admissible.
PhaseLimit phase_limit(const Parameters& p, double speed, double beta, WorstCase worst_case,
                       const ToleranceOptions& o, bool& stopped);

// Every speed, in the order of o.speeds. When o.point.attractor.stop is set the search ends
// within the point it runs and the result is empty (a partial search answers nothing).
// progress gets (phase searches finished, their expected number). The stages run as batches
// on runner (default: o.point.threads threads of this process); the first batch holds one
// record per speed, the point e = 0 (e_lim = 0, limited_by its criterion, none if admissible).
std::vector<ToleranceResult> gpe_tolerance(const Parameters& p, const ToleranceOptions& o,
                                           const PointProgress& progress = {},
                                           PointRunner<PhaseLimit>* runner = nullptr);

// The number of phase searches of the first grid, over every speed whose point e = 0 is
// admissible at most: the most points any batch of the search holds.
std::size_t first_grid_searches(const ToleranceOptions& o);

}  // namespace wheelset::sweeps
