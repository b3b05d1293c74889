#include "wheelset/model/lift_times.hpp"

#include <algorithm>
#include <numbers>

namespace wheelset {

// Out of line: inlined into a caller's WheelsetSystem, GCC 12 reports a false -Warray-bounds
// in std::sort over the offsets.
LiftTimes::LiftTimes(const Model& m) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (!(m.Omega > 0.0)) return;
  period_ = two_pi / m.Omega;
  // mass angle vartheta_j = Omega t + sigma_j: sigma_R = sigma_L + beta (docs/model.md §5)
  const double sigma[2] = {m.p.sigma_L, m.p.sigma_L + m.p.beta};
  for (int j = 0; j < 2; ++j) {
    // F_c <= N0: the load touches 0 at most, without a kink (or never gets there)
    if (!(m.F_c[j] > m.p.N0)) continue;
    const double alpha = std::acos(-m.p.N0 / m.F_c[j]);  // in (pi/2, pi) [rad]
    for (const double root : {alpha, -alpha}) {
      const double offset = (root - sigma[j]) / m.Omega;  // [s]
      double o = offset - period_ * std::floor(offset / period_);
      if (!(o < period_)) o = 0.0;  // the floor's round-off at a multiple of the period
      offset_[n_++] = std::max(o, 0.0);
    }
  }
  std::sort(offset_.begin(), offset_.begin() + n_);
  // equal wheels in phase (beta = 0) lift together: one kink
  n_ = static_cast<int>(std::unique(offset_.begin(), offset_.begin() + n_) - offset_.begin());
}

}  // namespace wheelset
