#pragma once
// Power spectral density by Welch's method (docs/model.md §10), defined to equal
// scipy.signal.welch with its defaults: periodic ("DFT-even") Hann window, 50 % overlap,
// constant (mean) detrend per segment, one-sided spectrum, density scaling, mean over
// segments. The FFT is Eigen's FFT module (unsupported/Eigen/FFT, Debian libeigen3-dev)
// in double precision; Debian's libkissfft ships only a float build, which cannot reach
// the 1e-10 agreement with scipy that tests/unit/test_psd.cpp demands.

#include <vector>

namespace wheelset {

struct WelchOptions {
  double fs = 1.0;      // sampling frequency [Hz]
  int nperseg = 256;    // segment length [samples]; clipped to the signal length as scipy does
  int noverlap = -1;    // overlap [samples]; -1: nperseg/2
  int nfft = -1;        // FFT length [samples] (>= nperseg, zero padded); -1: nperseg
};

struct Spectrum {
  std::vector<double> frequency;  // [Hz], k fs/nfft for k = 0..nfft/2
  std::vector<double> density;    // [unit^2/Hz] of the signal's unit
  int segments = 0;               // averaged segments
};

// Throws std::invalid_argument on an empty signal or inconsistent options.
Spectrum welch_psd(const std::vector<double>& x, const WelchOptions& o);

// Frequency of the largest density, the DC bin excluded [Hz] (0 for fewer than 2 bins).
double peak_frequency(const Spectrum& s);

}  // namespace wheelset
