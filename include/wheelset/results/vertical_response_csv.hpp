#pragma once
// vertical_response.csv: the dynamic wheel load amplitude per unit GPE over speed, rigid
// model and track model in and in anti-phase (docs/model.md §21.3), one row per speed:
//   speed [m/s], rotation_frequency [Hz], rigid_load_per_gpe, track_in_phase_load_per_gpe,
//   track_anti_phase_load_per_gpe [N/m]

#include <string>
#include <vector>

#include "wheelset/analysis/vertical_response.hpp"

namespace wheelset::results {

void write_vertical_response_csv(const std::string& path, const std::vector<LoadAmplitudePoint>& points);
std::vector<LoadAmplitudePoint> read_vertical_response_csv(const std::string& path);

}  // namespace wheelset::results
