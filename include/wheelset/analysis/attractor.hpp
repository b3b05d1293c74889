#pragma once
// Where the motion from a given state ends up: integrates for a settling time, then
// records over an observation window the safety quantities (docs/model.md §7), the
// flange-contact fraction and the Poincare section points (docs/model.md §10, on the
// integrator's dense output), and classifies the motion as decaying / forced periodic or
// self-excited (hunting). The building block of the speed ramp, the bifurcation sweep and
// the stability map.

#include <atomic>
#include <vector>

#include "wheelset/analysis/early_decision.hpp"
#include "wheelset/analysis/poincare.hpp"
#include "wheelset/analysis/safety_envelope.hpp"
#include "wheelset/analysis/variational.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

struct AttractorOptions {
  IntegratorSettings flow = dopri5_settings(1e-8, 1e-12, 2e-3);  // rtol, atol [SI], max step [s]
  double settle = 2.0;          // time before the observation window [s]
  double window = 1.0;          // observation window [s]
  double derail_limit = 0.030;  // |y| [m] at which the run stops as derailed
  std::size_t max_points = 20000;  // cap on recorded section points of each kind
  // When *stop becomes true (another thread, a signal handler) the run ends at its next
  // step with AttractorResult::stopped; its statistics are then incomplete.
  const std::atomic<bool>* stop = nullptr;
  // Hunting criterion (docs/stability.md). The motion is self-excited if
  //  (a) the spread of y between consecutive stroboscopic points in the second half of the
  //      window exceeds hunting_spread [m] (a forced periodic response has none) and the
  //      max |y| of the second half is at least decay_ratio times that of the first half
  //      (not a decaying transient), or
  //  (b) the spread is growing: above growth_floor [m] and more than growth_ratio times
  //      its first-half value (an unstable equilibrium or forced response being left).
  // Over half of a 1 s window, ratios of 1.1 and 0.95 resolve growth rates above 0.19 /s
  // and decay rates above 0.10 /s: speeds more than ~1.2 m/s above or ~0.6 m/s below v_cr
  // for the default parameters (docs/model.md §2) (dRe/dv = 0.16 /s per m/s). Closer to v_cr the motion is too
  // slow to classify in the window (critical slowing down); a longer window narrows the band.
  double hunting_spread = 0.1e-3;
  double decay_ratio = 0.95;
  double growth_floor = 1e-8;
  double growth_ratio = 1.1;
  // (b) also needs the spread above this fraction of the late max |y|. The stroboscopic
  // points of a stable forced response scatter by up to ~1e-4 of its amplitude where a wheel
  // lifts (the normal force's kink at zero load; measured 5e-9 to 2.4e-8 m at 0.25-0.33 mm,
  // docs/stability.md §5), and two such scatters differ by more than growth_ratio by chance.
  // A growing hunting motion has a spread of the order of its amplitude.
  double growth_floor_relative = 1e-3;
  // Stop as soon as the class is decided (analysis/early_decision.hpp, docs/model.md §20).
  // Off: every run integrates settle + window (the strobe and plane points of a whole window,
  // as the bifurcation sweep and the speed ramp need them).
  bool early_decisions = false;
  EarlyDecisionRules early_rules;
};

struct AttractorResult {
  State end_state = State::Zero();
  double t_end = 0.0;              // time reached [s]
  bool derailed = false;           // |y| exceeded derail_limit
  bool blow_up = false;            // non-finite state or integrator failure
  bool stopped = false;            // ended early by AttractorOptions::stop
  // Ended by an early decision (docs/model.md §20): the statistics below then cover the
  // recorded part of the window (a period, 4 hunting cycles, or up to a decaying decision).
  EarlyClass early = EarlyClass::undecided;
  double window_recorded = 0.0;    // length of the window the statistics cover [s]
  // over the observation window:
  SafetyEnvelope envelope;         // its flange-contact fraction is the share of the window
  double spread_early = 0.0, spread_late = 0.0;  // stroboscopic spread of y, window halves [m]
  double max_abs_y_early = 0.0, max_abs_y_late = 0.0;  // max |y| in the window halves [m]
  bool hunting = false;            // self-excited oscillation present (or growing)
  std::vector<SectionPoint> strobe;  // t = k T in the window
  std::vector<SectionPoint> plane;   // ydot = 0, y > 0 in the window
};

// Runs from x0 at t = 0 (the forcing phase theta(0) = 0) on the rigid vertical model of
// docs/model.md §5, whatever m.p.vertical selects.
AttractorResult run_attractor(const Model& m, const State& x0, const AttractorOptions& o);

// The same on the vertical model that m.p.vertical selects: with the track model (docs/model.md
// §17) the run starts from the lateral state x0 and the static vertical equilibrium, and the
// sections and end state are its lateral part. The points of the map, the tolerance search and
// Monte Carlo run this.
AttractorResult run_attractor_on_vertical_model(const Model& m, const State& x0, const AttractorOptions& o);

// The initial conditions of the stability map (docs/model.md §10): "rest" is the
// centred state with a 1 micrometre lateral offset, so that an unstable equilibrium of the
// e = 0 wheelset does leave; the "hunting state" is a lateral offset of y0 [m] (default: the
// flange clearance delta), from which a large hunting cycle is reached where one exists.
State rest_state();
State hunting_state(const Parameters& p, double y0 = -1.0);

}  // namespace wheelset
