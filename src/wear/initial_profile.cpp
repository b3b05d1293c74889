#include "wheelset/wear/initial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "wheelset/io/units.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::wear {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      out.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

// Solves the cyclic tridiagonal system with sub-diagonal a, diagonal b, super-diagonal
// c, a[0] in the top-right and c[n-1] in the bottom-left corner (Sherman-Morrison).
std::vector<double> solve_cyclic(const std::vector<double>& a, const std::vector<double>& b,
                                 const std::vector<double>& c, const std::vector<double>& r) {
  const std::size_t n = b.size();
  auto thomas = [&](const std::vector<double>& diag, const std::vector<double>& rhs) {
    std::vector<double> cp(n), x(n);
    double den = diag[0];
    cp[0] = c[0] / den;
    x[0] = rhs[0] / den;
    for (std::size_t i = 1; i < n; ++i) {
      den = diag[i] - a[i] * cp[i - 1];
      cp[i] = c[i] / den;
      x[i] = (rhs[i] - a[i] * x[i - 1]) / den;
    }
    for (std::size_t i = n - 1; i-- > 0;) x[i] -= cp[i] * x[i + 1];
    return x;
  };
  const double beta = a[0], alpha = c[n - 1];
  const double gamma = -b[0];
  std::vector<double> bb = b;
  bb[0] = b[0] - gamma;
  bb[n - 1] = b[n - 1] - alpha * beta / gamma;
  std::vector<double> x = thomas(bb, r);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const std::vector<double> z = thomas(bb, u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  for (std::size_t i = 0; i < n; ++i) x[i] -= fact * z[i];
  return x;
}

}  // namespace

std::vector<ProfileHarmonic> parse_harmonics(std::string_view text) {
  std::vector<ProfileHarmonic> out;
  if (trim(text).empty()) return out;
  for (const std::string& entry : split(text, ';')) {
    if (entry.empty()) continue;
    const std::size_t colon = entry.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("harmonic '" + entry + "' must read ORDER: AMPLITUDE[, PHASE]");
    const std::string order_text = trim(std::string_view(entry).substr(0, colon));
    ProfileHarmonic h;
    std::size_t used = 0;
    int order = 0;
    try {
      order = std::stoi(order_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != order_text.size() || order < 1)
      throw std::invalid_argument("harmonic order '" + order_text + "' must be a whole number >= 1");
    h.order = order;
    const std::vector<std::string> parts = split(std::string_view(entry).substr(colon + 1), ',');
    if (parts.empty() || parts.size() > 2 || parts[0].empty())
      throw std::invalid_argument("harmonic '" + entry + "' must read ORDER: AMPLITUDE[, PHASE]");
    h.amplitude = units::parse_as(parts[0], "length");
    if (!(h.amplitude >= 0.0)) throw std::invalid_argument("harmonic amplitude must be >= 0");
    if (parts.size() == 2) h.phase = units::parse_as(parts[1], "angle");
    out.push_back(h);
  }
  return out;
}

MeasuredProfile read_measured_profile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open measured profile");
  std::string line;
  int line_no = 0;
  double angle_unit = 0.0, dev_unit = 0.0;
  std::vector<std::pair<double, double>> pts;
  auto fail = [&](const std::string& why) -> void {
    throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cols = split(t, ',');
    if (angle_unit == 0.0) {
      if (cols.size() != 2) fail("header must read 'angle_deg|angle_rad,deviation_m|deviation_mm|deviation_um'");
      if (cols[0] == "angle_deg") angle_unit = std::numbers::pi / 180.0;
      else if (cols[0] == "angle_rad") angle_unit = 1.0;
      else fail("first column must be angle_deg or angle_rad (got '" + cols[0] + "')");
      if (cols[1] == "deviation_m") dev_unit = 1.0;
      else if (cols[1] == "deviation_mm") dev_unit = 1e-3;
      else if (cols[1] == "deviation_um") dev_unit = 1e-6;
      else fail("second column must be deviation_m, deviation_mm or deviation_um (got '" + cols[1] + "')");
      continue;
    }
    if (cols.size() != 2) fail("expected 2 columns, got " + std::to_string(cols.size()));
    double v[2];
    for (int i = 0; i < 2; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(cols[i].c_str(), &end);
      if (cols[i].empty() || end != cols[i].c_str() + cols[i].size() || !std::isfinite(v[i]))
        fail("'" + cols[i] + "' is not a finite number");
    }
    // a measured wheel has angles within a few turns and deviations far below a metre;
    // anything beyond is a broken file, and would overflow the resampling
    if (std::abs(v[0] * angle_unit) > 100.0 * two_pi) fail("angle beyond 100 turns");
    if (std::abs(v[1] * dev_unit) > 0.1) fail("radius deviation beyond 0.1 m");
    double a = v[0] * angle_unit;
    a -= two_pi * std::floor(a / two_pi);
    if (a >= two_pi) a = 0.0;
    pts.emplace_back(a, v[1] * dev_unit);
  }
  if (angle_unit == 0.0) throw std::runtime_error(path + ": no header line");
  if (pts.size() < 3) throw std::runtime_error(path + ": a measured profile needs at least 3 points");
  std::sort(pts.begin(), pts.end());
  MeasuredProfile p;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0 && !(pts[i].first > pts[i - 1].first))
      throw std::runtime_error(path + ": two points at the same angle (" +
                               std::to_string(pts[i].first * 180.0 / std::numbers::pi) + " deg)");
    p.angle.push_back(pts[i].first);
    p.deviation.push_back(pts[i].second);
  }
  return p;
}

std::vector<double> resample_onto_segments(const MeasuredProfile& prof, int n_seg) {
  const std::size_t m = prof.angle.size();
  const auto& x = prof.angle;
  const auto& y = prof.deviation;
  std::vector<double> h(m);
  for (std::size_t i = 0; i < m; ++i) h[i] = (i + 1 < m ? x[i + 1] : x[0] + two_pi) - x[i];
  // periodic cubic spline: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1})
  std::vector<double> a(m), b(m), c(m), r(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t im = (i + m - 1) % m, ip = (i + 1) % m;
    a[i] = h[im];
    b[i] = 2.0 * (h[im] + h[i]);
    c[i] = h[i];
    r[i] = 6.0 * ((y[ip] - y[i]) / h[i] - (y[i] - y[im]) / h[im]);
  }
  const std::vector<double> M = solve_cyclic(a, b, c, r);
  std::vector<double> out(static_cast<std::size_t>(n_seg));
  for (int k = 0; k < n_seg; ++k) {
    double s = segment_centre(k, n_seg);
    // interval i with x_i <= s < x_{i+1} (periodically)
    std::size_t i;
    const auto it = std::upper_bound(x.begin(), x.end(), s);
    if (it == x.begin()) {
      i = m - 1;
      s += two_pi;
    } else {
      i = static_cast<std::size_t>(it - x.begin()) - 1;
    }
    const std::size_t ip = (i + 1) % m;
    const double xi = x[i];
    const double A = (xi + h[i] - s) / h[i], B = 1.0 - A;
    out[static_cast<std::size_t>(k)] =
        A * y[i] + B * y[ip] + ((A * A * A - A) * M[i] + (B * B * B - B) * M[ip]) * h[i] * h[i] / 6.0;
  }
  return out;
}

namespace {

std::string resolve(const Scenario& s, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  if (p.is_absolute()) return file;
  const fs::path dir = fs::path(s.source).parent_path();
  return (dir / p).string();
}

}  // namespace

std::array<std::vector<double>, 2> initial_radii(const Scenario& s) {
  const Parameters& p = s.parameters;
  const int n = p.n_seg;
  std::array<std::vector<double>, 2> radii;
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    std::vector<double>& r = radii[static_cast<std::size_t>(j)];
    r.assign(static_cast<std::size_t>(n), p.r0 + s.wear.radius_offset[j]);
    for (const ProfileHarmonic& h : s.wear.harmonics[j])
      for (int k = 0; k < n; ++k)
        r[static_cast<std::size_t>(k)] += h.amplitude * std::cos(h.order * segment_centre(k, n) - h.phase);
    if (!s.wear.measured_profile[j].empty()) {
      const std::string path = resolve(s, s.wear.measured_profile[j]);
      try {
        const std::vector<double> d = resample_onto_segments(read_measured_profile(path), n);
        for (int k = 0; k < n; ++k) r[static_cast<std::size_t>(k)] += d[static_cast<std::size_t>(k)];
      } catch (const std::exception& e) {
        throw ScenarioError(s.source + ": wear.profile_" + side[j] + ": " + e.what());
      }
    }
    for (double v : r)
      if (!(std::isfinite(v) && std::abs(v - p.r0) < 0.1 * p.r0))
        throw ScenarioError(s.source + ": wear: the initial radius of wheel " + side[j] +
                            " leaves 10 % of parameters.r0");
  }
  return radii;
}

int gpe_shift_segments(const Scenario& s) {
  const int n = s.parameters.n_seg;
  const double q = s.wear.gpe_angle / (two_pi / n);
  const long k = std::lround(q);
  return static_cast<int>(((k % n) + n) % n);
}

void validate_for_wear(const Scenario& s) {
  const int n = s.parameters.n_seg;
  if (n < 2 * harmonic_orders + 1)
    throw ScenarioError(s.source + ": parameters.n_seg: must be >= 17 for a wear run (harmonic orders 1-8)");
  const double q = s.wear.gpe_angle / (two_pi / n);
  if (std::abs(q - std::round(q)) > 1e-9 * std::max(1.0, std::abs(q)))
    throw ScenarioError(s.source + ": wear.gpe_angle: must be a whole number of segments (360 deg / n_seg)");
  (void)initial_radii(s);  // reads the profile files
}

}  // namespace wheelset::wear
