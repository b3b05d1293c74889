#pragma once
// Initial out-of-roundness of the wheels for `wheelset wear` (docs/wear.md):
// R_j,k = r0 + radius_offset_j + sum_n A_n cos(n sigma_k - phi_n) + measured_j(sigma_k),
// at the segment centres sigma_k. A measured profile is a CSV of (angle, radius
// deviation) with any number of points in any angular spacing; it is resampled onto the
// segment centres by a periodic cubic spline through the measured points.
//
// CSV format: optional '#' comment lines, then a header naming the units,
//   angle_deg | angle_rad , deviation_m | deviation_mm | deviation_um
// then one point per line. Angles are taken mod 360 deg; two points at the same angle
// are refused.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/io/scenario.hpp"

namespace wheelset::wear {

// Parses "ORDER: AMPLITUDE[, PHASE]; ..." e.g. "2: 20 um, 30 deg; 3: 5 um" (phase
// default 0). Throws std::invalid_argument with the reason.
std::vector<ProfileHarmonic> parse_harmonics(std::string_view text);

struct MeasuredProfile {
  std::vector<double> angle;      // [rad] in [0, 2*pi), strictly increasing
  std::vector<double> deviation;  // radius deviation [m]
};

// Reads a measured profile CSV; throws std::runtime_error "path:line: reason".
MeasuredProfile read_measured_profile(const std::string& path);

// Values of the periodic cubic spline through the measured points at the n_seg
// segment centres [m].
std::vector<double> resample_onto_segments(const MeasuredProfile& profile, int n_seg);

// Segment radii of both wheels at the start [m] (index LEFT, RIGHT). Relative CSV paths
// are taken relative to the directory of the scenario file (s.source). Throws
// ScenarioError naming the file and key.
std::array<std::vector<double>, 2> initial_radii(const Scenario& s);

// Checks of the [wear] section that only the wear run needs (n_seg >= 17 to resolve the
// harmonic orders 1..8, gpe_angle a whole number of segments, profile files readable).
// Throws ScenarioError.
void validate_for_wear(const Scenario& s);

// gpe_angle as a whole number of segments in [0, n_seg).
int gpe_shift_segments(const Scenario& s);

}  // namespace wheelset::wear
