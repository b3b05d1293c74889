// The car's Dormand-Prince trial step (docs/model.md §29.3) against one wheelset's, on the
// scalar path and in the SIMD lanes, for callgrind's instruction counts (bench/vehicle-step):
// `mode` repeats COUNT trial steps of examples/cooperrider_car.toml's parameters at 80 m/s
// inside measure_trials, which callgrind's --toggle-collect counts alone.
//   bench_vehicle_step car|wheelset|car-lanes [COUNT]      (default 20000)
// car: VehicleSystem<4>'s step (42 states); wheelset: WheelsetSystem's (6); car-lanes: a batch
// of max_lanes cars in the lanes (the count divided by the lanes' width is printed).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/vehicle_lane_step.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace {

using namespace wheelset;

// The car's wheelset and suspension values of examples/cooperrider_car.toml.
Parameters cooperrider_car() {
  Parameters p;
  p.m_w = 511.0, p.I = 678.0, p.b0 = 0.75, p.d = 0.62, p.s_x = 3.646e6, p.s_y = 1.823e6, p.k_x = 0.0, p.k_y = 0.0;
  p.r0 = 0.425, p.lambda = 0.05, p.e_L = p.e_R = 0.2e-3, p.beta = 0.785398;
  p.vehicle.vehicle = Vehicle::car;
  return p;
}

template <class Sys, class Vec>
[[gnu::noinline]] double measure_trials(Sys& sys, const Vec& x0, int count) {
  integrate::DormandPrince54<Vec> dp;
  dp.init(sys, x0, 0.0);
  Vec x1, err;
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    dp.try_step(sys, x0, 1e-5 * (k % 7), 2e-4, x1, err);
    sum += x1[1];
  }
  return sum;
}

template <int N>
[[gnu::noinline]] double measure_lane_trials(const lanes::VehicleLaneConstants<N>& c, lanes::VehicleLaneBatch<N>& b,
                                             int count) {
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    for (int i = 0; i < b.lanes; ++i) b.t0[i] = 1e-5 * (k % 7);
    lanes::try_vehicle_steps(c, b);
    sum += b.x1[1][0];
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "car";
  const int count = argc > 2 ? std::atoi(argv[2]) : 20000;
  const Parameters p = cooperrider_car();
  const double v = 80.0;
  State xw;
  xw << 0.0, 2e-3, 1e-3, 0.0, 0.01, -0.02;
  if (mode == "wheelset") {
    const Model m = make_model(p, v);
    WheelsetSystem sys(m);
    sys.set_region({-1, 1});
    std::printf("wheelset: %d trial steps (%g)\n", count, measure_trials(sys, xw, count));
    return 0;
  }
  const VehicleModel vm = make_vehicle_model(p, v);
  CarSystem sys(vm);
  CarSystem::state_type x = CarSystem::state_type::Zero();
  for (int i = 0; i < 4; ++i) x.segment<6>(CarSystem::layout::wheelset_offset(i)) = xw;
  std::array<int, CarSystem::n_switching> free_branch;
  for (int k = 0; k < CarSystem::n_switching; ++k) free_branch[std::size_t(k)] = k % 2 == 0 ? -1 : 1;
  sys.set_region(free_branch);
  if (mode == "car") {
    std::printf("car: %d trial steps (%g)\n", count, measure_trials(sys, x, count));
    return 0;
  }
  if (mode != "car-lanes") {
    std::fprintf(stderr, "bench_vehicle_step: mode is car, wheelset or car-lanes\n");
    return 2;
  }
  static lanes::VehicleLaneConstants<4> c{};
  static lanes::VehicleLaneBatch<4> b{};
  b.lanes = lanes::vector_lanes();
  integrate::DormandPrince54<CarSystem::state_type> dp;
  dp.init(sys, x, 0.0);
  for (int i = 0; i < b.lanes; ++i) {
    lanes::set_lane_model(c, i, vm);
    lanes::set_vehicle_lane_step(b, i, x, dp.derivative_begin(), 0.0, 2e-4, sys);
  }
  const int batches = count / b.lanes;
  std::printf("car-lanes: %d batches of %d lanes = %d trial steps (%g)\n", batches, b.lanes, batches * b.lanes,
              measure_lane_trials(c, b, batches));
  return 0;
}
