// Profiles and their natural cubic spline (docs/model.md §26.1).
#include "wheelset/geometry/profile.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace wheelset::geometry {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

Profile::Profile(ProfileKind kind, std::string name, std::vector<double> y, std::vector<double> z)
    : kind_(kind), name_(std::move(name)), y_(std::move(y)), z_(std::move(z)) {
  if (y_.size() != z_.size()) throw ProfileError("y and z have different lengths");
  if (y_.size() < 10) throw ProfileError(std::to_string(y_.size()) + " points, at least 10 are needed");
  for (std::size_t i = 0; i < y_.size(); ++i) {
    if (!std::isfinite(y_[i]) || !std::isfinite(z_[i]))
      throw ProfileError("point " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && !(y_[i] > y_[i - 1]))
      throw ProfileError("y is not strictly increasing at point " + std::to_string(i + 1) + " (y = " + fmt(y_[i]) +
                         " m after " + fmt(y_[i - 1]) + " m)");
  }
  flange_back_ = y_.front();
  // natural spline: m_0 = m_n = 0, tridiagonal system for the inner second derivatives
  // (Thomas algorithm; diagonally dominant for any spacing)
  const std::size_t n = y_.size();
  m_.assign(n, 0.0);
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = y_[i] - y_[i - 1], h1 = y_[i + 1] - y_[i];
    const double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
    const double r = (z_[i + 1] - z_[i]) / h1 - (z_[i] - z_[i - 1]) / h0;
    const double den = b - a * c[i - 1];
    c[i] = cc / den;
    d[i] = (r - a * d[i - 1]) / den;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
}

std::size_t Profile::segment(double y) const {
  auto it = std::upper_bound(y_.begin(), y_.end(), y);
  std::size_t i = it == y_.begin() ? 0 : static_cast<std::size_t>(it - y_.begin()) - 1;
  return std::min(i, y_.size() - 2);
}

Profile::Point Profile::evaluate(double y) const {
  y = std::clamp(y, y_.front(), y_.back());
  const std::size_t i = segment(y);
  const double h = y_[i + 1] - y_[i];
  const double A = (y_[i + 1] - y) / h, B = 1.0 - A;
  const double z = A * z_[i] + B * z_[i + 1] + ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6;
  const double dz = (z_[i + 1] - z_[i]) / h - (3 * A * A - 1) / 6 * h * m_[i] + (3 * B * B - 1) / 6 * h * m_[i + 1];
  const double d2z = A * m_[i] + B * m_[i + 1];
  return {z, dz, d2z};
}

double Profile::value(double y) const { return evaluate(y).z; }
double Profile::slope(double y) const { return evaluate(y).dz; }
double Profile::second_derivative(double y) const { return evaluate(y).d2z; }

Profile inclined_rail(const Profile& rail, double angle) {
  // rotation toward the track centre (y positive to the field): the normal (0, 1) turns
  // to (-sin, cos), the field side of the head rises
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<double> y(rail.y().size()), z(rail.y().size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = c * rail.y()[i] - s * rail.z()[i];
    z[i] = s * rail.y()[i] + c * rail.z()[i];
  }
  // a flank that the rotation turns vertical or beyond (the 1:20 flank of UIC60 at 1:20) is
  // no longer a graph over y: keep the points from the highest one outward while y keeps
  // rising by at least 0.1 um (docs/model.md §26.2)
  {
    const std::size_t top = static_cast<std::size_t>(std::max_element(z.begin(), z.end()) - z.begin());
    std::size_t first = top, last = top;
    while (first > 0 && y[first - 1] < y[first] - 1e-7) --first;
    while (last + 1 < y.size() && y[last + 1] > y[last] + 1e-7) ++last;
    y = std::vector<double>(y.begin() + first, y.begin() + last + 1);
    z = std::vector<double>(z.begin() + first, z.begin() + last + 1);
  }
  Profile rotated(ProfileKind::Rail, rail.name(), y, z);
  // the highest point: the largest point value, refined by Newton on the slope
  std::size_t k = static_cast<std::size_t>(std::max_element(z.begin(), z.end()) - z.begin());
  double yc = y[k];
  for (int it = 0; it < 50; ++it) {
    const auto p = rotated.evaluate(yc);
    if (!(p.d2z < 0)) break;
    const double step = -p.dz / p.d2z;
    yc += step;
    if (std::abs(step) < 1e-13) break;
  }
  const double zc = rotated.value(yc);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] -= yc, z[i] -= zc;
  return Profile(ProfileKind::Rail, rail.name(), std::move(y), std::move(z));
}

double parse_inclination(const std::string& text) {
  auto bad = [&] { return ProfileError("inclination '" + text + "' is not \"1:N\", \"1/N\" or \"0\""); };
  std::string t;
  for (char ch : text)
    if (ch != ' ') t += ch;
  if (t == "0") return 0.0;
  const auto sep = t.find_first_of(":/");
  if (sep == std::string::npos) throw bad();
  double a = 0, b = 0;
  auto parse = [&](const std::string& part, double& v) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    return r.ec == std::errc() && r.ptr == part.data() + part.size();
  };
  if (!parse(t.substr(0, sep), a) || !parse(t.substr(sep + 1), b) || !(a >= 0) || !(b > 0) || !std::isfinite(a / b) ||
      a / b > 0.2)
    throw bad();
  return std::atan(a / b);
}

}  // namespace wheelset::geometry
