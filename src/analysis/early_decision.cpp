#include "wheelset/analysis/early_decision.hpp"

#include <algorithm>
#include <cmath>

namespace wheelset {

std::vector<EarlyClass> early_decisions_in_use(const EarlyDecisionRules& rules) {
  std::vector<EarlyClass> in_use{EarlyClass::decayed};
  if (rules.decide_hunting) in_use.push_back(EarlyClass::hunting);
  if (rules.decide_decaying) in_use.push_back(EarlyClass::decaying);
  return in_use;
}

EarlyClass EarlyDecision::add_strobe(double y) noexcept {
  const double t = next_strobe_time();
  if (count_ > 0 && decision_ == EarlyClass::undecided) {
    const double step = std::abs(y - last_y_);
    // !(a < b) also resets on NaN: a non-finite run is never decided here
    if (step < rules_.decayed_step) ++converged_;
    else converged_ = 0;
    if (cycle_open_) open_.strobe_step = std::max(open_.strobe_step, step);
    steps_[count_ % steps_.size()] = step;
    if (converged_ >= rules_.decayed_periods) {
      decision_ = EarlyClass::decayed;
      decided_at_ = t;
      record_after_ = period_;
    } else if (rules_.decide_decaying && decaying_steadily(t)) {
      decision_ = EarlyClass::decaying;
      decided_at_ = t;
      record_after_ = 0.0;  // the window's maxima are in its part already recorded
    }
  }
  last_y_ = y;
  ++count_;
  return decision_;
}

EarlyClass EarlyDecision::add_step_end(double t, double y) noexcept {
  if (decision_ != EarlyClass::undecided || !rules_.decide_hunting) return decision_;
  const bool upward = last_step_y_ <= 0.0 && y > 0.0;
  last_step_y_ = y;
  if (upward) {
    if (cycle_open_) close_cycle(t);
    cycle_open_ = true;
    open_ = Cycle{t, std::abs(y), 0.0};
  } else if (cycle_open_) {
    open_.peak = std::max(open_.peak, std::abs(y));
  }
  return decision_;
}

// The cycle in progress ends at t; decides "hunting" if the run is on a settled limit cycle.
void EarlyDecision::close_cycle(double t) noexcept {
  closed_[n_closed_ % closed_.size()] = open_;
  ++n_closed_;
  if (!settled_hunting(t)) return;
  decision_ = EarlyClass::hunting;
  decided_at_ = t;
  const Cycle& last = closed_[(n_closed_ - 1) % closed_.size()];
  record_after_ = double(rules_.hunting_record_cycles) * (t - last.start);
}

// The rule of docs/model.md §20 on the closed cycles, the last one ending at t [s]; written so
// that NaN never decides.
bool EarlyDecision::settled_hunting(double t) const noexcept {
  const std::size_t cap = closed_.size(), k = std::clamp<std::size_t>(rules_.hunting_cycles, 1, cap);
  const double from = t - bounds_.window, half = t - 0.5 * bounds_.window;
  if (n_closed_ < k || !(from >= 0.0)) return false;
  double lo = 0.0, hi = 0.0, early = 0.0, late = 0.0, late_step = 0.0;
  bool reached_back = false;  // the cycles kept reach back over the whole window
  for (std::size_t j = 0; j < std::min(n_closed_, cap); ++j) {
    const Cycle& c = closed_[(n_closed_ - 1 - j) % cap];
    if (j < k) {
      lo = j == 0 ? c.peak : std::min(lo, c.peak);
      hi = std::max(hi, c.peak);
    }
    if (c.start < from) {
      reached_back = true;
    } else if (c.start < half) {
      early = std::max(early, c.peak);
    } else {
      late = std::max(late, c.peak);
      late_step = std::max(late_step, c.strobe_step);
    }
  }
  return reached_back && hi - lo <= rules_.hunting_envelope_tol * hi && late_step > bounds_.spread_min &&
         late >= bounds_.ratio_min * early && early > 0.0;
}

// The rule of docs/model.md §20 on the stroboscopic steps of the last window, the last one
// ending at the point t = count_ T [s]; written so that NaN never decides.
bool EarlyDecision::decaying_steadily(double t) const noexcept {
  const auto n = static_cast<std::size_t>(decaying_.window / period_);  // steps in the look back
  if (!(t >= decaying_.earliest) || n < 8 || n > steps_.size() || count_ < n) return false;
  std::array<double, 4> quarter{};  // largest step of each quarter of the look back, oldest first [m]
  for (std::size_t j = 0; j < n; ++j) {
    const double s = steps_[(count_ + 1 - n + j) % steps_.size()];
    if (!(s >= 0.0)) return false;
    double& q = quarter[4 * j / n];
    q = std::max(q, s);
  }
  return quarter[1] <= quarter[0] && quarter[2] <= quarter[1] && quarter[3] <= quarter[2] &&
         quarter[2] <= decaying_.spread_max && quarter[2] <= decaying_.late_over_early_max * quarter[0] &&
         quarter[0] > 0.0;
}

}  // namespace wheelset
