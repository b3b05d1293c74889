#pragma once
// reprofiling.csv of a wear run with reprofiling cycles (docs/wear.md, docs/model.md §19):
// one row per turning of the wheelset:
//   reprofiling (1, 2, ...), step, trigger (the limit: reprofiling_limit_oor or
//   reprofiling_limit_harmonic), distance_km, interval_km (since the previous turning or the
//   start), worn_mass_L, worn_mass_R (removed by wear in that interval) [kg],
//   machined_mass_L, machined_mass_R (removed by the cut) [kg], radius_after [m]

#include <string>
#include <vector>

#include "wheelset/results/table.hpp"
#include "wheelset/wear/reprofiling.hpp"

namespace wheelset::results {

void write_reprofiling_csv(const std::string& path, const std::vector<wear::Reprofiling>& rows);
Table reprofiling_table(const std::vector<wear::Reprofiling>& rows);  // the file's rows in memory (table.hpp)
std::vector<wear::Reprofiling> read_reprofiling_csv(const std::string& path);

}  // namespace wheelset::results
