#pragma once
// Initial out-of-roundness as the user writes it (docs/wear.md): harmonics as text, and a
// measured profile as a CSV of (angle, radius deviation).
//
// CSV format: optional '#' comment lines, then a header naming the units,
//   angle_deg | angle_rad , deviation_m | deviation_mm | deviation_um
// then one point per line. Angles are taken mod 360 deg; two points at the same angle
// are refused.

#include <string>
#include <string_view>
#include <vector>

#include "wheelset/wear/wear_settings.hpp"

namespace wheelset::input {

// Parses "ORDER: AMPLITUDE[, PHASE]; ..." e.g. "2: 20 um, 30 deg; 3: 5 um" (phase
// default 0). Throws std::invalid_argument with the reason.
std::vector<ProfileHarmonic> parse_harmonics(std::string_view text);

// Reads a measured profile CSV; throws std::runtime_error "path:line: reason".
MeasuredProfile read_measured_profile(const std::string& path);

}  // namespace wheelset::input
