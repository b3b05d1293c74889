#include "wheelset/model/track/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelset {

const std::vector<VerticalKeyInfo>& vertical_key_table() {
  using V = VerticalParameters;
  // C_H has the dimension N/m^1.5, which the unit parser's integer exponents cannot
  // spell: it is read as a bare SI number
  static const std::vector<VerticalKeyInfo> table = {
      {"I_x", "moment_of_inertia", true, &V::I_x, "roll moment of inertia of the wheelset (follows [parameters] I unless set)"},
      {"k_pz", "stiffness", false, &V::k_pz, "primary vertical stiffness per axle box"},
      {"c_pz", "damping", false, &V::c_pz, "primary vertical damping per axle box"},
      {"C_H", "dimensionless", true, &V::C_H, "Hertz contact constant of N = C_H delta^(3/2), a bare number in N/m^1.5"},
      {"m_r", "mass", true, &V::m_r, "rail mass under one wheel"},
      {"k_p", "stiffness", true, &V::k_p, "rail pad stiffness"},
      {"c_p", "damping", false, &V::c_p, "rail pad damping"},
      {"m_s", "mass", true, &V::m_s, "half sleeper mass"},
      {"k_b", "stiffness", true, &V::k_b, "ballast stiffness"},
      {"c_b", "damping", false, &V::c_b, "ballast damping"},
      {"m_b", "mass", true, &V::m_b, "vibrating ballast mass"},
      {"k_f", "stiffness", true, &V::k_f, "subgrade stiffness"},
      {"c_f", "damping", false, &V::c_f, "subgrade damping"},
  };
  return table;
}

std::string check_vertical(const VerticalKeyInfo& info, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  if (info.positive && !(value > 0.0)) return "must be > 0";
  if (!info.positive && value < 0.0) return "must be >= 0";
  return {};
}

void validate(const VerticalParameters& v) {
  for (const VerticalKeyInfo& info : vertical_key_table()) {
    const std::string why = check_vertical(info, v.*info.field);
    if (!why.empty()) throw std::invalid_argument("vertical." + std::string(info.name) + " " + why);
  }
}

}  // namespace wheelset
