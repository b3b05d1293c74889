#pragma once
// A scenario: everything one run needs, read from a TOML file (toml++).
//
//   [scenario]   name, description
//   [parameters] any subset of MODEL.md section 2 (docs/scenario.md lists them)
//   [initial]    x, y, psi, xdot, ydot, psidot
//   [run]        speed, duration, derail_limit
//   [integrator] method = "euler" | "rk4" | "dopri5", dt, rtol, atol, max_step,
//                adaptive, locate_events
//   [output]     interval
//
// Values are SI numbers or strings with a unit ("0.2 mm", "45 deg", "90 km/h").
// Anything unknown, mistyped or non-physical is refused with a ScenarioError whose
// message names the file, the line and the key.

#include <stdexcept>
#include <string>
#include <string_view>

#include "wheelset/model/parameters.hpp"
#include "wheelset/model/state.hpp"

namespace wheelset {

enum class Method { Euler, RK4, DormandPrince };

const char* to_string(Method m) noexcept;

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

struct Scenario {
  std::string source = "<built-in default>";  // file the scenario came from
  std::string name = "default";
  std::string description;
  Parameters parameters;
  double speed = 25.0;          // forward speed v [m/s]
  double duration = 5.0;        // simulated time [s]
  double derail_limit = 0.030;  // |y| beyond which the run stops as derailed [m]
  State initial = State::Zero();
  IntegratorSettings integrator;
  double output_interval = 1e-3;  // time between rows of timeseries.csv [s]
};

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The built-in scenario of `wheelset run` without a file: the paper's Fig. 8 case
// (v = 25 m/s, e = 0.2 mm on both wheels, beta = 45 deg) started 1 mm off centre.
Scenario default_scenario();

// Reads and validates a scenario file; throws ScenarioError.
Scenario load_scenario(const std::string& path);
// The same from text; `source` names it in messages.
Scenario parse_scenario(std::string_view toml_text, const std::string& source);

// Checks the cross-field rules (also applied by the readers); throws ScenarioError.
void validate(const Scenario& s);

}  // namespace wheelset
