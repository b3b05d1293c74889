#include "wheelset/wear/growth_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace wheelset::wear {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Least squares of y over the monomials 1, x, .., x^(p-1) of x = d / scale (scaled for
// conditioning); returns the coefficients in d.
std::array<double, 3> polyfit(const std::vector<double>& d, const std::vector<double>& y, int p, double scale) {
  const Eigen::Index m = static_cast<Eigen::Index>(d.size());
  Eigen::MatrixXd V(m, p);
  Eigen::VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double x = d[static_cast<std::size_t>(i)] / scale;
    double xp = 1.0;
    for (int k = 0; k < p; ++k, xp *= x) V(i, k) = xp;
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(b);
  std::array<double, 3> out{};
  double s = 1.0;
  for (int k = 0; k < p; ++k, s *= scale) out[static_cast<std::size_t>(k)] = c(k) / s;
  return out;
}

double model_value(GrowthModel m, const std::array<double, 3>& c, double d) {
  if (m == GrowthModel::Exponential) return c[0] * std::exp(c[1] * d);
  return c[0] + d * (c[1] + d * c[2]);
}

double model_rate(GrowthModel m, const std::array<double, 3>& c, double d) {
  if (m == GrowthModel::Exponential) return c[1] * model_value(m, c, d);
  return c[1] + 2.0 * c[2] * d;
}

// D > 0 with value(d + D) = 2 value(d); inf if the fit never doubles
double doubling_distance(GrowthModel m, const std::array<double, 3>& c, double d) {
  const double F = model_value(m, c, d);
  if (!(F > 0.0)) return nan;
  if (m == GrowthModel::Exponential) return c[1] > 0.0 ? std::numbers::ln2 / c[1] : inf;
  const double g = model_rate(m, c, d), q = c[2];  // q D^2 + g D - F = 0
  if (q == 0.0) return g > 0.0 ? F / g : inf;
  const double disc = g * g + 4.0 * q * F;
  if (disc < 0.0) return inf;
  const double r1 = (-g + std::sqrt(disc)) / (2.0 * q), r2 = (-g - std::sqrt(disc)) / (2.0 * q);
  double best = inf;
  for (double r : {r1, r2})
    if (r > 0.0) best = std::min(best, r);
  return best;
}

double residual_rms(GrowthModel m, const std::array<double, 3>& c, const std::vector<double>& d,
                    const std::vector<double>& y, int p) {
  double rss = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double e = y[i] - model_value(m, c, d[i]);
    rss += e * e;
  }
  return std::sqrt(rss / static_cast<double>(static_cast<int>(d.size()) - p));
}

double runaway_onset(const std::vector<double>& d, const std::vector<double>& y, double noise_floor) {
  // the first point from which every later interval runs away
  double onset = nan;
  for (std::size_t i = d.size(); i-- > 1;) {
    if (!(y[i] > noise_floor && y[i - 1] > noise_floor)) break;
    const double k = std::log(y[i] / y[i - 1]) / (d[i] - d[i - 1]);
    const double mid = 0.5 * (d[i] + d[i - 1]);
    if (!(k > runaway_rate() && k * mid > runaway_power)) break;
    onset = d[i];
  }
  return onset;
}

}  // namespace

double runaway_rate() noexcept { return std::numbers::ln2 / runaway_doubling_km; }

GrowthFit fit_growth(const std::vector<double>& d, const std::vector<double>& y, double noise_floor) {
  GrowthFit f;
  f.points = static_cast<int>(d.size());
  f.exponential_rate = nan;
  f.runaway_onset_km = runaway_onset(d, y, noise_floor);
  if (f.points < 3) {
    f.coefficients = {nan, nan, nan};
    f.rms_residual = f.growth_rate = f.doubling_distance_km = nan;
    return f;
  }
  const double scale = std::max(std::abs(d.back()), std::abs(d.front()));
  double ymax = 0.0;
  for (double v : y) ymax = std::max(ymax, std::abs(v));
  const double tie = 1e-9 * ymax;  // a fit with more coefficients must beat round-off

  f.model = GrowthModel::Linear;
  f.coefficients = polyfit(d, y, 2, scale);
  f.rms_residual = residual_rms(f.model, f.coefficients, d, y, 2);
  const auto consider = [&](GrowthModel m, const std::array<double, 3>& c, int p) {
    const double rms = residual_rms(m, c, d, y, p);
    if (rms < f.rms_residual - tie) {
      f.model = m;
      f.coefficients = c;
      f.rms_residual = rms;
    }
  };
  if (std::all_of(y.begin(), y.end(), [](double v) { return v > 0.0; })) {
    std::vector<double> ly(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) ly[i] = std::log(y[i]);
    const std::array<double, 3> l = polyfit(d, ly, 2, scale);
    const std::array<double, 3> c = {std::exp(l[0]), l[1], 0.0};
    f.exponential_rate = c[1];
    consider(GrowthModel::Exponential, c, 2);
  }
  if (f.points >= 4) consider(GrowthModel::Quadratic, polyfit(d, y, 3, scale), 3);
  f.growth_rate = model_rate(f.model, f.coefficients, d.back());
  f.doubling_distance_km = doubling_distance(f.model, f.coefficients, d.back());
  return f;
}

}  // namespace wheelset::wear
