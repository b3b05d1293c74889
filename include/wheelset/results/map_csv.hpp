#pragma once
// map.csv (one row per point of a stability map, docs/stability.md) and gpe_limit.csv (the
// largest admissible GPE per speed) of `wheelset map` and the paper's Fig. 5. SI units.

#include <string>
#include <vector>

#include "wheelset/analysis/stability_map.hpp"

namespace wheelset::io {

void write_map_csv(const std::string& path, const std::vector<MapPoint>& map);
std::vector<MapPoint> read_map_csv(const std::string& path);

void write_gpe_limit_csv(const std::string& path, const std::vector<GpeLimit>& limits);
std::vector<GpeLimit> read_gpe_limit_csv(const std::string& path);

}  // namespace wheelset::io
