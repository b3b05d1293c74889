#pragma once
// Growth of the out-of-roundness over distance (docs/model.md §15, docs/wear.md): for a
// series A(d) (the peak-to-peak OOR, or the amplitude of one harmonic order, at the end of
// each wear step) three least-squares fits
//   linear       A = a + b d
//   quadratic    A = a + b d + c d^2
//   exponential  A = a exp(b d)        (fitted as ln A = ln a + b d; needs every A > 0)
// and the best of them: the smallest residual standard error sqrt(RSS / (m - p)) with RSS
// in A, m points, p coefficients; a fit with more coefficients must be better by more than
// round-off (1e-9 of max |A|) to win. From the best fit: the growth rate at the last point
// dA/dd [m/km] and the doubling distance from the last point [km] (the distance after which
// the fit reaches twice its last value; infinite if it never does). The runaway onset is the
// first distance from which on the local exponential rate k = d(ln A)/dd between
// consecutive points exceeds, in every later interval, both runaway_rate (a doubling within
// 50,000 km) and runaway_power/d (faster than any growth A ~ d^p with p <= 4 from zero: an
// order that appears from nothing grows like d^2 to d^3 in the paper's cases without running
// away), with A above a noise floor (amplitudes of round-off size
// change by large factors between points without growing).

#include <array>
#include <string_view>
#include <vector>

#include "wheelset/model/enum_names.hpp"

namespace wheelset::wear {

enum class GrowthModel { Linear, Quadratic, Exponential };
inline constexpr EnumName<GrowthModel> growth_model_names[] = {
    {GrowthModel::Linear, "linear"}, {GrowthModel::Quadratic, "quadratic"}, {GrowthModel::Exponential, "exponential"}};
constexpr std::span<const EnumName<GrowthModel>> enum_names(GrowthModel) noexcept { return growth_model_names; }
using wheelset::to_string;  // the name table's, beside wear's own to_string(WearEnd)
constexpr bool parse_growth_model(std::string_view text, GrowthModel& out) noexcept { return parse(text, out); }

inline constexpr double runaway_doubling_km = 50000.0;  // [km]
inline constexpr double runaway_power = 4.0;            // [-]
double runaway_rate() noexcept;                          // ln 2 / runaway_doubling_km [1/km]

struct GrowthFit {
  GrowthModel model = GrowthModel::Linear;  // the best fit
  std::array<double, 3> coefficients{};     // a [m], b [m/km or 1/km], c [m/km^2] (0 unless quadratic)
  double rms_residual = 0.0;                // residual standard error of the best fit [m]
  double growth_rate = 0.0;                 // dA/dd at the last point [m/km]
  double exponential_rate = 0.0;            // b of the exponential fit [1/km] (NaN if not fitted)
  double doubling_distance_km = 0.0;        // from the last point [km]; inf: never
  double runaway_onset_km = 0.0;            // NaN: no runaway in the series
  int points = 0;
};

// distance_km strictly increasing, at least 3 points (else points < 3 and NaN results);
// noise_floor [m]: values at or below it are not taken for a runaway.
GrowthFit fit_growth(const std::vector<double>& distance_km, const std::vector<double>& value, double noise_floor);

}  // namespace wheelset::wear
