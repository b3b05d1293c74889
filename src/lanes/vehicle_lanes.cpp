// The bogie's and the car's attractor runs in the SIMD lanes (lanes/vehicle_attractor_lanes.hpp,
// docs/model.md §29.9): each run the scalar path's resumable AdaptiveRun on VehicleSystem<N>
// with the scalar path's observer (analysis/vehicle_attractor_observer.hpp), whose trial
// steps lanes/vehicle_lane_step.hpp computes for up to max_lanes runs at once.
#include "wheelset/lanes/vehicle_attractor_lanes.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "wheelset/analysis/vehicle_attractor_observer.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/lanes/attractor_lanes.hpp"
#include "wheelset/lanes/vehicle_lane_step.hpp"

#include "lane_loop.hpp"

namespace wheelset::lanes {

template <int N>
void set_lane_model(VehicleLaneConstants<N>& c, int lane, const VehicleModel& vm) {
  for (int i = 0; i < N; ++i) set_lane_model(c.wheelset[i], lane, vm.wheelset[std::size_t(i)]);
  c.a_b[lane] = vm.bogie.a_b;
  c.h_p[lane] = vm.bogie.h_p;
  c.h_fs[lane] = vm.bogie.h_fs;
  c.k_spsi[lane] = vm.bogie.k_spsi;
  c.c_spsi[lane] = vm.bogie.c_spsi;
  c.h_cs[lane] = vm.car.h_cs;
  c.l_c[lane] = vm.car.l_c;
  c.inv_m_f[lane] = vm.inv_m_f;
  c.inv_I_fz[lane] = vm.inv_I_fz;
  c.inv_I_fx[lane] = vm.inv_I_fx;
  c.inv_m_c[lane] = vm.inv_m_c;
  c.inv_I_cz[lane] = vm.inv_I_cz;
  c.inv_I_cx[lane] = vm.inv_I_cx;
  c.primary_roll_stiffness[lane] = vm.primary_roll_stiffness;
  c.primary_roll_damping[lane] = vm.primary_roll_damping;
  c.two_k_sy[lane] = vm.two_k_sy;
  c.two_c_sy[lane] = vm.two_c_sy;
  c.secondary_roll_stiffness[lane] = vm.secondary_roll_stiffness;
  c.secondary_roll_damping[lane] = vm.secondary_roll_damping;
}

template <int N>
void set_vehicle_lane_step(VehicleLaneBatch<N>& b, int lane, const typename VehicleSystem<N>::state_type& x0,
                           const typename VehicleSystem<N>::state_type& k1, double t0, double h,
                           const VehicleSystem<N>& sys) {
  b.t0[lane] = t0;
  b.h[lane] = h;
  for (int r = 0; r < VehicleLaneBatch<N>::n; ++r) {
    b.x0[r][lane] = x0[r];
    b.k[1][r][lane] = k1[r];
  }
  for (int i = 0; i < N; ++i) {
    const FlangeBranch branch = sys.branch(i);
    const double delta = sys.model().wheelset[std::size_t(i)].p.delta;
    b.flange_on[i][lane] = branch == FlangeBranch::Free ? 0.0 : 1.0;
    b.flange_offset[i][lane] = branch == FlangeBranch::Left ? delta : (branch == FlangeBranch::Right ? -delta : 0.0);
    // wheelset i's rails at the stage times, at its own distance along the track (§29.12)
    set_rigid_lane_rails(b.rail_y[i], b.rail_dN[i], b.rail_on[i], lane, sys.model().wheelset[std::size_t(i)], t0, h);
  }
}

template void set_lane_model<2>(VehicleLaneConstants<2>&, int, const VehicleModel&);
template void set_lane_model<4>(VehicleLaneConstants<4>&, int, const VehicleModel&);
template void set_vehicle_lane_step<2>(VehicleLaneBatch<2>&, int, const VehicleSystem<2>::state_type&,
                                       const VehicleSystem<2>::state_type&, double, double, const VehicleSystem<2>&);
template void set_vehicle_lane_step<4>(VehicleLaneBatch<4>&, int, const VehicleSystem<4>::state_type&,
                                       const VehicleSystem<4>::state_type&, double, double, const VehicleSystem<4>&);

bool vehicle_lanes_apply(const VehicleModel& vm, const AttractorOptions& o) {
  if (vm.vehicle != Vehicle::bogie && vm.vehicle != Vehicle::car) return false;
  // every wheelset on a table (Vermeulen-Johnson's, lanes_apply) or every one on the cone, on
  // the ideal or an irregular track (docs/model.md §29.17)
  const bool table = vm.wheelset.front().p.contact_table != nullptr;
  return std::all_of(vm.wheelset.begin(), vm.wheelset.end(), [&o, table](const Model& m) {
    return lanes_apply(m, o) && (m.p.contact_table != nullptr) == table &&
           m.p.vertical.model == VerticalModel::Rigid;
  });
}

namespace detail {

template <int N>
struct LaneConstantsOf<VehicleSystem<N>> {
  using type = VehicleLaneConstants<N>;
};

template <int N>
struct BatchOf<VehicleSystem<N>> {
  VehicleLaneBatch<N> b{};
  typename VehicleSystem<N>::state_type err;
  void tolerances(const integrate::AdaptiveOptions&) {}  // the norm is the scalar path's
  void on_table(bool t) { b.table = t; }
  template <class L>
  void set(int i, L& l) {
    set_vehicle_lane_step(b, i, l.x, l.dp.derivative_begin(), l.run.t(), l.run.h(), l.sys);
  }
  void run(const VehicleLaneConstants<N>& c) { try_vehicle_steps(c, b); }
  // the scalar path's norm on the lane's columns, as the track model's batch (lane_loop.hpp)
  template <class L>
  double error_mean_square(int i, L& l) {
    return scalar_error_mean_square(b, i, l, err);
  }
};

}  // namespace detail

namespace {

// One run in a lane: run_vehicle_attractor's integration as a resumable AdaptiveRun.
template <class Sys>
struct VehicleLane : detail::LaneIntegration<Sys> {
  using Vec = typename Sys::state_type;
  VehicleLane(const VehicleAttractorJob& j, const AttractorOptions& o, std::size_t job_index)
      : detail::LaneIntegration<Sys>(*j.model, every_wheelset_at<typename Sys::layout>(j.x0),
                                     integrate::adaptive_options(o.flow)),
        job(job_index), x0(this->x), observer(*j.model, o) {
    if (j.model->wheelset.size() != std::size_t(Sys::layout::n_wheelsets))
      throw std::logic_error("lanes: bogies and cars in one queue");
    this->run.start(0.0, observer.t_end());
  }
  VehicleAttractorResult result() { return observer.finish(x0, this->x, this->run.statistics()); }
  std::size_t job;
  Vec x0;
  VehicleAttractorObserver<typename Sys::layout> observer;
};

}  // namespace

std::vector<VehicleAttractorResult> run_vehicle_attractors_in_lanes(const std::vector<VehicleAttractorJob>& jobs,
                                                                    const AttractorOptions& o, int slots) {
  std::vector<VehicleAttractorResult> out(jobs.size());
  detail::JobListQueue<VehicleAttractorJob, VehicleAttractorResult> queue(jobs, out);
  run_vehicle_attractor_queue_in_lanes(queue, o, slots);
  return out;
}

void run_vehicle_attractor_queue_in_lanes(VehicleAttractorRunQueue& queue, const AttractorOptions& o, int slots) {
  slots = std::clamp(slots, 1, max_lanes);
  std::optional<VehicleAttractorJob> first = queue.next();
  if (!first) return;
  const integrate::AdaptiveOptions adaptive = integrate::adaptive_options(o.flow);
  if (first->model->vehicle == Vehicle::car)
    detail::run_queue_on<VehicleLane<CarSystem>>(queue, *first, o, adaptive, slots);
  else
    detail::run_queue_on<VehicleLane<BogieSystem>>(queue, *first, o, adaptive, slots);
}

}  // namespace wheelset::lanes
