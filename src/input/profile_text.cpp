#include "wheelset/input/profile_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "wheelset/units/units.hpp"

namespace wheelset::input {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr std::uintmax_t max_profile_bytes = 64u << 20;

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
  // a device or pipe (/dev/zero) would be read for ever; a measured profile is a small file
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(path + ": not a regular file");
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > max_profile_bytes)
    throw std::runtime_error(path + ": larger than 64 MiB, not a measured profile");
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
}  // namespace wheelset::input
