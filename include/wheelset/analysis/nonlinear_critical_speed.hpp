#pragma once
// The nonlinear critical speed v_lim of the centred wheelset two ways (docs/model.md §10.2):
// continuation of the hunting cycle from the Hopf point, and a ramp-down of the speed from a
// hunting state (docs/stability.md §3). What `wheelset stability --nonlinear` computes.

#include <atomic>

#include "wheelset/analysis/continuation.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/speed_ramp.hpp"

namespace wheelset {

struct NonlinearCriticalSpeed {
  ContinuationResult continuation;
  RampResult ramp;
};

// Continuation up to v_top [m/s] and a ramp-down from v_cr + 5 m/s (tolerance 0.02 m/s) of
// p without eccentricity. Both end early once *stop is set; the caller then discards the
// result. The continuation's flow maps come from `flows` (null: this thread; the same result
// from any source, analysis/variational.hpp).
NonlinearCriticalSpeed nonlinear_critical_speed(const Parameters& p, const LinearCriticalSpeed& lin, double v_top,
                                                const std::atomic<bool>* stop, FlowSource* flows = nullptr);

}  // namespace wheelset
