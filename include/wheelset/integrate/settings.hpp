#pragma once
// How a time-domain run is integrated: the method and its step or tolerance settings
// (docs/integrators.md). The scenario's [integrator] section fills one of these.

#include <string_view>

namespace wheelset {

enum class Method { Euler, RK4, DormandPrince };

// "euler", "rk4", "dopri5"
constexpr const char* to_string(Method m) noexcept {
  switch (m) {
    case Method::Euler: return "euler";
    case Method::RK4: return "rk4";
    case Method::DormandPrince: return "dopri5";
  }
  return "?";
}

// The inverse of to_string; false for an unknown name.
constexpr bool parse_method(std::string_view name, Method& out) noexcept {
  for (Method m : {Method::Euler, Method::RK4, Method::DormandPrince})
    if (name == to_string(m)) {
      out = m;
      return true;
    }
  return false;
}

struct IntegratorSettings {
  Method method = Method::DormandPrince;
  double dt = 1e-4;         // fixed step (euler, rk4); first step of dopri5 if set [s]
  bool dt_given = false;    // dt was set in the scenario
  double rtol = 1e-8;       // dopri5 relative tolerance [-]
  double atol = 1e-12;      // dopri5 absolute tolerance, per state component in SI units
  double max_step = 2e-3;   // dopri5 largest step [s]
  bool adaptive = true;     // dopri5: false keeps the step dt (convergence studies)
  bool locate_events = true;  // dopri5: locate flange contact switches as events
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
