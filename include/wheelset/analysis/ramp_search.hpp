#pragma once
// The search of the speed ramp (docs/model.md §10.2), for any model that can run one speed
// from the state of the lowest speed where hunting persisted: the single wheelset's
// (analysis/speed_ramp.cpp) and a vehicle's (analysis/vehicle_bifurcation.cpp, §29.13).

#include "wheelset/analysis/speed_ramp.hpp"

namespace wheelset {

enum class RampTry { persists, died, stopped };

// From v_start [m/s], where the hunting persisted with the limit amplitude A_start [m]: down
// in steps of o.coarse_step to o.v_floor until the hunting dies, then bisection of the last
// step to o.tol. try_speed(v) runs speed v from the state of the lowest persisting speed,
// appends its RampPoint to r.points and, when the hunting persists, keeps its end state for
// the next try. Fills r's bracket, v_lim, amplitude_at_v_persist, found and message.
template <class TrySpeed>
void ramp_search(double v_start, double A_start, const RampOptions& o, RampResult& r, TrySpeed&& try_speed) {
  double A = A_start;
  double v_hi = v_start;  // persisting
  double v_lo = -1.0;     // died
  auto step = [&](double v) {
    const RampTry t = try_speed(v);
    if (t == RampTry::persists) {
      v_hi = v;
      A = r.points.back().limit_amplitude;
    } else if (t == RampTry::died) {
      v_lo = v;
    } else {
      r.message = "stopped";
    }
    return t;
  };
  for (double v = v_start - o.coarse_step; v >= o.v_floor; v -= o.coarse_step) {
    const RampTry t = step(v);
    if (t == RampTry::stopped) return;
    if (t == RampTry::died) break;
  }
  if (v_lo < 0.0) {
    r.message = "hunting persisted down to v_floor";
    r.v_persist = v_hi;
    return;
  }
  // bisection, always continuing from the state at the lowest persisting speed
  while (v_hi - v_lo > o.tol)
    if (step(0.5 * (v_hi + v_lo)) == RampTry::stopped) return;
  r.found = true;
  r.v_persist = v_hi;
  r.v_died = v_lo;
  r.v_lim = 0.5 * (v_hi + v_lo);
  r.amplitude_at_v_persist = A;
  r.message = "hunting died";
}

}  // namespace wheelset
