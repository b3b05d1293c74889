#pragma once
// Command-line helpers shared by the stability commands (`stability`, `bifurcation`, `map`,
// `tolerance`, `analyze`): the option parsers of the input layer (input/range_text.hpp) under
// the CLI's short names, and the run windows of the attractor runs. Bad input throws
// std::invalid_argument with a message naming the option.

#include <stdexcept>
#include <string>

#include "wheelset/analysis/nonlinear_critical_speed.hpp"
#include "wheelset/config/attractor_runs.hpp"
#include "wheelset/input/range_text.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::app {

// A quantity option (input/range_text.hpp).
inline double parse_value(const std::string& text, const char* kind, const std::string& option) {
  return input::parse_option_quantity(text, kind, option);
}

// --settle and --window of the attractor runs (map, bifurcation) [s].
inline void parse_run_windows(const std::string& settle_text, const std::string& window_text, double& settle,
                              double& window) {
  settle = parse_value(settle_text, "time", "--settle");
  window = parse_value(window_text, "time", "--window");
  if (!(settle >= 0.0)) throw std::invalid_argument("--settle: must be >= 0");
  if (!(window > 0.0)) throw std::invalid_argument("--window: must be > 0");
}

// A number in a message, as the result files write it (so that it can be looked up there).
inline std::string fmt(double x) { return io::format_number(x); }

}  // namespace wheelset::app
