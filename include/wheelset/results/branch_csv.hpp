#pragma once
// branch.csv: the continued hunting limit cycle (docs/model.md §10), one row per branch
// point: index, speed [m/s], period [s], amplitude [m], arclength [-], stable (0/1), the
// largest non-trivial Floquet modulus, the bifurcation detected before the point ("none"),
// Newton iterations, the six Floquet multipliers (mu<k>_re, mu<k>_im) and the section
// state x0_<name> [SI]. The same columns from `stability --nonlinear`, `bifurcation` and
// the paper's study.

#include <string>
#include <vector>

#include "wheelset/analysis/continuation.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

void write_branch_csv(const std::string& path, const std::vector<BranchPoint>& branch);
Table branch_table(const std::vector<BranchPoint>& branch);  // the file's rows in memory (table.hpp)

// Fills what the file holds: of the Floquet data only mu and max_modulus.
std::vector<BranchPoint> read_branch_csv(const std::string& path);

}  // namespace wheelset::results
