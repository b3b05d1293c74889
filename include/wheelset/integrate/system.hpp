#pragma once
// What the integrators need from a model, and nothing more (Boost.Odeint style): a
// callable sys(x, dxdt, t) on a fixed-size Eigen vector. A system may in addition be
// *switched*: it then offers continuous switching functions whose signs select a smooth
// branch of its right-hand side, and lets the integrator lock that branch for a step.
// A system may also name *time breakpoints*: known times at which its right-hand side has
// a kink in t alone; the adaptive integrator then ends a step exactly on each of them.

#include <array>
#include <concepts>

namespace wheelset::integrate {

template <class Sys, class Vec>
concept System = requires(Sys& sys, const Vec& x, Vec& dxdt, double t) {
  { sys(x, dxdt, t) };
};

template <class Sys, class Vec>
concept SwitchedSystem = System<Sys, Vec> && requires(Sys& sys, const Vec& x, double t) {
  { Sys::n_switching } -> std::convertible_to<int>;
  { sys.switching_functions(x, t) } -> std::same_as<std::array<double, Sys::n_switching>>;
  { sys.set_region(std::array<int, Sys::n_switching>{}) };
};

// sys.next_breakpoint(t): the first time > t [s] at which the right-hand side has a kink
// in t (a break in its derivative with respect to t), +infinity when there is none. It
// must depend on t alone (not on the order of calls), so that runs stay reproducible.
template <class Sys>
concept TimeBreakpoints = requires(const Sys& sys, double t) {
  { sys.next_breakpoint(t) } -> std::convertible_to<double>;
};

// Why an integration stopped.
enum class Stop {
  Completed,      // reached the end time
  Observer,       // the observer asked to stop (e.g. derailment)
  NonFinite,      // the state became NaN or infinite
  StepUnderflow,  // the adaptive step size fell below what double precision resolves
  MaxSteps,       // the step budget ran out
};

const char* to_string(Stop s) noexcept;

struct Statistics {
  Stop stop = Stop::Completed;
  double t = 0.0;        // time reached [s]
  long accepted = 0;     // accepted steps
  long rejected = 0;     // rejected steps (adaptive only)
  long events = 0;       // located switching events
  long rhs_evaluations = 0;
};

inline const char* to_string(Stop s) noexcept {
  switch (s) {
    case Stop::Completed: return "completed";
    case Stop::Observer: return "stopped";
    case Stop::NonFinite: return "non_finite_state";
    case Stop::StepUnderflow: return "step_size_underflow";
    case Stop::MaxSteps: return "max_steps";
  }
  return "unknown";
}

}  // namespace wheelset::integrate
