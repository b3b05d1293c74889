// Profile files (docs/model.md §26.1).
#include "wheelset/geometry/profile_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/units/units.hpp"

namespace wheelset::geometry {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool to_double(const std::string& text, double& v) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  const auto r = std::from_chars(first, t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ';' || c == '\t') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  if (out.size() == 1) {  // whitespace separated
    out.clear();
    std::istringstream in(line);
    for (std::string w; in >> w;) out.push_back(w);
  }
  return out;
}

// "y [mm]" -> factor to SI of the unit in brackets; "y" -> 1.
double column_factor(const std::string& header, char name, const std::string& path) {
  std::string h = trim(header);
  if (h.empty() || std::tolower(static_cast<unsigned char>(h[0])) != name)
    throw ProfileError(path + ": line 1: the header must name the columns " + std::string(1, name) +
                       " first (\"y, z\" or \"y [mm], z [mm]\"), not '" + h + "'");
  const auto open = h.find_first_of("[(");
  if (open == std::string::npos) return 1.0;
  const auto close = h.find_first_of("])", open);
  const std::string unit = trim(h.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1));
  try {
    return units::parse_as("1 " + unit, "length");
  } catch (const std::exception& e) {
    throw ProfileError(path + ": line 1: column " + std::string(1, name) + ": " + e.what());
  }
}

Profile make(ProfileKind kind, const std::string& path, std::vector<double> y, std::vector<double> z) {
  if (y.size() >= 2 && y.front() > y.back()) {  // written from the other side
    std::reverse(y.begin(), y.end());
    std::reverse(z.begin(), z.end());
  }
  try {
    return Profile(kind, path, std::move(y), std::move(z));
  } catch (const ProfileError& e) {
    throw ProfileError(path + ": " + e.what());
  }
}

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ProfileError(path + ": cannot open the profile file");
  return in;
}

}  // namespace

Profile read_profile_csv(const std::string& path, ProfileKind kind) {
  std::ifstream in = open(path);
  std::vector<double> y, z;
  double fy = 1, fz = 1;
  bool header = false;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = split_fields(t);
    if (!header) {
      double probe;
      if (f.size() >= 2 && to_double(f[0], probe))
        throw ProfileError(path + ": line " + std::to_string(n) + ": a header \"y, z\" is needed before the numbers");
      if (f.size() < 2) throw ProfileError(path + ": line " + std::to_string(n) + ": the header needs the columns y, z");
      fy = column_factor(f[0], 'y', path);
      fz = column_factor(f[1], 'z', path);
      header = true;
      continue;
    }
    double a, b;
    if (f.size() < 2 || !to_double(f[0], a) || !to_double(f[1], b))
      throw ProfileError(path + ": line " + std::to_string(n) + ": not two numbers y, z: '" + t + "'");
    y.push_back(a * fy);
    z.push_back(b * fz);
  }
  if (!header) throw ProfileError(path + ": no header \"y, z\" and no points");
  return make(kind, path, std::move(y), std::move(z));
}

Profile read_simpack_profile(const std::string& path, ProfileKind kind) {
  std::ifstream in = open(path);
  std::vector<double> y, z;
  bool mirror_y = false, mirror_z = false, points = false;
  double factor = 1.0;  // file length unit per metre
  int type = -1, n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::string t = trim(line);
    if (t.empty() || t[0] == '!') continue;
    if (const auto bang = t.find('!'); bang != std::string::npos) t = trim(t.substr(0, bang));
    if (t == "point.begin") {
      points = true;
      continue;
    }
    if (t == "point.end") {
      points = false;
      continue;
    }
    if (points) {
      const auto f = split_fields(t);
      double a, b;
      if (f.size() < 2 || !to_double(f[0], a) || !to_double(f[1], b))
        throw ProfileError(path + ": line " + std::to_string(n) + ": not two numbers y, z: '" + t + "'");
      y.push_back(a);
      z.push_back(b);
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(t.substr(0, eq)), value = trim(t.substr(eq + 1));
    double v;
    if (key == "mirror.y" && to_double(value, v)) mirror_y = v != 0;
    if (key == "mirror.z" && to_double(value, v)) mirror_z = v != 0;
    if (key == "units.len.f" && to_double(value, v)) factor = v;
    if (key == "type" && to_double(value, v) && type < 0) type = static_cast<int>(v);
  }
  if (!(factor > 0)) throw ProfileError(path + ": units.len.f must be > 0");
  if (type == 0 && kind == ProfileKind::Wheel) throw ProfileError(path + ": is a rail profile (type = 0), a wheel is needed");
  if (type == 1 && kind == ProfileKind::Rail) throw ProfileError(path + ": is a wheel profile (type = 1), a rail is needed");
  // SIMPACK's z points down: a wheel's z is then the radius above the tape circle, a
  // rail's is the depth below the crown
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = (mirror_y ? -y[i] : y[i]) / factor;
    z[i] = (mirror_z ? -z[i] : z[i]) / factor;
    if (kind == ProfileKind::Rail) z[i] = -z[i];
  }
  return make(kind, path, std::move(y), std::move(z));
}

Profile read_miniprof_profile(const std::string& path, ProfileKind kind) {
  if (kind == ProfileKind::Wheel)
    throw ProfileError(path + ": MiniProf .ban wheel profiles are not read (their axes are not checked against a reference); "
                              "convert it to CSV y, z");
  std::ifstream in = open(path);
  std::vector<double> y, z;
  bool columns = false, points = false;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::string t = trim(line);
    if (!points) {
      if (t.rfind("ColumnDef=", 0) == 0) {
        if (trim(t.substr(10)) != "X,Y") throw ProfileError(path + ": line " + std::to_string(n) + ": ColumnDef must be X,Y");
        columns = true;
      } else if (columns && t.empty()) {
        points = true;
      }
      continue;
    }
    if (!t.empty() && t[0] == '"') t = trim(t.substr(1));  // a flagged point
    if (t.empty()) continue;
    const auto f = split_fields(t);
    double a, b;
    if (f.size() < 2 || !to_double(f[0], a) || !to_double(f[1], b))
      throw ProfileError(path + ": line " + std::to_string(n) + ": not two numbers X, Y: '" + t + "'");
    // MiniProf's X [mm] points toward the track centre and Y [mm] down (checked on the
    // benchmark's rail, whose .ban and .prr hold the same points mirrored)
    y.push_back(-a * 1e-3);
    z.push_back(-b * 1e-3);
  }
  if (!points) throw ProfileError(path + ": no \"ColumnDef=X,Y\" line followed by a blank line and the points");
  return make(kind, path, std::move(y), std::move(z));
}

Profile load_profile(const std::string& name_or_path, ProfileKind kind, const std::string& base_dir) {
  for (const auto& n : builtin_profile_names(kind))
    if (name_or_path == n) return builtin_profile(n, kind);
  std::filesystem::path p(name_or_path);
  if (!p.has_extension()) return builtin_profile(name_or_path, kind);  // throws: unknown name
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".prw" || ext == ".prr") return read_simpack_profile(p.string(), kind);
  if (ext == ".ban") return read_miniprof_profile(p.string(), kind);
  return read_profile_csv(p.string(), kind);
}

}  // namespace wheelset::geometry
