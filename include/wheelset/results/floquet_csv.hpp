#pragma once
// floquet.csv of `wheelset stability` with a GPE: the forced periodic response over the
// scanned speeds (docs/model.md §10): speed [m/s], converged (0/1), the largest Floquet
// modulus [-], flange events per period, and the six multipliers (mu<k>_re, mu<k>_im).

#include <string>
#include <vector>

#include "wheelset/analysis/shooting.hpp"

namespace wheelset::results {

void write_floquet_csv(const std::string& path, const std::vector<ForcedScanPoint>& scan);

// Fills speed, converged, max_modulus, orbit.flange_events and orbit.floquet.mu.
std::vector<ForcedScanPoint> read_floquet_csv(const std::string& path);

}  // namespace wheelset::results
