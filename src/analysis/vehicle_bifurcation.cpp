// The bifurcation sweep and the speed ramp of a bogie or a car (docs/model.md §29.13).
#include "wheelset/analysis/vehicle_bifurcation.hpp"

#include <algorithm>
#include <cmath>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/ramp_search.hpp"
#include "wheelset/model/vehicle/system.hpp"

namespace wheelset {

Eigen::VectorXd vehicle_start_state(Vehicle vehicle, const State& x0) {
  const int n = wheelset_count(vehicle);
  const int size = vehicle == Vehicle::car ? VehicleLayout<4>::size : VehicleLayout<2>::size;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(size);
  for (int i = 0; i < n; ++i) x.segment<state_size>(state_size * i) = x0;
  return x;
}

Parameters vehicle_without_eccentricity(Parameters p) {
  p = without_eccentricity(p);
  for (WheelsetGpe& g : p.vehicle.other_wheelsets) g.e_L = g.e_R = 0.0;
  return p;
}

bool vehicle_has_gpe(const Parameters& p) {
  if (p.e_L != 0.0 || p.e_R != 0.0) return true;
  return std::any_of(p.vehicle.other_wheelsets.begin(), p.vehicle.other_wheelsets.end(),
                     [](const WheelsetGpe& g) { return g.e_L != 0.0 || g.e_R != 0.0; });
}

std::vector<VehicleSweepPoint> vehicle_speed_sweep(const Parameters& p, const std::vector<double>& speeds, bool down,
                                                   const State& x_start, const AttractorOptions& o,
                                                   const std::function<void(std::size_t)>& progress, bool reseed) {
  const int n = wheelset_count(p.vehicle.vehicle);
  const Eigen::VectorXd start = vehicle_start_state(p.vehicle.vehicle, x_start);
  std::vector<VehicleSweepPoint> out;
  out.reserve(speeds.size());
  Eigen::VectorXd x = start;
  for (double v : speeds) {
    VehicleSweepPoint sp;
    sp.speed = v;
    sp.down = down;
    sp.run = run_vehicle_attractor_from(make_vehicle_model(p, v), x, o);
    if (sp.run.worst.stopped) break;
    x = (sp.run.worst.derailed || sp.run.worst.blow_up) ? start : sp.run.end_state;
    if (reseed) {
      // the single wheelset's rule (§10), on every wheelset at once: a real track disturbs
      // the whole vehicle, and an up-sweep settled on the exact equilibrium stays there
      const double y_seed = std::abs(x_start[Y]);
      bool decayed = sp.run.worst.envelope.max_abs_y < y_seed;
      for (int i = 0; i < n; ++i) decayed = decayed && std::abs(x[state_size * i + Y]) < y_seed;
      if (decayed)
        for (int i = 0; i < n; ++i) x[state_size * i + Y] += x_start[Y];
    }
    out.push_back(std::move(sp));
    if (progress) progress(out.size());
  }
  return out;
}

RampResult vehicle_ramp_down(const Parameters& p, double v_start, const RampOptions& o) {
  RampResult r;
  const bool forced = vehicle_has_gpe(p);
  // the largest limit amplitude over the wheelsets (§10.2's estimate on each wheelset's maxima)
  auto limit_amplitude = [](const VehicleAttractorResult& res) {
    double a = 0.0;
    for (const AttractorResult& w : res.wheelset) a = std::max(a, limit_amplitude_estimate(w.plane));
    return a;
  };
  auto persists = [&](const VehicleAttractorResult& res, double A_lim) {
    return !res.worst.derailed && !res.worst.blow_up && A_lim >= o.min_amplitude && (!forced || res.worst.hunting);
  };
  AttractorOptions first = o.attractor;
  first.settle = o.start_settle;
  const VehicleAttractorResult a0 = run_vehicle_attractor_from(
      make_vehicle_model(p, v_start), vehicle_start_state(p.vehicle.vehicle, hunting_state(p, o.y0)), first);
  const double A0 = limit_amplitude(a0);
  r.points.push_back({v_start, a0.worst.envelope.max_abs_y, A0, persists(a0, A0)});
  if (a0.worst.stopped) {
    r.message = "stopped";
    return r;
  }
  if (a0.worst.derailed || a0.worst.blow_up) {
    r.message = "derailed or blew up at the start speed";
    return r;
  }
  if (!r.points.back().persists) {
    r.message = "no hunting at the start speed";
    return r;
  }
  Eigen::VectorXd x = a0.end_state;
  ramp_search(v_start, A0, o, r, [&](double v) {
    const VehicleAttractorResult res = run_vehicle_attractor_from(make_vehicle_model(p, v), x, o.attractor);
    const double Al = limit_amplitude(res);
    const bool ok = persists(res, Al);
    r.points.push_back({v, res.worst.envelope.max_abs_y, Al, ok});
    if (res.worst.stopped) return RampTry::stopped;
    if (!ok) return RampTry::died;
    x = res.end_state;
    return RampTry::persists;
  });
  return r;
}

}  // namespace wheelset
