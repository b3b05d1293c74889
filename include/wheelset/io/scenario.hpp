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
//   [wear]       settings of `wheelset wear` (WearSettings below; docs/wear.md)
//
// Values are SI numbers or strings with a unit ("0.2 mm", "45 deg", "90 km/h").
// Anything unknown, mistyped or non-physical is refused with a ScenarioError whose
// message names the file, the line and the key.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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

// --- wear (issue: circumferential wear; MODEL.md section 8; docs/wear.md) ---
// One harmonic of an initial radius deviation: amplitude * cos(order * sigma - phase).
struct ProfileHarmonic {
  int order = 1;           // harmonic order n >= 1 [-]
  double amplitude = 0.0;  // [m]
  double phase = 0.0;      // [rad]; the first maximum sits at sigma = phase / order
};

// The [wear] section: settings of the wear-dynamics loop of `wheelset wear`. The wear
// material constants k_w, rho, c and n_seg are parameters and live in [parameters].
struct WearSettings {
  double distance = 1000e3;        // requested running distance [m]
  double max_depth = 1e-6;         // largest radius loss of any segment per wear step [m]
  int n_rev = 5;                   // revolutions averaged per wear step [-]
  int settle_revolutions = 60;     // revolutions before averaging, first wear step [-]
  int resettle_revolutions = 10;   // the same for later steps (state carried over) [-]
  double output_interval = 0.0;    // distance between profile snapshots [m]; 0: distance/10
  double gpe_angle = 0.0;          // wheel-fixed angle of the left GPE (right: + beta) [rad]
  double radius_offset[2] = {0.0, 0.0};  // uniform initial radius change from r0, L/R [m]
  std::vector<ProfileHarmonic> harmonics[2];  // initial out-of-roundness, L/R
  std::string measured_profile[2];  // CSV of (angle, radius deviation), L/R ("" none)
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
  WearSettings wear;              // [wear] (only `wheelset wear` uses it)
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
