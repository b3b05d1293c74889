#pragma once
// summary.json's `track` object of a bogie's or a car's run on an irregular track
// (docs/model.md §29.12, §28.6): each wheelset's statistics of §28.6 from its own columns of
// timeseries.csv (`wheelsetK.YQ_L`, `.YQ_R`, `.SumY`, `.N_L`, `.N_R`), under `wheelsetK`, and
// at the top each statistic's largest over the wheelsets (the worst wheel, as §29.5a).

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/model/irregularity/track_irregularity.hpp"
#include "wheelset/model/vehicle/parameters.hpp"

namespace wheelset::results {

// column(name) gives timeseries.csv's column `name` (the rows in memory or read back);
// the sample interval is t[1] - t[0]. speed [m/s].
nlohmann::ordered_json vehicle_track_statistics_json(const IrregularitySettings& settings, Vehicle v, double speed,
                                                     const std::function<std::vector<double>(const std::string&)>& column);

}  // namespace wheelset::results
