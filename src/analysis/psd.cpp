#include "wheelset/analysis/psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

// Eigen's FFT module, double precision (its default backend is a built-in KissFFT
// instantiated for double); Debian's libkissfft is float-only and too coarse for the
// scipy comparison to 1e-10.
#include <unsupported/Eigen/FFT>

namespace wheelset {

Spectrum welch_psd(const std::vector<double>& x, const WelchOptions& o) {
  const int n = static_cast<int>(x.size());
  if (n < 1) throw std::invalid_argument("welch: empty signal");
  if (!(o.fs > 0.0)) throw std::invalid_argument("welch: sampling frequency must be > 0");
  int nperseg = o.nperseg;
  if (nperseg < 1) throw std::invalid_argument("welch: nperseg must be >= 1");
  if (nperseg > n) nperseg = n;  // scipy: "nperseg = len(x)" (with a warning)
  const int noverlap = o.noverlap < 0 ? nperseg / 2 : o.noverlap;
  if (noverlap >= nperseg) throw std::invalid_argument("welch: noverlap must be < nperseg");
  const int nfft = o.nfft < 0 ? nperseg : o.nfft;
  if (nfft < nperseg) throw std::invalid_argument("welch: nfft must be >= nperseg");

  // periodic Hann window, scipy.signal.get_window('hann', nperseg)
  std::vector<double> win(static_cast<std::size_t>(nperseg));
  double win_sq = 0.0;
  for (int i = 0; i < nperseg; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / nperseg);
    win_sq += win[i] * win[i];
  }
  const double scale = 1.0 / (o.fs * win_sq);  // density scaling

  const int step = nperseg - noverlap;
  const int nseg = (n - noverlap) / step;  // scipy's _fft_helper segment count
  const int nbins = nfft / 2 + 1;
  Spectrum s;
  s.segments = nseg;
  s.frequency.resize(static_cast<std::size_t>(nbins));
  for (int k = 0; k < nbins; ++k) s.frequency[k] = k * o.fs / nfft;
  s.density.assign(static_cast<std::size_t>(nbins), 0.0);

  Eigen::FFT<double> fft;
  std::vector<double> seg(static_cast<std::size_t>(nfft), 0.0);
  std::vector<std::complex<double>> X;
  for (int k = 0; k < nseg; ++k) {
    const int start = k * step;
    double mean = 0.0;
    for (int i = 0; i < nperseg; ++i) mean += x[start + i];
    mean /= nperseg;
    for (int i = 0; i < nperseg; ++i) seg[i] = (x[start + i] - mean) * win[i];
    for (int i = nperseg; i < nfft; ++i) seg[i] = 0.0;
    fft.fwd(X, seg);  // real input: full spectrum; bins 0..nfft/2 used
    for (int b = 0; b < nbins; ++b) s.density[b] += std::norm(X[b]);
  }
  for (int b = 0; b < nbins; ++b) {
    // one-sided: double every bin but DC and (even nfft) Nyquist
    const bool single = (b == 0) || (nfft % 2 == 0 && b == nbins - 1);
    s.density[b] *= scale * (single ? 1.0 : 2.0) / std::max(nseg, 1);
  }
  return s;
}

double peak_frequency(const Spectrum& s) {
  if (s.density.size() < 2) return 0.0;
  std::size_t best = 1;
  for (std::size_t i = 2; i < s.density.size(); ++i)
    if (s.density[i] > s.density[best]) best = i;
  return s.frequency[best];
}

}  // namespace wheelset
