#pragma once
// The PSD of a track realisation beside its target spectrum (docs/model.md §28.9): Welch's
// estimate (analysis/psd.hpp, scipy.signal.welch's defaults) of each component of §28.2 over
// the realisation's grid, in m^2/(rad/m) over the spatial angular frequency Omega, and its
// averages over octave bands. One home for `wheelset run`'s irregularity_psd.csv and for the
// tests that hold a generated track to its spectrum.

#include <array>
#include <vector>

#include "wheelset/analysis/psd.hpp"
#include "wheelset/model/irregularity/track_irregularity.hpp"

namespace wheelset {

// Welch's estimate of every component and the spectrum it was generated from, at the bins
// Omega_k = 2 pi k / (nperseg step), k = 1 .. nperseg / 2 (the mean, k = 0, left out).
struct IrregularityPsd {
  std::vector<double> Omega;                                            // [rad/m]
  std::array<std::vector<double>, irregularity_components> estimated;   // Welch [m^2/(rad/m)]
  std::array<std::vector<double>, irregularity_components> target;      // §28.1 [m^2/(rad/m)]; NaN without one
  int segments = 0;            // Welch's half-overlapping segments
  double segment_length = 0;   // [m]
};

// Welch's options on a realisation's grid (docs/model.md §28.9): segments of the power of two
// of points at or below a sixteenth of the grid (31 half-overlapping segments on a grid of a
// power of two, the scatter of 31 averages), but at least the power of two of points that
// holds the longest wavelength `longest` [m] (so that the band's long end has bins), and at
// most the whole grid.
WelchOptions irregularity_welch_options(const TrackIrregularity& track, double longest);

// The longest wavelength of a track's settings [m]: the band's wavelength_max, the
// sinusoid's wavelength.
double longest_wavelength(const IrregularitySettings& settings) noexcept;

// The estimate of each component of `track`, the realisation of `settings`, and the target
// of its spectrum (erri_low, erri_high; NaN for a measured track or the sinusoid, which have
// none).
IrregularityPsd irregularity_psd(const TrackIrregularity& track, const IrregularitySettings& settings);

// The means of the estimate and of the target over the bins of one octave
// [Omega_low, 2 Omega_low).
struct OctaveBand {
  double Omega_low = 0, Omega_high = 0;  // [rad/m]
  int bins = 0;
  double estimated = 0, target = 0;      // [m^2/(rad/m)]
};

// The octaves from 2 pi / wavelength_max up while they end at or below 2 pi / wavelength_min
// [m], for component c.
std::vector<OctaveBand> octave_bands(const IrregularityPsd& psd, IrregularityComponent c, double wavelength_min,
                                     double wavelength_max);

}  // namespace wheelset
