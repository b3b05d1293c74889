// summary.json's track object on a bogie or a car (docs/model.md §29.12, §28.6).
#include "wheelset/results/vehicle_track_statistics.hpp"

#include <algorithm>
#include <stdexcept>

#include "wheelset/analysis/track_statistics.hpp"
#include "wheelset/results/track_statistics_json.hpp"

namespace wheelset::results {

namespace {

void take_larger(ExtremeStatistics& worst, const ExtremeStatistics& e) {
  worst.max = std::max(worst.max, e.max);
  worst.p99_85 = std::max(worst.p99_85, e.p99_85);
}

}  // namespace

nlohmann::ordered_json vehicle_track_statistics_json(const IrregularitySettings& settings, Vehicle v, double speed,
                                                     const std::function<std::vector<double>(const std::string&)>& column) {
  const std::vector<double> t = column("t");
  if (t.size() < 2) throw std::runtime_error("fewer than 2 samples for the track statistics");
  std::vector<TrackStatistics> per_wheelset;
  for (int i = 1; i <= wheelset_count(v); ++i) {
    const std::string w = "wheelset" + std::to_string(i) + ".";
    SafetySeries s;
    s.speed = speed;
    s.sample_interval = t[1] - t[0];
    s.YQ[0] = column(w + "YQ_L");
    s.YQ[1] = column(w + "YQ_R");
    s.SumY = column(w + "SumY");
    s.Q[0] = column(w + "N_L");
    s.Q[1] = column(w + "N_R");
    per_wheelset.push_back(track_statistics(s));
  }
  TrackStatistics worst = per_wheelset.front();
  for (const TrackStatistics& e : per_wheelset) {
    for (int j = 0; j < 2; ++j) {
      take_larger(worst.YQ_2m[j], e.YQ_2m[j]);
      take_larger(worst.YQ[j], e.YQ[j]);
      take_larger(worst.Q[j], e.Q[j]);
    }
    take_larger(worst.SumY_2m, e.SumY_2m);
    take_larger(worst.SumY, e.SumY);
  }
  nlohmann::ordered_json j = track_statistics_json(settings, worst);
  for (std::size_t i = 0; i < per_wheelset.size(); ++i) {
    nlohmann::ordered_json w = track_statistics_json(settings, per_wheelset[i]);
    for (const char* shared : {"irregularity", "seed", "realisation", "section_m", "sliding_window_m",
                               "sliding_window_samples"})
      w.erase(shared);
    j["wheelset" + std::to_string(i + 1)] = w;
  }
  return j;
}

}  // namespace wheelset::results
