#pragma once
// eigen.csv: the root locus of the centred wheelset (e = 0, docs/model.md §10), one row per
// speed and mode: speed [m/s], mode index, re and im of the eigenvalue [1/s],
// frequency_hz [Hz], damping_ratio [-].

#include <string>
#include <vector>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

void write_eigen_csv(const std::string& path, const std::vector<RootLocusPoint>& locus);
Table eigen_table(const std::vector<RootLocusPoint>& locus);  // the file's rows in memory (table.hpp)

// Fills lambda, frequency and damping of each mode (the file holds no mode shapes).
std::vector<RootLocusPoint> read_eigen_csv(const std::string& path);

}  // namespace wheelset::results
