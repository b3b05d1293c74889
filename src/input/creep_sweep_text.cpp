#include "wheelset/input/creep_sweep_text.hpp"

#include <stdexcept>

#include "wheelset/units/units.hpp"

namespace wheelset::input {

CreepSweep parse_creep_sweep(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  CreepSweep s;
  if (eq == std::string::npos || !parse_creepage(text.substr(0, eq), s.swept))
    throw std::invalid_argument(option + ": must be xi_x=A:B:n, xi_y=A:B:n or phi=A:B:n (got '" + text + "')");
  const std::string range = text.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = range.rfind(':');
  if (c1 == std::string::npos || c1 == c2) throw std::invalid_argument(option + ": expected A:B:n (got '" + text + "')");
  auto value = [&](const std::string& part) {
    try {
      return units::parse_as(part, "dimensionless");  // the spin creepage [1/m] as a bare number too
    } catch (const std::exception& e) {
      throw std::invalid_argument(option + ": " + e.what());
    }
  };
  s.from = value(range.substr(0, c1));
  s.to = value(range.substr(c1 + 1, c2 - c1 - 1));
  const std::string count = range.substr(c2 + 1);
  std::size_t used = 0;
  try {
    s.n = std::stoi(count, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != count.size() || s.n < 2 || s.n > 100000)
    throw std::invalid_argument(option + ": n must be a whole number in 2 ... 100000 (got '" + count + "')");
  return s;
}

}  // namespace wheelset::input
