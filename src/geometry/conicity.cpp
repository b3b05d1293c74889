// EN 15302 Annex B equivalent conicity (docs/model.md §26.4).
#include "wheelset/geometry/conicity.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "wheelset/geometry/profile.hpp"

namespace wheelset::geometry {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// S(y) = integral of Delta r from the first point: exact for the piecewise-linear Delta r
// (a quadratic on each segment).
class IntegratedDeltaR {
 public:
  explicit IntegratedDeltaR(const DeltaR& t) : t_(t), F_(t.y.size(), 0.0) {
    for (std::size_t i = 1; i < t.y.size(); ++i)
      F_[i] = F_[i - 1] + 0.5 * (t.delta_r[i] + t.delta_r[i - 1]) * (t.y[i] - t.y[i - 1]);
  }
  double operator()(double y) const {
    const auto& Y = t_.y;
    auto it = std::upper_bound(Y.begin(), Y.end(), y);
    std::size_t i = it == Y.begin() ? 0 : static_cast<std::size_t>(it - Y.begin()) - 1;
    i = std::min(i, Y.size() - 2);
    const double h = Y[i + 1] - Y[i], s = y - Y[i];
    const double d0 = t_.delta_r[i], d1 = t_.delta_r[i + 1];
    return F_[i] + d0 * s + (d1 - d0) * s * s / (2 * h);
  }

 private:
  const DeltaR& t_;
  std::vector<double> F_;
};

}  // namespace

double equivalent_conicity(const DeltaR& t, double amplitude) {
  if (t.y.size() < 2 || !(amplitude > 0)) return nan;
  const double lo0 = t.y.front(), hi0 = t.y.back() - 2 * amplitude;
  if (!(hi0 > lo0)) return nan;
  const IntegratedDeltaR F(t);
  // turning points y1 < y2 = y1 + 2 amplitude with S(y1) = S(y2): the motion's energy
  // (psi^2 ~ C - S) vanishes at both (docs/model.md §26.4)
  auto H = [&](double y1) { return F(y1 + 2 * amplitude) - F(y1); };
  double lo = lo0, hi = hi0, Hlo = H(lo), Hhi = H(hi);
  if (!(Hlo < 0 && Hhi > 0)) return nan;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi), Hm = H(mid);
    (Hm < 0 ? lo : hi) = mid;
    (Hm < 0 ? Hlo : Hhi) = Hm;
  }
  const double y1 = 0.5 * (lo + hi), ym = y1 + amplitude, C = F(y1);
  // half wavelength over sqrt(e r0): I = integral dy / sqrt(C - S(y)), with
  // y = ym - amplitude cos(theta), which takes the inverse square roots out of the ends
  constexpr int n = 4000;
  double I = 0;
  for (int k = 0; k < n; ++k) {
    const double th = M_PI * (k + 0.5) / n;
    const double g = C - F(ym - amplitude * std::cos(th));
    if (!(g > 0)) return nan;  // Delta r does not turn the motion back inside
    I += amplitude * std::sin(th) / std::sqrt(g);
  }
  I *= M_PI / n;
  // wavelength 2 pi sqrt(e r0 / tan gamma_e) = 2 sqrt(e r0) I
  return (M_PI / I) * (M_PI / I);
}

std::vector<ConicityPoint> conicity_curve(const DeltaR& t, const std::vector<double>& amplitudes) {
  std::vector<ConicityPoint> out;
  for (double a : amplitudes) {
    const double c = equivalent_conicity(t, a);
    if (std::isfinite(c)) out.push_back({a, c});
  }
  return out;
}

std::vector<double> standard_amplitudes() {
  std::vector<double> a;
  for (int i = 5; i <= 100; ++i) a.push_back(i * 1e-4);
  return a;
}

double linearised_conicity(const DeltaR& t, double half_width) {
  double n = 0, sy = 0, sd = 0, syy = 0, syd = 0;
  for (std::size_t i = 0; i < t.y.size(); ++i) {
    if (std::abs(t.y[i]) > half_width * (1 + 1e-12)) continue;
    n += 1, sy += t.y[i], sd += t.delta_r[i], syy += t.y[i] * t.y[i], syd += t.y[i] * t.delta_r[i];
  }
  if (n < 2) return nan;
  const double den = n * syy - sy * sy;
  if (!(den > 0)) return nan;
  return 0.5 * (n * syd - sy * sd) / den;
}

DeltaR read_delta_r_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the Delta r file");
  DeltaR t;
  bool header = false;
  int n = 0;
  auto num = [](std::string s, double& v) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\t')) s.pop_back();
    std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return false;
    s = s.substr(b);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto comma = line.find(',');
    if (!header) {
      if (comma == std::string::npos || line.find('y') == std::string::npos || line.find("delta_r") == std::string::npos)
        throw std::runtime_error(path + ": line " + std::to_string(n) + ": the header must be \"y,delta_r\"");
      header = true;
      continue;
    }
    double a, b;
    if (comma == std::string::npos || !num(line.substr(0, comma), a) || !num(line.substr(comma + 1), b))
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": not two numbers y, delta_r");
    if (!std::isfinite(a) || !std::isfinite(b))
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": not a finite number");
    if (!t.y.empty() && !(a > t.y.back()))
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": y is not strictly increasing");
    t.y.push_back(a);
    t.delta_r.push_back(b);
  }
  if (t.y.size() < 10)
    throw std::runtime_error(path + ": " + std::to_string(t.y.size()) + " rows, at least 10 are needed");
  return t;
}

}  // namespace wheelset::geometry
