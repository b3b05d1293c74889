#pragma once
// Physical quantities as users write them: "0.2 mm", "45 deg", "90 km/h", "2.92 kN s/m".
// A quantity has a dimension (exponents of kg, m, s and the plane angle rad, which is
// kept as its own base so that "45 mm" is refused for an angle). Plain numbers are SI.

#include <array>
#include <string>
#include <string_view>

namespace wheelset::units {

// Exponents of kg, m, s, rad.
struct Dimension {
  std::array<int, 4> e{0, 0, 0, 0};
  bool operator==(const Dimension&) const = default;
};

// Dimension of a named quantity kind used by the scenario schema: "length", "mass",
// "time", "angle", "speed", "angular_velocity", "force", "pressure", "stiffness",
// "damping", "moment_of_inertia", "density", "wear_coefficient", "dimensionless",
// "count", "distance" (alias of length). Throws std::invalid_argument for an unknown name.
Dimension dimension_of(std::string_view kind);

// Human-readable SI unit of a dimension, e.g. "m/s" or "N s/m" (used in messages).
std::string si_unit(std::string_view kind);

struct Quantity {
  double value;         // in SI units
  Dimension dimension;  // of the unit expression given
};

// Parses "<number> [unit]" (the unit may be omitted: SI). Throws std::invalid_argument
// with a short reason on a malformed number or unknown unit.
Quantity parse_quantity(std::string_view text);

// Parses and converts to the SI value of the given kind; throws std::invalid_argument if
// the unit does not fit the kind ("'3 kg' is not a length").
double parse_as(std::string_view text, std::string_view kind);

}  // namespace wheelset::units
