#pragma once
// Early decision of an attractor run of the stability map (docs/model.md §20): a state
// machine fed with the stroboscopic points y(kT) of a run, from t = 0, and with the end of
// every accepted step, that answers whether the class of the run is already decided, so that
// the run can stop before the end of its observation window.
//
// Two decisions:
// - "decayed": the stroboscopic map of a forced periodic response has a fixed point; once the
//   step between consecutive points |y_k - y_(k-1)| has stayed below decayed_step for
//   decayed_periods periods, the transient has died out and the motion is the periodic
//   response: not hunting by either criterion of AttractorOptions (the spread stays far below
//   hunting_spread and growth_floor), and the window's maxima and flange share are those of
//   one period of the orbit.
// - "hunting": a settled limit cycle. The hunting cycles are the intervals between upward
//   zero crossings of y, each with its peak max |y| and its largest stroboscopic step. The
//   run is decided hunting at the end of a cycle when the peaks of the last hunting_cycles
//   cycles agree to hunting_envelope_tol (relative), and the first hunting criterion holds
//   with margins over the last window of the run (the cycles that began in it, in two
//   halves): a stroboscopic step above spread_min in the late half, and the late half's
//   largest peak at least ratio_min times the early half's.
// - "decaying": an oscillation that is not hunting and decays too slowly for "decayed". At a
//   stroboscopic point inside the observation window (a quarter window into it at least), the
//   steps |y_k - y_(k-1)| of the last window, in four quarters, have non-increasing maxima, the
//   late half's largest step is at most spread_max and at most late_over_early_max times the
//   early half's: neither hunting criterion can then hold over the window (docs/model.md §20).
// Derailment and blow-up already end a run at once.

#include <array>
#include <cstddef>
#include <vector>
#include "wheelset/model/enum_names.hpp"

namespace wheelset {

enum class EarlyClass {
  undecided,  // run on
  decayed,    // forced periodic response (or equilibrium) reached: not hunting
  hunting,    // settled hunting limit cycle: hunting
  decaying,   // oscillation decaying steadily inside the window: not hunting
};

inline constexpr EnumName<EarlyClass> early_class_names[] = {{EarlyClass::undecided, "undecided"},
                                                            {EarlyClass::decayed, "decayed"},
                                                            {EarlyClass::hunting, "hunting"},
                                                            {EarlyClass::decaying, "decaying"}};
constexpr std::span<const EnumName<EarlyClass>> enum_names(EarlyClass) noexcept { return early_class_names; }

struct EarlyDecisionRules {
  // Largest step |y_k - y_(k-1)| [m] between stroboscopic points that counts as converged:
  // a tenth of AttractorOptions::growth_floor (1e-8 m), so that the spread of a decided run
  // could not have reached the growth criterion's floor.
  double decayed_step = 1e-9;
  // Consecutive converged steps needed [periods of the wheel rotation].
  std::size_t decayed_periods = 8;
  // Hunting cycles whose peaks must agree, and to what relative tolerance [-], for a settled
  // limit cycle (docs/model.md §20).
  std::size_t hunting_cycles = 8;
  double hunting_envelope_tol = 0.01;
  // Cycles kept for the look back over one window (64: hunting below 32 Hz in a 2 s window).
  static constexpr std::size_t cycle_capacity = 64;
  // Hunting cycles recorded as the window after the decision [cycles].
  std::size_t hunting_record_cycles = 4;
  // false: no "hunting" decision.
  bool decide_hunting = true;
  // false: no "decaying" decision.
  bool decide_decaying = true;
  // Stroboscopic steps kept for the look back over one window (256: a 2 s window at rotation
  // periods down to 7.8 ms, i.e. up to 360 m/s for the default wheel radius).
  static constexpr std::size_t strobe_capacity = 256;
};

// The decisions that rules can take, in the order of docs/model.md §20 (the derailed and
// blown-up stops are not among them: every run has those).
std::vector<EarlyClass> early_decisions_in_use(const EarlyDecisionRules& rules);

// What the hunting decision needs of the run's hunting criterion (AttractorOptions).
struct HuntingDecisionBounds {
  double window = 0.0;      // the observation window looked back over [s]
  double spread_min = 0.0;  // stroboscopic step the late half must show [m]
  double ratio_min = 1.0;   // late half's peak / early half's peak, at least [-]
};

// What the decaying decision needs of the run's window and hunting criterion (AttractorOptions).
struct DecayingDecisionBounds {
  double window = 0.0;               // the observation window looked back over [s]; 0: never decided
  double earliest = 0.0;             // no decision before this time [s]
  double spread_max = 0.0;           // largest stroboscopic step the late half may show [m]
  double late_over_early_max = 0.0;  // late half's largest step / early half's, at most [-]
};

class EarlyDecision {
 public:
  // period: the stroboscopic period T [s] (the wheel's rotation period).
  EarlyDecision(double period, const EarlyDecisionRules& rules, const HuntingDecisionBounds& bounds = {},
                const DecayingDecisionBounds& decaying = {}) noexcept
      : period_(period), rules_(rules), bounds_(bounds), decaying_(decaying) {}

  // The time [s] of the next stroboscopic point the machine wants (0, T, 2T, ...).
  double next_strobe_time() const noexcept { return double(count_) * period_; }

  // The lateral displacement y [m] at next_strobe_time(); returns the decision so far.
  EarlyClass add_strobe(double y) noexcept;

  // The end (t [s], y [m]) of an accepted step, in time order; returns the decision so far.
  EarlyClass add_step_end(double t, double y) noexcept;

  EarlyClass decision() const noexcept { return decision_; }
  // Time of the stroboscopic point or step end that decided [s] (valid once decided).
  double decided_at() const noexcept { return decided_at_; }
  // Length [s] the run records as its window after the decision (valid once decided).
  double record_after() const noexcept { return record_after_; }

 private:
  void close_cycle(double t) noexcept;
  bool settled_hunting(double t) const noexcept;
  bool decaying_steadily(double t) const noexcept;

  double period_;
  EarlyDecisionRules rules_;
  HuntingDecisionBounds bounds_;
  DecayingDecisionBounds decaying_;
  std::size_t count_ = 0;      // stroboscopic points seen
  std::size_t converged_ = 0;  // consecutive converged steps
  double last_y_ = 0.0;        // [m]
  double decided_at_ = 0.0;    // [s]
  double record_after_ = 0.0;  // [s]
  EarlyClass decision_ = EarlyClass::undecided;
  // hunting cycles: the one in progress, and the last hunting_cycles closed ones (a ring)
  struct Cycle {
    double start = 0.0;        // [s]
    double peak = 0.0;         // max |y| [m]
    double strobe_step = 0.0;  // max stroboscopic step inside [m]
  };
  double last_step_y_ = 0.0;   // [m]
  bool cycle_open_ = false;    // an upward zero crossing has been seen
  Cycle open_;
  std::array<Cycle, EarlyDecisionRules::cycle_capacity> closed_{};
  std::size_t n_closed_ = 0;
  // the stroboscopic steps, step k (from point k-1 to k) at k % strobe_capacity (a ring)
  std::array<double, EarlyDecisionRules::strobe_capacity> steps_{};
};

}  // namespace wheelset
