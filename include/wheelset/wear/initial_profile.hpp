#pragma once
// Initial out-of-roundness of the wheels for the wear loop (docs/wear.md):
// R_j,k = r0 + radius_offset_j + sum_n A_n cos(n sigma_k - phi_n) + measured_j(sigma_k),
// at the segment centres sigma_k. A measured profile (any number of points in any
// angular spacing) is resampled onto the segment centres by a periodic cubic spline
// through the measured points.

#include <array>
#include <vector>

#include "wheelset/model/parameters.hpp"
#include "wheelset/wear/wear_settings.hpp"

namespace wheelset::wear {

// Values of the periodic cubic spline through the measured points at the n_seg
// segment centres [m].
std::vector<double> resample_onto_segments(const MeasuredProfile& profile, int n_seg);

// Segment radii of both wheels at the start [m] (index LEFT, RIGHT).
std::array<std::vector<double>, 2> initial_radii(const Parameters& p, const WearSettings& w);

// gpe_angle [rad] as a whole number of segments in [0, n_seg).
int gpe_shift_segments(int n_seg, double gpe_angle);

}  // namespace wheelset::wear
