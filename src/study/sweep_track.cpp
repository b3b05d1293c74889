#include "wheelset/study/sweep_track.hpp"

#include "wheelset/model/irregularity/spectra.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace wheelset::study {

void fit_track_to_sweep(Scenario& s, const std::vector<double>& speeds, const sweeps::MapOptions& mo) {
  IrregularitySettings& track = s.parameters.irregularity;
  if (!generated_spectrum(track.spectrum) || speeds.empty() || s.keys_set.count("track.length") > 0) return;
  const double top = *std::max_element(speeds.begin(), speeds.end());
  track.length = std::max(top * (mo.attractor.settle + mo.attractor.window), track.wavelength_max);
}

sweeps::TrackRealisations track_realisations_of(const Scenario& s, long long count, const std::string& statistic,
                                                const std::string& count_name) {
  sweeps::TrackRealisations t;
  t.statistic = sweeps::parse_track_statistic(statistic);
  if (count == 0) return t;
  if (count < 0) throw std::invalid_argument(count_name + ": must be >= 1");
  if (!generated_spectrum(s.parameters.irregularity.spectrum))
    throw std::invalid_argument(count_name + ": needs a generated track, [track] irregularity = \"erri_low\", "
                                "\"erri_high\" or \"fra1\" ... \"fra6\" in " + s.source +
                                " (a measured track or a sinusoid has one realisation)");
  t.count = static_cast<std::uint64_t>(count);
  return t;
}

}  // namespace wheelset::study
