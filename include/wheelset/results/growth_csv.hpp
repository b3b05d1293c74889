#pragma once
// growth.csv of a wear run (docs/wear.md): the fitted out-of-roundness growth of each
// wheel and harmonic order (wear/growth_analysis.hpp), one row per wheel and order:
//   wheel (L/R), order (0: peak-to-peak OOR; 1..8: harmonic amplitude), model (linear,
//   quadratic, exponential), a [m], b [m/km; exponential: 1/km], c [m/km^2],
//   rms_residual [m], growth_rate [m/km], exponential_rate [1/km], doubling_distance_km,
//   runaway_onset_km [km] (nan: none), points

#include <string>
#include <vector>

#include "wheelset/results/table.hpp"
#include "wheelset/wear/growth_analysis.hpp"

namespace wheelset::results {

struct GrowthRow {
  int wheel = 0;  // 0 = L, 1 = R
  int order = 0;  // 0: peak-to-peak OOR, else the harmonic order
  wear::GrowthFit fit;
};

void write_growth_csv(const std::string& path, const std::vector<GrowthRow>& rows);
Table growth_table(const std::vector<GrowthRow>& rows);  // the file's rows in memory (table.hpp)
std::vector<GrowthRow> read_growth_csv(const std::string& path);

}  // namespace wheelset::results
