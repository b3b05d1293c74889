// The attractor run of a bogie or a car (docs/model.md §29.9).
#include "wheelset/analysis/vehicle_attractor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "wheelset/analysis/vehicle_attractor_observer.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/vehicle/track_system.hpp"

namespace wheelset {

SafetyEnvelope worst_wheel_envelope(const std::vector<SafetyEnvelope>& per_wheelset) {
  SafetyEnvelope w;
  for (const SafetyEnvelope& e : per_wheelset) {
    w.max_abs_y = std::max(w.max_abs_y, e.max_abs_y);
    w.flange_contact_fraction = std::max(w.flange_contact_fraction, e.flange_contact_fraction);
    w.max_YQ = std::max(w.max_YQ, e.max_YQ);
    w.max_SumY = std::max(w.max_SumY, e.max_SumY);
    w.max_unloading = std::max(w.max_unloading, e.max_unloading);
    w.max_wheel_load = std::max(w.max_wheel_load, e.max_wheel_load);
    w.contact_loss_time = std::max(w.contact_loss_time, e.contact_loss_time);
    if (e.wheel_lift && (!w.wheel_lift || e.wheel_lift_time < w.wheel_lift_time)) {
      w.wheel_lift = true;
      w.wheel_lift_time = e.wheel_lift_time;
    }
  }
  return w;
}

namespace {

template <class Sys>
VehicleAttractorResult run_vehicle_attractor_of(const VehicleModel& vm, const typename Sys::state_type& x_start,
                                                const AttractorOptions& o) {
  Sys sys(vm);
  VehicleAttractorObserver<typename Sys::layout> observer(vm, o);
  typename Sys::state_type x = x_start;
  const integrate::Statistics st = integrate::integrate_with(o.flow, sys, x, 0.0, observer.t_end(),
                                                             [&](const auto& step) { return observer.on_step(step); });
  return observer.finish(x_start, x, st);
}

template <class Sys>
VehicleAttractorResult run_from_lateral(const VehicleModel& vm, const State& x0, const AttractorOptions& o) {
  return run_vehicle_attractor_of<Sys>(vm, every_wheelset_at<typename Sys::layout>(x0), o);
}

}  // namespace

VehicleAttractorResult run_vehicle_attractor(const VehicleModel& vm, const State& x0, const AttractorOptions& o) {
  const bool car = vm.vehicle == Vehicle::car;
  if (vm.wheelset[0].p.vertical.model == VerticalModel::Track)  // docs/model.md §29.16
    return car ? run_from_lateral<CarTrackSystem>(vm, x0, o) : run_from_lateral<BogieTrackSystem>(vm, x0, o);
  return car ? run_from_lateral<CarSystem>(vm, x0, o) : run_from_lateral<BogieSystem>(vm, x0, o);
}

VehicleAttractorResult run_vehicle_attractor_from(const VehicleModel& vm, const Eigen::VectorXd& x_start,
                                                  const AttractorOptions& o) {
  const int n = vm.vehicle == Vehicle::car ? VehicleLayout<4>::size : VehicleLayout<2>::size;
  if (x_start.size() != n) throw std::invalid_argument("run_vehicle_attractor_from: the state has the wrong size");
  if (vm.vehicle == Vehicle::car) return run_vehicle_attractor_of<CarSystem>(vm, CarSystem::state_type(x_start), o);
  return run_vehicle_attractor_of<BogieSystem>(vm, BogieSystem::state_type(x_start), o);
}

}  // namespace wheelset
