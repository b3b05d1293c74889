#pragma once
// floquet.csv of `wheelset stability` with a GPE: the forced periodic response over the
// scanned speeds (docs/model.md §10): speed [m/s], converged (0/1), the largest Floquet
// modulus [-], flange events per period, and the six multipliers (mu<k>_re, mu<k>_im).

#include <string>
#include <vector>

#include "wheelset/analysis/shooting.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

void write_floquet_csv(const std::string& path, const std::vector<ForcedScanPoint>& scan);
Table floquet_table(const std::vector<ForcedScanPoint>& scan);  // the file's rows in memory (table.hpp)

// Fills speed, converged, max_modulus, orbit.flange_events and orbit.floquet.mu.
std::vector<ForcedScanPoint> read_floquet_csv(const std::string& path);

}  // namespace wheelset::results
