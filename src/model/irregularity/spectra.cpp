#include "wheelset/model/irregularity/spectra.hpp"

namespace wheelset {

double erri_psd(const ErriSpectrumConstants& k, IrregularityComponent c, double Omega) noexcept {
  // docs/model.md §28.1: A Omega_c^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)), and for
  // cross level and gauge the factor Omega^2 / (Omega^2 + Omega_s^2)
  const double O2 = Omega * Omega;
  const double Oc2 = erri_Omega_c * erri_Omega_c;
  const double base = Oc2 / ((O2 + erri_Omega_r * erri_Omega_r) * (O2 + Oc2));
  const double high_pass = O2 / (O2 + erri_Omega_s * erri_Omega_s);
  switch (c) {
    case ALIGNMENT: return k.A_a * base;
    case LEVEL: return k.A_v * base;
    // the height difference 2 b phi of the rails, phi's PSD being A_v/b^2 times the form
    case CROSS_LEVEL: return 4.0 * k.A_v * base * high_pass;
    case GAUGE: return k.A_g * base * high_pass;
  }
  return 0.0;
}

double fra_psd(const FraSpectrumConstants& k, IrregularityComponent c, double Omega) noexcept {
  // docs/model.md §28.1: k A Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2)) for level and
  // alignment, 4 k A_v Omega_c^2 / ((Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2)) for cross
  // level (the rails' height difference) and gauge
  const double O2 = Omega * Omega;
  const double Oc2 = fra_Omega_c * fra_Omega_c;
  switch (c) {
    case ALIGNMENT: return fra_k * k.A_a * Oc2 / (O2 * (O2 + Oc2));
    case LEVEL: return fra_k * k.A_v * Oc2 / (O2 * (O2 + Oc2));
    case CROSS_LEVEL:
    case GAUGE: return 4.0 * fra_k * k.A_v * Oc2 / ((O2 + Oc2) * (O2 + k.Omega_s * k.Omega_s));
  }
  return 0.0;
}

double spectrum_psd(IrregularitySpectrum s, IrregularityComponent c, double Omega) noexcept {
  if (s == IrregularitySpectrum::erri_low) return erri_psd(erri_low_constants, c, Omega);
  if (s == IrregularitySpectrum::erri_high) return erri_psd(erri_high_constants, c, Omega);
  if (const FraSpectrumConstants* k = fra_class(s)) return fra_psd(*k, c, Omega);
  return 0.0;  // none, file, sinusoid
}

}  // namespace wheelset
