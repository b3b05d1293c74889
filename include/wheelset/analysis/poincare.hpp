#pragma once
// Poincare sections (docs/model.md §10): stroboscopic at the rotation period T for the
// forced system, the plane ydot = 0 with y > 0 (crossed from ydot > 0 to ydot < 0, i.e. at
// the maxima of y) for the autonomous one. Used on the fly by analysis/attractor.hpp (on the
// integrator's dense output) and on sampled time series by `wheelset analyze`.

#include <vector>

#include "wheelset/model/state.hpp"

namespace wheelset {

struct SectionPoint {
  double t = 0.0;             // time of the section point [s]
  State x = State::Zero();    // state there (SI)
};

// Sections of a uniformly or non-uniformly sampled trajectory (t increasing), by linear
// interpolation between samples (the accuracy is that of the sampling).
std::vector<SectionPoint> stroboscopic_section(const std::vector<double>& t, const std::vector<State>& x,
                                               double period, double t_from = 0.0);
std::vector<SectionPoint> plane_section(const std::vector<double>& t, const std::vector<State>& x,
                                        double t_from = 0.0);

// Largest distance in y [m] between consecutive section points (0 with fewer than 2 points):
// zero for a periodic response seen stroboscopically at its own period.
double section_spread_y(const std::vector<SectionPoint>& pts, std::size_t from = 0, std::size_t to = ~std::size_t(0));

}  // namespace wheelset
