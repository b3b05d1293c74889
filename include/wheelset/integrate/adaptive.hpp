#pragma once
// Error-controlled integration with the Dormand-Prince 5(4) pair and dense output; the
// switching events of a SwitchedSystem are located by integrate/event_location.hpp, and
// the steps of a system with TimeBreakpoints end exactly on each breakpoint.
//
// Why breakpoints: a kink of the right-hand side in t inside a step breaks the method's
// order there, and the step-size control finds it only by rejecting steps around it. A
// kink at a known time costs nothing of the kind: the trial step that would pass it is
// shortened to end on it (as the last step is shortened to end on t1), and the step after
// it resumes with the size the controller had chosen before the shortening, not with the
// at most fac_max-fold growth of the short step. The right-hand side stays continuous
// across a kink, so the stepper's first stage (FSAL) stays valid and no restart is needed.

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/integrate/event_location.hpp"
#include "wheelset/integrate/step_size_factor.hpp"
#include "wheelset/integrate/system.hpp"
#include "wheelset/model/number.hpp"

namespace wheelset::integrate {

struct AdaptiveOptions {
  double rtol = 1e-9;          // relative tolerance [-]
  double atol = 1e-12;         // absolute tolerance, in the units of each state component
  double h_initial = 0.0;      // first step [s]; 0 chooses one automatically
  double h_max = std::numeric_limits<double>::infinity();  // largest step [s]
  bool adaptive = true;        // false: constant step h_initial (convergence studies)
  bool locate_events = true;   // locate switching events of a SwitchedSystem
  long max_steps = 2'000'000'000L;
  double safety = 0.9;         // step-size controller safety factor
  double fac_min = 0.2;        // smallest step shrink factor
  double fac_max = 5.0;        // largest step growth factor
};

namespace detail {

// The mean square of err scaled by atol + rtol max(|x0|, |x1|): the square of Hairer's RMS
// error norm. The controller decides on the square, so that no square root and no division
// lie on the path from one step to the next (the mean is a multiply by 1/n). For a 6-vector
// (the rigid model's State) the sum of squares is written out in a fixed order, the one
// Eigen's reduction takes on the x86-64 baseline (packets of 2: (q0 + (q2 + q4)) + (q1 +
// (q3 + q5))), so the bits do not depend on Eigen's vectorisation and the SIMD lanes
// (lanes/lane_step.cpp) compute the same value in their vectors; the max is std::max's
// a < b ? b : a, as Eigen's.
// The 6-vector's mean square, generic over the number type Real (double, or the SIMD lanes'
// type with Vec their vector of six lanes: lanes/lane_step.cpp).
template <class Real, class Vec>
[[gnu::always_inline]] inline Real error_mean_square_6(const Vec& err, const Vec& x0, const Vec& x1, Real rtol,
                                                       Real atol) {
  using std::abs;
  Real q[6];
  for (int i = 0; i < 6; ++i) {
    const Real a0 = abs(x0[i]), a1 = abs(x1[i]);
    // a multiply by the scale's inverse: the inverse is ready before err, the division
    // would wait for it
    const Real r = err[i] * (1.0 / (atol + rtol * select(a0 < a1, a1, a0)));
    q[i] = r * r;
  }
  return ((q[0] + (q[2] + q[4])) + (q[1] + (q[3] + q[5]))) * (1.0 / 6.0);
}

template <class Vec>
double error_mean_square(const Vec& err, const Vec& x0, const Vec& x1, double rtol, double atol) {
  if constexpr (Vec::SizeAtCompileTime == 6) {
    return error_mean_square_6<double>(err, x0, x1, rtol, atol);
  } else {
    const Vec scale = (atol + rtol * x0.cwiseAbs().cwiseMax(x1.cwiseAbs()).array()).matrix();
    return (err.cwiseQuotient(scale)).squaredNorm() * (1.0 / static_cast<double>(err.size()));
  }
}

struct NoEvents {};

}  // namespace detail

// One error-controlled integration from t0 to t1 [s], as a resumable object: start(), then
// per trial step next_trial(), the trial itself (trial(), or the same arithmetic computed
// elsewhere and loaded into the stepper, e.g. by SIMD lanes), and after_trial(obs) with
// error control, event location, acceptance and the observer. integrate_adaptive is the
// plain loop over it; a driver that advances several runs in turn uses the same pieces,
// so a run's steps do not depend on which driver advanced it.
template <class Vec, class Sys>
class AdaptiveRun {
 public:
  static constexpr bool switched = SwitchedSystem<Sys, Vec>;
  static constexpr bool has_breakpoints = TimeBreakpoints<Sys>;

  // x is the state, updated after every accepted step; dp, sys and x must outlive the run.
  AdaptiveRun(DormandPrince54<Vec>& dp, Sys& sys, Vec& x, const AdaptiveOptions& opt) noexcept
      : dp_(&dp), sys_(&sys), x_(&x), opt_(&opt) {}

  void start(double t0, double t1) {
    Vec& x = *x_;
    const AdaptiveOptions& opt = *opt_;
    st_ = Statistics{};
    st_.t = t0;
    t_ = t0;
    t1_ = t1;
    events_ = switched && opt.locate_events;
    if constexpr (switched) {
      if (events_) locator_.start(*sys_, x, t0, t1);
    }
    dp_->init(*sys_, x, t_);
    st_.rhs_evaluations += 1;
    fac_max_ = opt.fac_max;
    h_ = opt.h_initial;
    if (!(h_ > 0.0)) h_ = initial_step();
    // a constant-step run (convergence studies) keeps its steps
    breakpoint_ = opt.adaptive ? next_breakpoint_after(t0) : std::numeric_limits<double>::infinity();
  }

  // Prepares the next trial step (its size h()); false when the run is over: the end time
  // is reached or it stopped (statistics().stop).
  bool next_trial() {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    if (!(t_ < t1_)) return false;
    if (st_.accepted + st_.rejected >= opt_->max_steps) {
      st_.stop = Stop::MaxSteps;
      return false;
    }
    last_ = false;
    on_breakpoint_ = false;
    if (t_ + h_ >= t1_ || t1_ - (t_ + h_) <= 1e-12 * h_) {
      h_ = t1_ - t_;
      last_ = true;
    } else if (t_ + h_ >= breakpoint_) {  // never true without breakpoints (+infinity)
      h_resume_ = h_;
      h_ = breakpoint_ - t_;
      on_breakpoint_ = true;
    }
    if (h_ <= 16.0 * eps * std::max(std::abs(t_), 1.0)) {
      st_.stop = Stop::StepUnderflow;
      return false;
    }
    return true;
  }

  // The trial step (t, h) on this thread.
  void trial() { dp_->try_step(*sys_, *x_, t_, h_, x1_, err_); }

  // Error control, events, acceptance and obs(dp) after the trial (x1, err); false when
  // the run stopped (statistics().stop).
  template <class Observer>
  bool after_trial(Observer& obs) {
    const AdaptiveOptions& opt = *opt_;
    const double e2 = opt.adaptive ? detail::error_mean_square(err_, *x_, x1_, opt.rtol, opt.atol) : 0.0;
    return after_trial(obs, e2, [] {});
  }

  // after_trial for a trial computed elsewhere (SIMD lanes) that also computed its error's
  // mean square e2, bit for bit detail::error_mean_square's (unused by a constant-step run);
  // load() puts the trial into trial_end() and the stepper, and is called only if the step
  // is accepted (a rejected trial is not read). The factor safety e2^(-1/10) is Hairer's
  // safety err^(-1/5) of the RMS norm err = sqrt(e2).
  template <class Observer, class LoadTrial>
  bool after_trial(Observer& obs, double e2, LoadTrial&& load) {
    const AdaptiveOptions& opt = *opt_;
    Vec& x = *x_;
    st_.rhs_evaluations += DormandPrince54<Vec>::stages;
    double factor = 1.0;
    if (opt.adaptive) {
      if (!(e2 <= 1.0)) {  // also catches NaN
        ++st_.rejected;
        factor = std::isfinite(e2) ? std::max(opt.fac_min, opt.safety * inverse_tenth_root(e2)) : opt.fac_min;
        h_ *= factor;
        fac_max_ = 1.0;  // no growth right after a rejection
        return true;
      }
      factor = e2 == 0.0 ? fac_max_ : std::clamp(opt.safety * inverse_tenth_root(e2), opt.fac_min, fac_max_);
      fac_max_ = opt.fac_max;
      load();
    } else {
      load();
      if (!x1_.allFinite()) {
        st_.stop = Stop::NonFinite;
        return false;
      }
    }

    bool crossed = false;
    if constexpr (switched) {
      if (events_) {
        double theta = 1.0;
        const EventOutcome ev = locator_.check(*sys_, *dp_, x, t_, h_, x1_, err_, theta, st_);
        if (ev == EventOutcome::Retry) return true;
        if (ev == EventOutcome::Retaken) {  // ends before t1 and before the breakpoint
          crossed = true;
          last_ = false;
          on_breakpoint_ = false;
          factor /= theta;  // resume with the step size the controller chose
        }
      }
    }

    dp_->accept();
    ++st_.accepted;
    x = x1_;
    t_ = last_ ? t1_ : (on_breakpoint_ ? breakpoint_ : t_ + h_);
    st_.t = t_;
    if (!x.allFinite()) {
      st_.stop = Stop::NonFinite;
      return false;
    }
    const bool go_on = obs(*dp_);
    if constexpr (switched) {
      if (crossed) locator_.apply(*sys_, *dp_, x, t_, st_);
    }
    if (!go_on) {
      st_.stop = Stop::Observer;
      return false;
    }
    if (on_breakpoint_) {
      // the step the controller chose before the shortening, or the growth the short step
      // itself allows if that is more (h_resume_ <= h_max: it was a trial step's size)
      h_ = std::min(std::max(h_ * factor, h_resume_), opt.h_max);
      breakpoint_ = next_breakpoint_after(t_);
    } else if (opt.adaptive) {
      h_ = std::min(h_ * factor, opt.h_max);
    } else {
      h_ = opt.h_initial;
    }
    return true;
  }

  double t() const noexcept { return t_; }  // time reached [s]
  double h() const noexcept { return h_; }  // size of the next trial step [s]
  const Vec& state() const noexcept { return *x_; }
  const Statistics& statistics() const noexcept { return st_; }
  DormandPrince54<Vec>& stepper() noexcept { return *dp_; }
  Sys& system() noexcept { return *sys_; }
  // where a trial computed elsewhere puts its result (its error's mean square goes to after_trial)
  Vec& trial_end() noexcept { return x1_; }

 private:
  // First step (Hairer, Norsett & Wanner, section II.4, algorithm for the starting step).
  double initial_step() {
    const Vec& x = *x_;
    const AdaptiveOptions& opt = *opt_;
    const Vec& f0 = dp_->derivative_begin();
    const Vec sc = (opt.atol + opt.rtol * x.cwiseAbs().array()).matrix();
    const double d0 = x.cwiseQuotient(sc).norm() / std::sqrt(double(x.size()));
    const double d1 = f0.cwiseQuotient(sc).norm() / std::sqrt(double(x.size()));
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, opt.h_max);
    const Vec x_try = x + h0 * f0;
    Vec f1;
    (*sys_)(x_try, f1, t_ + h0);
    st_.rhs_evaluations += 1;
    const double d2 = (f1 - f0).cwiseQuotient(sc).norm() / std::sqrt(double(x.size())) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.2);
    return std::min({100.0 * h0, h1, opt.h_max});
  }

  // The first breakpoint after t that a step can resolve: one within a few ulp of t (two
  // coinciding kinks, or a kink the previous step landed on) is passed over.
  double next_breakpoint_after(double t) const {
    if constexpr (has_breakpoints) {
      constexpr double eps = std::numeric_limits<double>::epsilon();
      double b = sys_->next_breakpoint(t);
      while (b - t <= 64.0 * eps * std::max(std::abs(t), 1.0)) b = sys_->next_breakpoint(b);
      return b;
    } else {
      return std::numeric_limits<double>::infinity();
    }
  }

  DormandPrince54<Vec>* dp_;
  Sys* sys_;
  Vec* x_;
  const AdaptiveOptions* opt_;
  std::conditional_t<switched, EventLocator<Sys, Vec>, detail::NoEvents> locator_;
  Statistics st_;
  Vec x1_, err_;
  double t_ = 0.0, t1_ = 0.0, h_ = 0.0, fac_max_ = 0.0;
  double breakpoint_ = std::numeric_limits<double>::infinity();  // next breakpoint [s]
  double h_resume_ = 0.0;  // the controller's step before it was shortened to the breakpoint [s]
  bool events_ = false, last_ = false, on_breakpoint_ = false;
};

// Integrates x from t0 to t1 [s]. After every accepted step the observer is called as
// bool obs(const DormandPrince54<Vec>& step): the step's begin/end states and its dense
// output are available through `step`; returning false stops with Stop::Observer.
template <class Vec, class Sys, class Observer>
Statistics integrate_adaptive(DormandPrince54<Vec>& dp, Sys& sys, Vec& x, double t0, double t1,
                              const AdaptiveOptions& opt, Observer&& obs) {
  AdaptiveRun<Vec, Sys> run(dp, sys, x, opt);
  run.start(t0, t1);
  while (run.next_trial()) {
    run.trial();
    if (!run.after_trial(obs)) break;
  }
  return run.statistics();
}

}  // namespace wheelset::integrate
