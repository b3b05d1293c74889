#include "wheelset/analysis/speed_ramp.hpp"

#include <algorithm>
#include <cmath>

#include "wheelset/analysis/ramp_search.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

double limit_amplitude_estimate(const std::vector<SectionPoint>& maxima) {
  const std::size_t n = maxima.size();
  if (n < 3) return 0.0;
  double lo = maxima[0].x[Y], hi = lo, mean = 0.0;
  for (const auto& q : maxima) {
    lo = std::min(lo, q.x[Y]);
    hi = std::max(hi, q.x[Y]);
    mean += q.x[Y];
  }
  mean /= double(n);
  if (!(lo > 0.0)) return 0.0;
  // rates between successive maxima, regressed on the amplitude: r = alpha + beta A
  double sa = 0, sr = 0, saa = 0, sar = 0;
  const double m = double(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    // the mean rate over an interval belongs to the interval's mean amplitude (second order)
    const double A = 0.5 * (maxima[k].x[Y] + maxima[k + 1].x[Y]);
    const double rate = std::log(maxima[k + 1].x[Y] / maxima[k].x[Y]) / (maxima[k + 1].t - maxima[k].t);
    sa += A;
    sr += rate;
    saa += A * A;
    sar += A * rate;
  }
  const double r_mean = sr / m;
  const double den = m * saa - sa * sa;
  if (hi - lo <= 1e-3 * mean || !(den > 0.0)) {
    if (std::abs(r_mean) <= 1e-3) return mean;
    return r_mean > 0.0 ? hi : 0.0;
  }
  const double beta = (m * sar - sa * sr) / den;
  const double alpha = (sr - beta * sa) / m;
  if (!(beta < 0.0)) return r_mean > 0.0 ? hi : 0.0;  // no saturating trend visible
  return std::max(-alpha / beta, 0.0);
}

RampResult ramp_down(const Parameters& p, double v_start, const RampOptions& o) {
  RampResult r;
  const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
  auto persists = [&](const AttractorResult& res, double A_lim) {
    return !res.derailed && !res.blow_up && A_lim >= o.min_amplitude && (!forced || res.hunting);
  };
  AttractorOptions first = o.attractor;
  first.settle = o.start_settle;
  const AttractorResult a0 = run_attractor(make_model(p, v_start), hunting_state(p, o.y0), first);
  const double A0 = limit_amplitude_estimate(a0.plane);
  r.points.push_back({v_start, a0.envelope.max_abs_y, A0, persists(a0, A0)});
  if (a0.derailed || a0.blow_up) {
    r.message = "derailed or blew up at the start speed";
    return r;
  }
  if (!r.points.back().persists) {
    r.message = "no hunting at the start speed";
    return r;
  }
  State x = a0.end_state;
  ramp_search(v_start, A0, o, r, [&](double v) {
    const AttractorResult res = run_attractor(make_model(p, v), x, o.attractor);
    const double Al = limit_amplitude_estimate(res.plane);
    const bool ok = persists(res, Al);
    r.points.push_back({v, res.envelope.max_abs_y, Al, ok});
    if (!ok) return RampTry::died;
    x = res.end_state;
    return RampTry::persists;
  });
  return r;
}

}  // namespace wheelset
