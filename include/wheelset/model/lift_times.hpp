#pragma once
// The times at which a wheel of the rigid vertical model lifts off or lands again
// (docs/model.md §25). With the rigid contact the normal load depends on time alone,
// N_j(t) = N0 + F_c,j cos(Omega t + sigma_j) (docs/model.md §5), and the force laws clamp
// it at 0 (a lifted wheel transmits nothing): the right-hand side has a kink in t where
// N_j crosses 0, at cos(Omega t + sigma_j) = -N0 / F_c,j, twice per revolution for each
// wheel with F_c,j > N0. The roots are found once, as offsets within one revolution; the
// next one after any t then costs a floor and a few compares, no trigonometry.

#include <array>
#include <cmath>
#include <limits>

#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

class LiftTimes {
 public:
  LiftTimes() = default;  // no wheel lifts

  // the offsets of the model's lift times within one revolution (two acos)
  explicit LiftTimes(const Model& m) noexcept;

  // The first lift-off or landing time after t [s], +infinity when no wheel lifts. It
  // depends on t alone: revolution k's roots are k * period + offset.
  double next_after(double t) const noexcept {
    if (n_ == 0) return std::numeric_limits<double>::infinity();
    const double k = std::floor(t / period_);
    // revolution k holds the answer unless t is past its last root; k + 2 covers the
    // round-off of k * period against t
    for (int r = 0; r < 3; ++r) {
      const double base = (k + r) * period_;
      for (int i = 0; i < n_; ++i)
        if (base + offset_[i] > t) return base + offset_[i];
    }
    return std::numeric_limits<double>::infinity();  // not reached for finite t
  }

  // how many distinct kinks per revolution (0, 2 or 4)
  int per_revolution() const noexcept { return n_; }

 private:
  double period_ = std::numeric_limits<double>::infinity();  // 2 pi / Omega [s]
  std::array<double, 4> offset_{};  // roots within one revolution, ascending [s]
  int n_ = 0;
};

}  // namespace wheelset
