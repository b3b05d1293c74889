#pragma once
// The bogie and the car on the track model (docs/model.md §29.16): each wheelset is the
// single wheelset's track model (model/track/system.hpp: bounce, roll and its own rail,
// sleeper and ballast under each wheel, on its own Model, so at its own place along an
// irregular track), and its lateral and yaw equations see the frame's motion through the
// primary suspension as on the rigid model (§29.3). The frames and the body are §29.3's.
// A system type of its own, so that the rigid vehicle's right-hand side pays nothing for it.

#include <array>
#include <utility>

#include <Eigen/Core>

#include "wheelset/model/track/system.hpp"
#include "wheelset/model/vehicle/system.hpp"

namespace wheelset {

template <int N>
class VehicleTrackSystem {
 public:
  using layout = VehicleLayout<N, track_state_size>;
  using state_type = Eigen::Matrix<double, layout::size, 1>;
  static constexpr int per_wheelset_switching = TrackWheelsetSystem::n_switching;
  static constexpr int n_switching = per_wheelset_switching * N;

  explicit VehicleTrackSystem(const VehicleModel& vm) : vm_(&vm), wheelset_(make_wheelsets(vm)) {}

  static TrackState wheelset_state(const state_type& x, int i) noexcept {
    return x.template segment<track_state_size>(layout::wheelset_offset(i));
  }

  SuspensionForces<N> suspension(const state_type& x) const noexcept { return vehicle_suspension<layout>(*vm_, x); }

  void operator()(const state_type& x, state_type& dxdt, double t) const noexcept {
    std::array<Forces, N> f;
    std::array<std::array<double, 2>, N> load;
    rhs(x, dxdt, t, f, load);
  }

  // The right-hand side with each wheelset's lateral forces f and Hertz loads [N].
  void rhs(const state_type& x, state_type& dxdt, double t, std::array<Forces, N>& f,
           std::array<std::array<double, 2>, N>& load) const noexcept {
    const SuspensionForces<N> s = suspension(x);
    for (int i = 0; i < N; ++i) {
      const TrackState xi = wheelset_state(x, i);
      TrackState di;
      wheelset_[std::size_t(i)].rhs(xi, di, t, f[std::size_t(i)], load[std::size_t(i)].data());
      const FrameMotion fm = frame_motion<layout>(*vm_, s, x, i);
      di[YDOT] += fm.yddot;
      di[PSIDOT] += fm.psiddot;
      dxdt.template segment<track_state_size>(layout::wheelset_offset(i)) = di;
    }
    frames_and_body_rhs<layout>(*vm_, x, s, dxdt);
  }

  // Each wheelset's four switching functions (flange, contact loss: docs/model.md §17.2).
  std::array<double, n_switching> switching_functions(const state_type& x, double t) const noexcept {
    std::array<double, n_switching> g;
    for (int i = 0; i < N; ++i) {
      const auto gi = wheelset_[std::size_t(i)].switching_functions(wheelset_state(x, i), t);
      for (int q = 0; q < per_wheelset_switching; ++q) g[std::size_t(per_wheelset_switching * i + q)] = gi[std::size_t(q)];
    }
    return g;
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept {
    for (int i = 0; i < N; ++i) {
      std::array<int, per_wheelset_switching> si;
      for (int q = 0; q < per_wheelset_switching; ++q) si[std::size_t(q)] = signs[std::size_t(per_wheelset_switching * i + q)];
      wheelset_[std::size_t(i)].set_region(si);
    }
  }
  void unlock() noexcept {
    for (TrackWheelsetSystem& w : wheelset_) w.unlock();
  }
  bool locked() const noexcept { return wheelset_[0].locked(); }
  const VehicleModel& model() const noexcept { return *vm_; }
  const TrackWheelsetSystem& wheelset(int i) const noexcept { return wheelset_[std::size_t(i)]; }

 private:
  static std::array<TrackWheelsetSystem, N> make_wheelsets(const VehicleModel& vm) {
    return [&vm]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<TrackWheelsetSystem, N>{TrackWheelsetSystem(vm.wheelset[I])...};
    }(std::make_index_sequence<N>{});
  }

  const VehicleModel* vm_;
  std::array<TrackWheelsetSystem, N> wheelset_;  // each wheelset's track model on its own Model
};

using BogieTrackSystem = VehicleTrackSystem<2>;
using CarTrackSystem = VehicleTrackSystem<4>;

// The static equilibrium of the track model for every wheelset (q = 0: deviations from it,
// docs/model.md §17.1), each wheelset at the lateral state x0, frames and body at rest.
template <int N>
typename VehicleTrackSystem<N>::state_type vehicle_track_state(const State& x0) {
  typename VehicleTrackSystem<N>::state_type x = VehicleTrackSystem<N>::state_type::Zero();
  for (int i = 0; i < N; ++i)
    x.template segment<state_size>(VehicleTrackSystem<N>::layout::wheelset_offset(i)) = x0;
  return x;
}

}  // namespace wheelset
