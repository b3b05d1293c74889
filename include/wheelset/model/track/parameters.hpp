#pragma once
// The vertical model of the wheelset (docs/model.md §17): the paper's rigid contact on a
// rigid track (the default), or wheelset bounce and roll on Hertz contacts over a lumped
// ballasted track under each wheel. Parameters in SI; defaults from Zhai, Wang & Cai
// (2009) and the values cited in docs/model.md §17.

#include <string>
#include <string_view>
#include <vector>

#include "wheelset/model/enum_names.hpp"

namespace wheelset {

enum class VerticalModel { Rigid, Track };

inline constexpr EnumName<VerticalModel> vertical_model_names[] = {{VerticalModel::Rigid, "rigid"},
                                                                   {VerticalModel::Track, "track"}};
constexpr std::span<const EnumName<VerticalModel>> enum_names(VerticalModel) noexcept { return vertical_model_names; }
// false (and `out` unchanged) for a name other than "rigid" or "track"
constexpr bool parse_vertical_model(std::string_view name, VerticalModel& out) noexcept { return parse(name, out); }

struct VerticalParameters {
  VerticalModel model = VerticalModel::Rigid;
  double I_x = 678.0;      // roll moment of inertia of the wheelset [kg m^2] (default: the yaw inertia I)
  double k_pz = 1.2e6;     // primary vertical stiffness per axle box [N/m]
  double c_pz = 4.0e3;     // primary vertical damping per axle box [N s/m]
  double C_H = 1.0e11;     // Hertz contact constant, N = C_H delta^(3/2) [N/m^1.5]
  double m_r = 36.0;       // rail mass under one wheel: one 0.6 m sleeper bay of 60 kg/m rail [kg]
  double k_p = 65.0e6;     // rail pad stiffness [N/m]
  double c_p = 75.0e3;     // rail pad damping [N s/m]
  double m_s = 125.5;      // half sleeper mass [kg]
  double k_b = 137.75e6;   // ballast stiffness [N/m]
  double c_b = 58.8e3;     // ballast damping [N s/m]
  double m_b = 531.0;      // vibrating ballast mass [kg]
  double k_f = 77.5e6;     // subgrade stiffness [N/m]
  double c_f = 31.15e3;    // subgrade damping [N s/m]
};

// How a vertical parameter may be given: its key in [vertical], the quantity kind for
// the unit parser (units/units.hpp), and whether it must be > 0 or only >= 0.
struct VerticalKeyInfo {
  std::string_view name;
  std::string_view dimension;
  bool positive;  // true: > 0 (masses, inertia, contact and track stiffness); false: >= 0
  double VerticalParameters::*field;
  std::string_view meaning;  // one line for docs/scenario.md
};

// Every key of [vertical] in the order of docs/model.md §17.
const std::vector<VerticalKeyInfo>& vertical_key_table();

// Empty when the value is admissible for the key, otherwise the reason ("must be > 0").
std::string check_vertical(const VerticalKeyInfo& info, double value);

// Throws std::invalid_argument naming the first vertical parameter out of range.
void validate(const VerticalParameters& v);

}  // namespace wheelset
