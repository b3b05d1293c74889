#pragma once
// creep_curve.csv of `wheelset creep --sweep` (docs/contact.md): the force of one contact
// patch over a swept creepage, one row per value, SI units.
//   comment "swept = xi_x | xi_y | phi"
//   xi_x, xi_y [-], phi [1/m], Fx, Fy [N], Mz [N m], Fx_over_muN, Fy_over_muN [-]

#include <string>
#include <vector>

#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

void write_creep_curve_csv(const std::string& path, Creepage swept, const std::vector<CreepPoint>& rows);
Table creep_curve_table(Creepage swept, const std::vector<CreepPoint>& rows);  // the file's rows in memory (table.hpp)
// The rows and the swept creepage (`swept` is set when non-null; throws if the file does
// not name it).
std::vector<CreepPoint> read_creep_curve_csv(const std::string& path, Creepage* swept = nullptr);

}  // namespace wheelset::results
