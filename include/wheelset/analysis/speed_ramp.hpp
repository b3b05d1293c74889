#pragma once
// Nonlinear critical speed v_lim by the speed-ramp method of the railway dynamics tools
// (docs/model.md §10): start from a large hunting motion above v_cr, lower the speed step
// by step, each time continuing from the previous end state, until the oscillation dies;
// then bisect between the last speed where it persisted and the first where it died.

#include <string>
#include <vector>

#include "wheelset/analysis/attractor.hpp"

namespace wheelset {

struct RampOptions {
  AttractorOptions attractor;   // settle = dwell time per speed [s], window = observation [s]
  double start_settle = 6.0;    // time to reach the hunting cycle at v_start [s]
  double y0 = -1.0;             // initial lateral offset [m] (-1: the flange clearance)
  double coarse_step = 5.0;     // first speed decrement [m/s]
  double tol = 0.05;            // final bracket width [m/s]
  double v_floor = 1.0;         // lowest speed tried [m/s]
  // The oscillation persists at a speed if the amplitude it is heading for, estimated from
  // the return map of successive maxima of y in the observation window (see
  // limit_amplitude_estimate), is at least min_amplitude [m]; for e != 0 the attractor run
  // must in addition be classified as hunting (a forced response has maxima too).
  double min_amplitude = 0.02e-3;
};

// Amplitude [m] that a sequence of maxima y_k (Poincare points on ydot = 0, y > 0) is heading
// for. The amplitude equation of this model's hunting, A' = sigma A - c A^2 (the creep law's
// |xi| xi term gives the quadratic), is fitted to the maxima: the rate
// r_k = ln(y_{k+1}/y_k)/(t_{k+1} - t_k) is regressed linearly on (y_k + y_{k+1})/2, and A* is the zero of
// the fitted line. A cycle being approached, from above or below, gives its amplitude; a
// decaying oscillation gives A* <= 0 (returned as 0) however slowly it decays, which is what
// separates the two near a Hopf point where both are slow (critical slowing down). Maxima
// that are nearly constant (spread < 1e-3 of their mean) return their mean if their rate is
// below 1e-3 /s in size, else the largest maximum (growing) or 0 (decaying).
double limit_amplitude_estimate(const std::vector<SectionPoint>& maxima);

struct RampPoint {
  double speed = 0.0;      // [m/s]
  double amplitude = 0.0;  // max |y| over the observation window [m]
  double limit_amplitude = 0.0;  // limit_amplitude_estimate of the window's maxima [m]
  bool persists = false;
};

struct RampResult {
  bool found = false;
  std::string message;
  double v_lim = 0.0;      // midpoint of the final bracket [m/s]
  double v_persist = 0.0;  // lowest speed where the hunting persisted [m/s]
  double v_died = 0.0;     // highest speed where it died [m/s]
  double amplitude_at_v_persist = 0.0;  // [m]
  std::vector<RampPoint> points;  // in the order computed
};

// Ramp from v_start [m/s] down, for the parameters p as given (e included).
RampResult ramp_down(const Parameters& p, double v_start, const RampOptions& o);

}  // namespace wheelset
