#pragma once
// irregularity_psd.csv of `wheelset run` on an irregular track (docs/model.md §28.9): one row
// per Welch bin of the realisation written to irregularity.csv, SI units:
//   Omega [rad/m], then per component of §28.2 (alignment, level, cross_level, gauge)
//   <component>_psd (Welch's estimate) and <component>_target (the spectrum of §28.1, nan for
//   a measured track or the sinusoid) [m^2/(rad/m)]
// Read by the run's figure (figures/plot_run.cpp).

#include <filesystem>
#include <string>

#include "wheelset/analysis/irregularity_psd.hpp"

namespace wheelset::results {

void write_irregularity_psd_csv(const std::string& path, const IrregularityPsd& psd);
// The file read back (segments and segment_length are not in it: 0).
IrregularityPsd read_irregularity_psd_csv(const std::string& path);

// The files of a run on the irregular track of `settings` in dir: irregularity.csv (the
// realisation) and irregularity_psd.csv (its PSD beside the target).
void write_irregularity_files(const std::filesystem::path& dir, const IrregularitySettings& settings);

}  // namespace wheelset::results
