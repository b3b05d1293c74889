#include "wheelset/analysis/attractor.hpp"

#include <algorithm>
#include <cmath>

#include "wheelset/integrate/adaptive.hpp"

namespace wheelset {

State rest_state() {
  State x = State::Zero();
  x[Y] = 1e-6;
  return x;
}

State hunting_state(const Parameters& p, double y0) {
  State x = State::Zero();
  x[Y] = y0 > 0.0 ? y0 : p.delta;
  return x;
}

AttractorResult run_attractor(const Model& m, const State& x0, const AttractorOptions& o) {
  AttractorResult r;
  const double T = rotation_period(m);
  const double tw0 = o.settle, t_end = o.settle + o.window;
  const double delta = m.p.delta;
  WheelsetSystem sys(m);
  integrate::DormandPrince54<State> dp;
  State x = x0;
  double contact_time = 0.0;
  double next_strobe = std::ceil(tw0 / T - 1e-12) * T;
  double k_strobe = std::ceil(tw0 / T - 1e-12);
  State xs;
  const auto st = integrate::integrate_adaptive(
      dp, sys, x, 0.0, t_end, adaptive_options(o.flow), [&](const integrate::DormandPrince54<State>& step) {
        const double t0 = step.t_begin(), t1 = step.t_end();
        const State& x1 = step.state_end();
        if (o.stop != nullptr && o.stop->load(std::memory_order_relaxed)) {
          r.stopped = true;
          return false;
        }
        if (std::abs(x1[Y]) > o.derail_limit) {
          r.derailed = true;
          return false;
        }
        if (t1 <= tw0) return true;
        const double tm = 0.5 * (t0 + t1);
        step.dense(tm, xs);
        const double a = std::max(t0, tw0);
        // each step lies on one flange branch (the integrator locates the switches), so the
        // midpoint tells whether the whole step is in contact
        if (std::abs(xs[Y]) > delta) contact_time += t1 - a;
        const double t_half = tw0 + 0.5 * o.window;
        if (tm >= tw0) {
          r.max_abs_y = std::max(r.max_abs_y, std::abs(xs[Y]));
          double& half_mid = tm < t_half ? r.max_abs_y_early : r.max_abs_y_late;
          half_mid = std::max(half_mid, std::abs(xs[Y]));
        }
        r.max_abs_y = std::max(r.max_abs_y, std::abs(x1[Y]));
        double& half_end = t1 < t_half ? r.max_abs_y_early : r.max_abs_y_late;
        half_end = std::max(half_end, std::abs(x1[Y]));
        const Outputs out = evaluate_outputs(m, x1, t1);
        r.max_YQ = std::max({r.max_YQ, std::abs(out.YQ[0]), std::abs(out.YQ[1])});
        r.max_SumY = std::max(r.max_SumY, std::abs(out.SumY));
        if (out.lifted[0] || out.lifted[1]) r.wheel_lift = true;
        while (next_strobe <= t1 + 1e-12 * T) {
          if (next_strobe >= t0 && r.strobe.size() < o.max_points) {
            State xk;
            if (next_strobe >= t1) xk = x1;
            else step.dense(next_strobe, xk);
            r.strobe.push_back({next_strobe, xk});
          }
          k_strobe += 1.0;
          next_strobe = k_strobe * T;
        }
        const State& xb = step.state_begin();
        if (xb[YDOT] > 0.0 && x1[YDOT] <= 0.0 && r.plane.size() < o.max_points) {
          auto g = [&](double t) {
            State z;
            step.dense(t, z);
            return z[YDOT];
          };
          const double tc = integrate::detail::bracketed_root(g, t0, xb[YDOT], t1, x1[YDOT], 1e-13 * (t1 - t0) + 1e-15);
          State z;
          step.dense(tc, z);
          if (z[Y] > 0.0 && tc >= tw0) r.plane.push_back({tc, z});
        }
        return true;
      });
  r.end_state = x;
  r.t_end = st.t;
  if (!r.derailed && !r.stopped && (st.stop != integrate::Stop::Completed || !x.allFinite())) r.blow_up = true;
  if (!x.allFinite()) r.end_state = x0;
  r.flange_fraction = o.window > 0.0 ? std::clamp(contact_time / o.window, 0.0, 1.0) : 0.0;
  const std::size_t n = r.strobe.size();
  r.spread_early = section_spread_y(r.strobe, 0, n / 2 + 1);
  r.spread_late = section_spread_y(r.strobe, n / 2, n);
  r.hunting = (r.spread_late > o.hunting_spread && r.max_abs_y_late >= o.decay_ratio * r.max_abs_y_early) ||
              (r.spread_late > o.growth_floor && r.spread_late > o.growth_ratio * r.spread_early);
  if (r.derailed) r.hunting = true;  // the motion left the track: certainly not a decaying one
  return r;
}

}  // namespace wheelset
