#pragma once
// How a time-domain run is integrated: the method and its step or tolerance settings
// (docs/integrators.md). The scenario's [integrator] section fills one of these.

#include <string_view>

#include "wheelset/model/enum_names.hpp"

namespace wheelset {

enum class Method { Euler, RK4, DormandPrince };

inline constexpr EnumName<Method> method_names[] = {
    {Method::Euler, "euler"}, {Method::RK4, "rk4"}, {Method::DormandPrince, "dopri5"}};
constexpr std::span<const EnumName<Method>> enum_names(Method) noexcept { return method_names; }

// The inverse of to_string; false (and `out` unchanged) for an unknown name.
constexpr bool parse_method(std::string_view name, Method& out) noexcept { return parse(name, out); }

struct IntegratorSettings {
  Method method = Method::DormandPrince;
  double dt = 1e-4;         // fixed step (euler, rk4); first step of dopri5 if set [s]
  bool dt_given = false;    // dt was set in the scenario
  double rtol = 1e-8;       // dopri5 relative tolerance [-]
  double atol = 1e-12;      // dopri5 absolute tolerance, per state component in SI units
  double max_step = 2e-3;   // dopri5 largest step [s]
  bool adaptive = true;     // dopri5: false keeps the step dt (convergence studies)
  bool locate_events = true;  // dopri5: locate flange contact switches as events
  bool operator==(const IntegratorSettings&) const = default;
};

// dopri5 with the given tolerances [-], [SI units per state component] and largest step [s].
constexpr IntegratorSettings dopri5_settings(double rtol, double atol, double max_step) noexcept {
  IntegratorSettings s;
  s.method = Method::DormandPrince;
  s.rtol = rtol;
  s.atol = atol;
  s.max_step = max_step;
  return s;
}

}  // namespace wheelset
