#pragma once
// Command-line helpers shared by the stability commands (`stability`, `bifurcation`, `map`,
// `analyze`): quantities, ranges of speeds and GPEs, numbers in messages.
// Bad input throws std::invalid_argument with a message naming the option.

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelset/config/scenario.hpp"
#include "wheelset/input/units.hpp"
#include "wheelset/results/number_format.hpp"

namespace wheelset::app {

inline std::vector<std::string> split_colon(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t k = text.find(':', start);
    parts.push_back(text.substr(start, k == std::string::npos ? std::string::npos : k - start));
    if (k == std::string::npos) break;
    start = k + 1;
  }
  return parts;
}

// A quantity on the command line, by the scenario file's rule (input/units.hpp): a bare
// number is SI, a unit must fit the kind, an angle needs its unit.
inline double parse_value(const std::string& text, const char* kind, const std::string& option) {
  try {
    const double v = units::parse_as(text, kind);
    if (!std::isfinite(v)) throw std::invalid_argument("not finite");
    return v;
  } catch (const std::exception& e) {
    throw std::invalid_argument(option + ": '" + text + "': " + e.what());
  }
}

// --settle and --window of the attractor runs (map, bifurcation) [s].
inline void parse_run_windows(const std::string& settle_text, const std::string& window_text, double& settle,
                              double& window) {
  settle = parse_value(settle_text, "time", "--settle");
  window = parse_value(window_text, "time", "--window");
  if (!(settle >= 0.0)) throw std::invalid_argument("--settle: must be >= 0");
  if (!(window > 0.0)) throw std::invalid_argument("--window: must be > 0");
}

// "A:B:n": n equally spaced values from A to B (n = 1: A alone). A and B in SI or with a unit.
inline std::vector<double> parse_count_range(const std::string& text, const char* kind, const std::string& option) {
  const auto parts = split_colon(text);
  if (parts.size() != 3) throw std::invalid_argument(option + ": expected A:B:n, got '" + text + "'");
  const double a = parse_value(parts[0], kind, option), b = parse_value(parts[1], kind, option);
  int n = 0;
  try {
    std::size_t used = 0;
    n = std::stoi(parts[2], &used);
    if (used != parts[2].size()) throw std::invalid_argument("x");
  } catch (const std::exception&) {
    throw std::invalid_argument(option + ": the count '" + parts[2] + "' is not an integer");
  }
  if (n < 1 || n > 100000) throw std::invalid_argument(option + ": the count must be between 1 and 100000");
  if (n > 1 && !(b > a)) throw std::invalid_argument(option + ": B must be larger than A");
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[i] = n == 1 ? a : a + (b - a) * i / (n - 1);
  return v;
}

// "A:B:step": A, A + step, ... up to B (included within 1e-9 of a step).
inline std::vector<double> parse_step_range(const std::string& text, const char* kind, const std::string& option) {
  const auto parts = split_colon(text);
  if (parts.size() != 3) throw std::invalid_argument(option + ": expected A:B:step, got '" + text + "'");
  const double a = parse_value(parts[0], kind, option), b = parse_value(parts[1], kind, option);
  const double h = parse_value(parts[2], kind, option);
  if (!(h > 0.0)) throw std::invalid_argument(option + ": the step must be > 0");
  if (!(b >= a)) throw std::invalid_argument(option + ": B must not be smaller than A");
  const double count = std::floor((b - a) / h + 1e-9);
  if (count > 100000) throw std::invalid_argument(option + ": more than 100000 values");
  std::vector<double> v;
  for (int i = 0; i <= static_cast<int>(count); ++i) v.push_back(a + i * h);
  return v;
}

// Speeds must be positive.
inline void require_positive(const std::vector<double>& v, const std::string& option) {
  for (double x : v)
    if (!(x > 0.0)) throw std::invalid_argument(option + ": every value must be > 0");
}

// A number in a message, as the result files write it (so that it can be looked up there).
inline std::string fmt(double x) { return io::format_number(x); }

}  // namespace wheelset::app
