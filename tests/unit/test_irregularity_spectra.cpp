// Track irregularities (docs/model.md §28): the generated realisations against their target
// spectra (Welch's PSD in octave bands, the variance against the spectrum's integral), the
// ERRI constants against GENSYS's tabulated ORE B176 high level, the FRA classes against two
// public transcriptions and the order of their track quality, the reproducibility of a
// (seed, realisation) pair, and the measured-track path against an analytic sinusoid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelset/analysis/irregularity_psd.hpp"
#include "wheelset/model/irregularity/track_irregularity.hpp"

using namespace wheelset;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

IrregularitySettings long_track(IrregularitySpectrum s) {
  IrregularitySettings o;
  o.spectrum = s;
  o.seed = 11;
  o.realisation = 3;
  o.length = 20000.0;  // [m]: harmonics every 1/20000 1/m, 167 in the longest octave (60-120 m)
  return o;
}

// Simpson's rule of the target spectrum over [a, b] [rad/m] with n (even) intervals.
double integral(IrregularitySpectrum s, IrregularityComponent c, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double sum = spectrum_psd(s, c, a) + spectrum_psd(s, c, b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * spectrum_psd(s, c, a + i * h);
  return sum * h / 3.0;
}

}  // namespace

// The constants of the issue against GENSYS's table of the ORE B176 high level (program
// TRC_IPSD's manual, gensys.se/doc_html/trc_ipsd.html), which gives the PSD in m^2/(1/m) at
// wavenumbers f [1/m]: S_f(f) = 2 pi S_Omega(2 pi f). Its values are printed to 5 digits.
TEST(IrregularitySpectra, ErriHighLevelMatchesGensysTable) {
  struct Row {
    double f, lateral, vertical;  // [1/m], [m^2/(1/m)]
  };
  const Row rows[] = {{0.02, 2.3194e-4, 4.0897e-4}, {0.1, 6.1608e-6, 1.0863e-5}, {0.2, 7.3333e-7, 1.2931e-6}};
  for (const Row& r : rows) {
    const double O = two_pi * r.f;
    EXPECT_NEAR(two_pi * erri_psd(erri_high_constants, ALIGNMENT, O), r.lateral, 5e-4 * r.lateral) << r.f;
    EXPECT_NEAR(two_pi * erri_psd(erri_high_constants, LEVEL, O), r.vertical, 5e-4 * r.vertical) << r.f;
  }
}

// The FRA classes' PSDs against two public transcriptions of the tables (docs/model.md §28.1),
// each in its own form, in the tables' cm^2 rad/m:
// - a MATLAB script of classes 5 and 6 ("usanew"), in the wavelength l [m]: vertical and
//   alignment k A 100 / (2 pi ((2 pi / (Omega_c l))^2 + 1)), cross level and gauge
//   2 k A_v 100 / (pi l^2 L_c^2 (1/l^2 + 1/L_c^2)(1/l^2 + 1/L_s^2)) with L = 2 pi / Omega, in
//   mm^2 per (rad/m) divided by l^2, so that l^2 times it is the PSD over the wavenumber
//   1/l, S_f = 2 pi S_Omega (as it plots);
// - a bridge-vehicle program's vertical profile of classes 1-6, 0.25 A_v Omega_c^2 /
//   (Omega^2 (Omega^2 + Omega_c^2)) in m^2/(rad/m) with A_v in m^2 rad/m (0.2095e-4, 0.0339e-4).
// The forms are algebraically the same; the check is of the constants, their units and the
// factors 4 k, 2 pi and 100, to rounding.
TEST(IrregularitySpectra, FraClassesMatchTheirTranscriptions) {
  struct Class {
    IrregularitySpectrum s;
    double A_v, A_a, Omega_s;  // [cm^2 rad/m], [cm^2 rad/m], [rad/m] as the script gives them
  };
  const double k = 0.25, Omega_c = 0.8245, mm2 = 1e-6;  // [-], [rad/m], [m^2/mm^2]
  const double L_c = two_pi / Omega_c;
  for (const Class& c : {Class{IrregularitySpectrum::fra5, 0.2095, 0.0762, 0.8209},
                         Class{IrregularitySpectrum::fra6, 0.0339, 0.0339, 0.4380}}) {
    const double L_s = two_pi / c.Omega_s;
    for (double l : {1.5, 5.0, 20.0, 60.0, 120.0}) {  // [m]
      const double O = two_pi / l;
      const double vertical = 100 * k * c.A_v / (two_pi * std::pow(two_pi / (Omega_c * l), 2) + two_pi);
      const double lateral = 100 * k * c.A_a / (two_pi * std::pow(two_pi / (Omega_c * l), 2) + two_pi);
      const double crossed = 100 * 2 * k * c.A_v /
                             (std::numbers::pi * l * l * L_c * L_c * (1 / (l * l) + 1 / (L_c * L_c)) * (1 / (l * l) + 1 / (L_s * L_s)));
      EXPECT_NEAR(spectrum_psd(c.s, LEVEL, O) / (vertical * l * l * mm2 / two_pi), 1.0, 1e-12) << l;
      EXPECT_NEAR(spectrum_psd(c.s, ALIGNMENT, O) / (lateral * l * l * mm2 / two_pi), 1.0, 1e-12) << l;
      EXPECT_NEAR(spectrum_psd(c.s, CROSS_LEVEL, O) / (crossed * l * l * mm2 / two_pi), 1.0, 1e-12) << l;
      EXPECT_EQ(spectrum_psd(c.s, GAUGE, O), spectrum_psd(c.s, CROSS_LEVEL, O)) << l;
    }
  }
  // the second transcription's vertical profile, classes 1-6
  const double irreg_fun_A_v[] = {1.2107e-4, 1.0181e-4, 0.6816e-4, 0.5376e-4, 0.2095e-4, 0.0339e-4};  // [m^2 rad/m]
  const IrregularitySpectrum classes[] = {IrregularitySpectrum::fra1, IrregularitySpectrum::fra2, IrregularitySpectrum::fra3,
                                          IrregularitySpectrum::fra4, IrregularitySpectrum::fra5, IrregularitySpectrum::fra6};
  for (int i = 0; i < 6; ++i)
    for (double l : {1.5, 5.0, 20.0, 60.0, 120.0}) {  // [m]
      const double O = two_pi / l;
      EXPECT_NEAR(spectrum_psd(classes[i], LEVEL, O) /
                      (0.25 * irreg_fun_A_v[i] * Omega_c * Omega_c / (O * O) / (O * O + Omega_c * Omega_c)),
                  1.0, 1e-12) << "class " << i + 1 << " at " << l << " m";
    }
}

// What the rows of the FRA table must satisfy, beyond the transcriptions (classes 1-4's A_a
// and Omega_s have none, docs/model.md §28.1): a class of a higher number is a better track,
// so over the 1-120 m band the variance of the level, the alignment and the cross level falls
// strictly from class 1 to class 6; and the printed table's class 2 alignment constant is
// class 1's level constant.
TEST(IrregularitySpectra, FraClassesAreOrderedByTrackQuality) {
  const IrregularitySpectrum classes[] = {IrregularitySpectrum::fra1, IrregularitySpectrum::fra2, IrregularitySpectrum::fra3,
                                          IrregularitySpectrum::fra4, IrregularitySpectrum::fra5, IrregularitySpectrum::fra6};
  const double lo = two_pi / 120.0, hi = two_pi / 1.0;  // [rad/m]
  for (IrregularityComponent c : {LEVEL, ALIGNMENT, CROSS_LEVEL})
    for (int i = 0; i + 1 < 6; ++i)
      EXPECT_GT(integral(classes[i], c, lo, hi), integral(classes[i + 1], c, lo, hi))
          << irregularity_component_names[c] << ": class " << i + 1 << " against " << i + 2;
  EXPECT_EQ(fra2_constants.A_a, fra1_constants.A_v);
  for (IrregularitySpectrum s : classes) EXPECT_TRUE(generated_spectrum(s)) << to_string(s);
}

// Welch's PSD of each component of a 20 km realisation, averaged over the octave bands that
// lie inside the 1-120 m band, within 15 % of the target averaged over the same bins (the
// tolerance the issue states; the sum of harmonics has exact amplitudes, so what remains is
// Welch's estimate, 31 half-overlapping segments, and the Hann window's leakage at the
// band's edges); and the variance equals the spectrum's integral over the band to 3 %. The
// PSD is irregularity_psd's, the code of `wheelset run`'s irregularity_psd.csv (§28.9).
TEST(IrregularitySpectra, GeneratedRealisationsFollowTheirSpectra) {
  for (IrregularitySpectrum s : {IrregularitySpectrum::erri_low, IrregularitySpectrum::erri_high, IrregularitySpectrum::fra5,
                                 IrregularitySpectrum::fra6}) {
    const IrregularitySettings o = long_track(s);
    const TrackIrregularity track(o);
    ASSERT_EQ(irregularity_welch_options(track, o.wavelength_max).nperseg, 1 << 15);  // segments of 1250 m: 10 bins in the longest octave
    const IrregularityPsd psd = irregularity_psd(track, o);
    EXPECT_EQ(psd.segments, 31);
    for (int c = 0; c < irregularity_components; ++c) {
      const auto comp = static_cast<IrregularityComponent>(c);
      const std::vector<OctaveBand> bands = octave_bands(psd, comp, o.wavelength_min, o.wavelength_max);
      ASSERT_EQ(bands.size(), 6u);  // 120-60, ..., 3.75-1.875 m
      double lowest = 1e300, highest = 0.0;
      for (const OctaveBand& b : bands) {
        lowest = std::min(lowest, b.estimated / b.target), highest = std::max(highest, b.estimated / b.target);
        ASSERT_GE(b.bins, 8);
        EXPECT_NEAR(b.estimated / b.target, 1.0, 0.15)
            << to_string(s) << " " << irregularity_component_names[c] << " octave from " << b.Omega_low << " rad/m";
      }
      std::printf("  %s %s: octave ratios %.4f to %.4f\n", std::string(to_string(s)).c_str(),
                  std::string(irregularity_component_names[c]).c_str(), lowest, highest);
      const std::vector<double>& x = track.grid(comp);
      double var = 0.0, mean = 0.0;
      for (double v : x) mean += v;
      mean /= static_cast<double>(x.size());
      for (double v : x) var += (v - mean) * (v - mean);
      var /= static_cast<double>(x.size());
      const double expected = integral(s, comp, two_pi / o.wavelength_max, two_pi / o.wavelength_min);
      EXPECT_NEAR(var / expected, 1.0, 0.03) << to_string(s) << " " << irregularity_component_names[c];
      std::printf("  %s %s: variance / integral %.4f\n", std::string(to_string(s)).c_str(),
                  std::string(irregularity_component_names[c]).c_str(), var / expected);
    }
  }
}

// A (seed, realisation) pair gives the same track bit for bit; another realisation or seed
// gives another track; the scale multiplies the amplitudes.
TEST(IrregularitySpectra, SeedAndRealisationReproduceTheTrack) {
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::erri_high;
  o.length = 500.0;
  o.seed = 42;
  o.realisation = 7;
  const TrackIrregularity a(o), b(o);
  for (int c = 0; c < irregularity_components; ++c) {
    const auto comp = static_cast<IrregularityComponent>(c);
    ASSERT_EQ(a.grid(comp), b.grid(comp));
    EXPECT_EQ(a.value(comp, 123.456), b.value(comp, 123.456));
  }
  IrregularitySettings other = o;
  other.realisation = 8;
  EXPECT_NE(TrackIrregularity(other).grid(ALIGNMENT), a.grid(ALIGNMENT));
  other = o;
  other.seed = 43;
  EXPECT_NE(TrackIrregularity(other).grid(ALIGNMENT), a.grid(ALIGNMENT));
  other = o;
  other.scale = 2.0;
  const TrackIrregularity doubled(other);
  for (std::size_t i = 0; i < a.points(); i += 97)
    EXPECT_DOUBLE_EQ(doubled.grid(LEVEL)[i], 2.0 * a.grid(LEVEL)[i]);
}

// A measured track of pure sinusoids: the realisation reproduces them, their slopes and
// curvatures between the grid points (the cubic Hermite interpolant at 16 points per
// shortest wavelength: error below 1e-4 of the amplitude), and a sinusoid outside the band
// is removed.
TEST(IrregularitySpectra, MeasuredSinusoidIsReproducedBetweenGridPoints) {
  // one name per process: ctest -j runs the tests of this executable at once
  const std::string name = "wheelset_track_sine_" + std::to_string(::getpid()) + ".csv";
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  const double L = 400.0, lambda = 25.0, A = 2e-3, lambda_out = 0.5;  // [m]
  {
    std::ofstream f(path);
    f << "s [m],alignment [mm],level [m],cross_level,gauge [mm]\n";
    f.precision(17);
    const int n = 8000;
    for (int i = 0; i < n; ++i) {
      const double s = L * i / n;
      const double a = A * std::sin(two_pi * s / lambda);
      f << s << "," << 1e3 * a << "," << A * std::cos(two_pi * s / lambda) << ","
        << 1e-4 * std::sin(two_pi * s / lambda_out) << "," << 1e3 * 0.5 * a << "\n";
    }
  }
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::file;
  o.measured = read_measured_track(path);
  std::filesystem::remove(path);
  const TrackIrregularity t(o);
  EXPECT_DOUBLE_EQ(t.length(), L);
  const double k = two_pi / lambda;
  for (double s = 3.3; s < 2.0 * L; s += 7.77) {
    EXPECT_NEAR(t.value(ALIGNMENT, s), A * std::sin(k * s), 1e-4 * A) << s;
    EXPECT_NEAR(t.slope(ALIGNMENT, s), A * k * std::cos(k * s), 1e-3 * A * k) << s;
    EXPECT_NEAR(t.value(LEVEL, s), A * std::cos(k * s), 1e-4 * A) << s;
    EXPECT_NEAR(t.curvature(LEVEL, s), -A * k * k * std::cos(k * s), 1e-4 * A * k * k) << s;
    EXPECT_NEAR(t.value(GAUGE, s), 0.5 * A * std::sin(k * s), 1e-4 * A) << s;
    EXPECT_NEAR(t.value(CROSS_LEVEL, s), 0.0, 1e-12) << s;  // 0.5 m < wavelength_min
    const RailOffsets r = t.rails(s);
    EXPECT_NEAR(r.lateral[0], 1.25 * A * std::sin(k * s), 1e-4 * A);
    EXPECT_NEAR(r.lateral[1], 0.75 * A * std::sin(k * s), 1e-4 * A);
  }
}

TEST(IrregularitySpectra, MeasuredTrackReaderRefusesBadFiles) {
  // one name per process: ctest -j runs the tests of this executable at once
  const std::string name = "wheelset_track_bad_" + std::to_string(::getpid()) + ".csv";
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  auto write = [&](const char* text) {
    std::ofstream f(path);
    f << text;
  };
  auto message = [&]() -> std::string {
    try {
      read_measured_track(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  write("s,alignment,level,cross_level\n0,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n");
  EXPECT_NE(message().find("no column 'gauge'"), std::string::npos) << message();
  write("s,alignment [kg],level,cross_level,gauge\n0,0,0,0,0\n1,0,0,0,0\n2,0,0,0,0\n3,0,0,0,0\n");
  EXPECT_NE(message().find("column 'alignment'"), std::string::npos) << message();
  write("s,alignment,level,cross_level,gauge\n0,0,0,0,0\n1,0,0,0,0\n1,0,0,0,0\n3,0,0,0,0\n");
  EXPECT_NE(message().find(":4: column 's': the distance must increase"), std::string::npos) << message();
  write("s,alignment,level,cross_level,gauge\n0,0,0,0,0\n1,0,inf,0,0\n2,0,0,0,0\n3,0,0,0,0\n");
  EXPECT_NE(message().find(":3: column 'level': not a finite number"), std::string::npos) << message();
  std::filesystem::remove(path);
}
