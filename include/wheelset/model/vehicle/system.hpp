#pragma once
// The bogie and the car as systems for the integrators (docs/model.md §29): a fixed-size
// state templated on the number of wheelsets (2: bogie, 4: car). Each wheelset's contact,
// creep, flange and unbalance forces are the single wheelset's (evaluate_forces and
// accelerations of equations_of_motion.hpp, on its own Model); the primary suspension then
// acts relative to the frame instead of a fixed frame, which adds the frame's motion to
// the wheelset's lateral and yaw accelerations. Inline, fixed-size and allocation-free.

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace wheelset {

// Layout of the state (docs/model.md §29.1): wheelset i's State of §1 at 6 i, then frame
// k's [y_f, psi_f, phi_f, and their rates] at 6 N + 6 k, then (car) the body's
// [y_c, psi_c, phi_c, rates].
enum BodyIndex : int { BY = 0, BPSI = 1, BPHI = 2, BYDOT = 3, BPSIDOT = 4, BPHIDOT = 5 };
inline constexpr std::array<std::string_view, 6> body_state_names = {"y", "psi", "phi", "ydot", "psidot", "phidot"};

// W: the size of one wheelset's state, state_size (the rigid vertical model) or
// track_state_size (the track model of docs/model.md §17, §29.16).
template <int N, int W = state_size>
struct VehicleLayout {
  static_assert(N == 2 || N == 4, "a bogie (2 wheelsets) or a car (4)");
  static constexpr int n_wheelsets = N;
  static constexpr int wheelset_size = W;
  static constexpr int n_frames = N / 2;
  static constexpr bool has_body = N == 4;
  static constexpr int size = W * N + 6 * n_frames + (has_body ? 6 : 0);
  static constexpr int wheelset_offset(int i) noexcept { return W * i; }
  static constexpr int frame_offset(int k) noexcept { return W * N + 6 * k; }
  static constexpr int body_offset = W * N + 6 * n_frames;
  // frame of wheelset i
  static constexpr int frame_of(int i) noexcept { return i / 2; }
};

// The forces of the suspensions at one instant (docs/model.md §29.3), for the right-hand
// side and the outputs; Real: double on the scalar path, the lanes' number type in the lanes.
template <int N, class Real = double>
struct SuspensionForcesOf {
  std::array<Real, N> y_box{};     // lateral displacement of the frame at wheelset i's axle boxes [m]
  std::array<Real, N> ydot_box{};  // its rate [m/s]
  std::array<Real, N> P{};     // primary lateral force on wheelset i (both boxes) [N]
  std::array<Real, N> Mpsi{};  // primary yaw moment on wheelset i [N m]
  std::array<Real, N / 2> S{};  // secondary lateral force on frame k (both sides) [N]
};
template <int N>
using SuspensionForces = SuspensionForcesOf<N, double>;

// The number type of a state vector's components (double, or the lanes' Lanes).
template <class Vec>
using VehicleReal = std::remove_cvref_t<decltype(std::declval<const Vec&>()[0])>;

// The three functions below are the right-hand side's, shared by the rigid and the track
// model and always inlined into it, as the code they replaced was: the hot path. They are
// written once for the scalar path and the lanes (docs/architecture.md "Physics for the
// scalar path and the lanes"): VM is VehicleModel or the lanes' vehicle constants under its
// names (src/lanes/vehicle_lane_step-inl.hpp), axle_position and pivot_position found for
// either, and only + - * on the states, each in the same order for both.
// The suspension forces of docs/model.md §29.2 at the state x of layout L (any per-wheelset
// state whose first components are §1's: the rigid and the track model share them).
template <class L, class VM, class Vec>
[[gnu::always_inline]] inline SuspensionForcesOf<L::n_wheelsets, VehicleReal<Vec>> vehicle_suspension(const VM& vm,
                                                                                                    const Vec& x) noexcept {
  using Real = VehicleReal<Vec>;
  constexpr int N = L::n_wheelsets;
  const auto& b = vm.bogie;
  SuspensionForcesOf<N, Real> s;
  for (int i = 0; i < N; ++i) {
    const auto& m = vm.wheelset[std::size_t(i)];
    const int w = L::wheelset_offset(i), f = L::frame_offset(L::frame_of(i));
    const auto a = axle_position(vm, i);
    // the wheelset relative to its axle boxes' frame point (§29.2)
    s.y_box[i] = x[f + BY] + a * x[f + BPSI] + b.h_p * x[f + BPHI];
    s.ydot_box[i] = x[f + BYDOT] + a * x[f + BPSIDOT] + b.h_p * x[f + BPHIDOT];
    s.P[i] = -m.two_s_y * (x[w + Y] - s.y_box[i]) - m.two_k_y * (x[w + YDOT] - s.ydot_box[i]);
    s.Mpsi[i] = -m.yaw_stiffness * (x[w + PSI] - x[f + BPSI]) - m.yaw_damping * (x[w + PSIDOT] - x[f + BPSIDOT]);
  }
  for (int k = 0; k < N / 2; ++k) {
    const int f = L::frame_offset(k);
    Real yc(0.0), ycd(0.0);  // the body's point at the secondary suspension (0: the body moves straight)
    if constexpr (L::has_body) {
      const int c = L::body_offset;
      const auto l = pivot_position(vm, k);
      yc = x[c + BY] + l * x[c + BPSI] + vm.car.h_cs * x[c + BPHI];
      ycd = x[c + BYDOT] + l * x[c + BPSIDOT] + vm.car.h_cs * x[c + BPHIDOT];
    }
    const Real dys = x[f + BY] - b.h_fs * x[f + BPHI] - yc;
    const Real dysd = x[f + BYDOT] - b.h_fs * x[f + BPHIDOT] - ycd;
    s.S[k] = -vm.two_k_sy * dys - vm.two_c_sy * dysd;
  }
  return s;
}

// The frame's motion seen by wheelset i through its primary suspension (docs/model.md
// §29.3): of P_i = -2 s_y (y - y_box) - 2 k_y (ydot - ydot_box) the fixed frame's part
// -2 s_y y - 2 k_y ydot is in §7's accelerations already; the frame adds 2 s_y y_box +
// 2 k_y ydot_box laterally and 2 s_x d^2 psi_f + 2 k_x d^2 psidot_f in yaw (0 for a frame at
// rest, where the wheelset's equations are §7's to the bit): the accelerations it adds to
// §7's yddot [m/s^2] and psiddot [rad/s^2].
template <class Real>
struct FrameMotionOf {
  Real yddot, psiddot;
};
using FrameMotion = FrameMotionOf<double>;
template <class L, class VM, class Vec>
[[gnu::always_inline]] inline FrameMotionOf<VehicleReal<Vec>> frame_motion(
    const VM& vm, const SuspensionForcesOf<L::n_wheelsets, VehicleReal<Vec>>& s, const Vec& x, int i) noexcept {
  using Real = VehicleReal<Vec>;
  const auto& m = vm.wheelset[std::size_t(i)];
  const int fo = L::frame_offset(L::frame_of(i));
  const Real frame_lateral = m.two_s_y * s.y_box[i] + m.two_k_y * s.ydot_box[i];
  const Real frame_yaw = m.yaw_stiffness * x[fo + BPSI] + m.yaw_damping * x[fo + BPSIDOT];
  return {frame_lateral * m.inv_m, frame_yaw * m.inv_I};
}

// Wheelset i's slopes (docs/model.md §29.3): §7's accelerations acc on a fixed frame plus
// the frame's motion seen through the primary suspension.
template <class L, class VM, class Vec, class Acc>
[[gnu::always_inline]] inline void wheelset_slopes(const VM& vm, const Vec& x,
                                                   const SuspensionForcesOf<L::n_wheelsets, VehicleReal<Vec>>& s, int i,
                                                   const Acc& acc, Vec& dxdt) noexcept {
  const FrameMotionOf<VehicleReal<Vec>> fm = frame_motion<L>(vm, s, x, i);
  const int w = L::wheelset_offset(i);
  dxdt[w + X] = x[w + XDOT];
  dxdt[w + Y] = x[w + YDOT];
  dxdt[w + PSI] = x[w + PSIDOT];
  dxdt[w + XDOT] = acc.xddot;
  dxdt[w + YDOT] = acc.yddot + fm.yddot;
  dxdt[w + PSIDOT] = acc.psiddot + fm.psiddot;
}

// The frames' and the body's slopes (docs/model.md §29.3) at the state x of layout L, from
// the suspension forces s.
template <class L, class VM, class Vec>
[[gnu::always_inline]] inline void frames_and_body_rhs(const VM& vm, const Vec& x,
                                                       const SuspensionForcesOf<L::n_wheelsets, VehicleReal<Vec>>& s,
                                                       Vec& dxdt) noexcept {
  using Real = VehicleReal<Vec>;
  constexpr int N = L::n_wheelsets;
  const auto& b = vm.bogie;
  // the frames (§29.3)
  for (int k = 0; k < N / 2; ++k) {
    const int f0 = L::frame_offset(k);
    Real Fy = s.S[k], Mz(0.0), Mx = -b.h_fs * s.S[k];
    for (int i = 2 * k; i < 2 * k + 2; ++i) {
      const auto a = axle_position(vm, i);
      Fy = Fy - s.P[i];
      Mz = Mz + (-a * s.P[i] - s.Mpsi[i]);
      Mx = Mx + -b.h_p * s.P[i];
    }
    // the primary vertical springs of both wheelsets at +-d (the wheelsets do not roll in the
    // frame's equation, also on the track model: §29.16)
    Mx = Mx - 2.0 * (vm.primary_roll_stiffness * x[f0 + BPHI] + vm.primary_roll_damping * x[f0 + BPHIDOT]);
    Real psi_c(0.0), psid_c(0.0), phi_c(0.0), phid_c(0.0);
    if constexpr (L::has_body) {
      const int c = L::body_offset;
      psi_c = x[c + BPSI], psid_c = x[c + BPSIDOT], phi_c = x[c + BPHI], phid_c = x[c + BPHIDOT];
    }
    Mz = Mz - (b.k_spsi * (x[f0 + BPSI] - psi_c) + b.c_spsi * (x[f0 + BPSIDOT] - psid_c));
    Mx = Mx - (vm.secondary_roll_stiffness * (x[f0 + BPHI] - phi_c) +
               vm.secondary_roll_damping * (x[f0 + BPHIDOT] - phid_c));
    for (int q = 0; q < 3; ++q) dxdt[f0 + q] = x[f0 + 3 + q];
    dxdt[f0 + BYDOT] = Fy * vm.inv_m_f;
    dxdt[f0 + BPSIDOT] = Mz * vm.inv_I_fz;
    dxdt[f0 + BPHIDOT] = Mx * vm.inv_I_fx;
  }
  // the car body (§29.3)
  if constexpr (L::has_body) {
    const int c = L::body_offset;
    Real Fy(0.0), Mz(0.0), Mx(0.0);
    for (int k = 0; k < N / 2; ++k) {
      const int f0 = L::frame_offset(k);
      const auto l = pivot_position(vm, k);
      Fy = Fy - s.S[k];
      Mz = Mz + (-l * s.S[k] + b.k_spsi * (x[f0 + BPSI] - x[c + BPSI]) + b.c_spsi * (x[f0 + BPSIDOT] - x[c + BPSIDOT]));
      Mx = Mx + (-vm.car.h_cs * s.S[k] + vm.secondary_roll_stiffness * (x[f0 + BPHI] - x[c + BPHI]) +
                 vm.secondary_roll_damping * (x[f0 + BPHIDOT] - x[c + BPHIDOT]));
    }
    for (int q = 0; q < 3; ++q) dxdt[c + q] = x[c + 3 + q];
    dxdt[c + BYDOT] = Fy * vm.inv_m_c;
    dxdt[c + BPSIDOT] = Mz * vm.inv_I_cz;
    dxdt[c + BPHIDOT] = Mx * vm.inv_I_cx;
  }
}

template <int N>
class VehicleSystem {
 public:
  using layout = VehicleLayout<N>;
  using state_type = Eigen::Matrix<double, layout::size, 1>;
  static constexpr int n_switching = 2 * N;

  explicit VehicleSystem(const VehicleModel& vm) noexcept : vm_(&vm) {
    for (int i = 0; i < N; ++i) {
      const Model& m = vm.wheelset[std::size_t(i)];
      angle_[i] = WheelAngle(m.Omega, m.p.sigma_L);
      lift_[i] = LiftTimes(m);
    }
  }

  static State wheelset_state(const state_type& x, int i) noexcept { return x.template segment<6>(layout::wheelset_offset(i)); }

  // The suspension forces at state x (docs/model.md §29.3).
  SuspensionForces<N> suspension(const state_type& x) const noexcept { return vehicle_suspension<layout>(*vm_, x); }

  void operator()(const state_type& x, state_type& dxdt, double t) const noexcept {
    std::array<Forces, N> f;
    rhs(x, dxdt, t, f);
  }

  // The right-hand side with each wheelset's contact forces.
  void rhs(const state_type& x, state_type& dxdt, double t, std::array<Forces, N>& f) const noexcept {
    const VehicleModel& vm = *vm_;
    const SuspensionForces<N> s = suspension(x);
    // the wheelsets: the single wheelset's accelerations on a fixed frame (§7), plus the
    // frame's motion seen through the primary suspension (§29.3)
    for (int i = 0; i < N; ++i) {
      const Model& m = vm.wheelset[std::size_t(i)];
      const State xi = wheelset_state(x, i);
      const FlangeBranch br = locked_ ? branch_[i] : flange_branch_at(m, xi[Y], t);
      double sn, cs;
      angle_[i].sincos(t, sn, cs);
      evaluate_forces(m, xi, t, sn, cs, br, f[i]);
      wheelset_slopes<layout>(vm, x, s, i, accelerations(m, xi, f[i]), dxdt);
    }
    frames_and_body_rhs<layout>(vm, x, s, dxdt);
  }

  // The flange's switching functions of every wheelset, two each (§6, §29.1).
  std::array<double, n_switching> switching_functions(const state_type& x, double t) const noexcept {
    std::array<double, n_switching> g;
    for (int i = 0; i < N; ++i) {
      const Model& m = vm_->wheelset[std::size_t(i)];
      const std::array<double, 2> gi = flange_switching_functions(m, x[layout::wheelset_offset(i) + Y], t);
      g[2 * i] = gi[0];
      g[2 * i + 1] = gi[1];
    }
    return g;
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept {
    locked_ = true;
    for (int i = 0; i < N; ++i)
      branch_[i] = signs[2 * i] > 0 ? FlangeBranch::Left : (signs[2 * i + 1] < 0 ? FlangeBranch::Right : FlangeBranch::Free);
  }
  void unlock() noexcept { locked_ = false; }
  bool locked() const noexcept { return locked_; }
  // the flange branch wheelset i is locked to (set_region)
  FlangeBranch branch(int i) const noexcept { return branch_[std::size_t(i)]; }
  // the first lift-off or landing time of any wheel after t [s]
  double next_breakpoint(double t) const noexcept {
    double tb = lift_[0].next_after(t);
    for (int i = 1; i < N; ++i) tb = std::min(tb, lift_[i].next_after(t));
    return tb;
  }
  const VehicleModel& model() const noexcept { return *vm_; }

 private:
  const VehicleModel* vm_;
  mutable std::array<WheelAngle, N> angle_;  // workspace: each wheelset's wheel angle grid
  std::array<LiftTimes, N> lift_;
  bool locked_ = false;
  std::array<FlangeBranch, N> branch_{};
};

using BogieSystem = VehicleSystem<2>;
using CarSystem = VehicleSystem<4>;

// Name of the bodies' columns (docs/model.md §29.5): "wheelset1", "frame1", "body".
inline std::string wheelset_name(int i) { return "wheelset" + std::to_string(i + 1); }
inline std::string frame_name(int k) { return "frame" + std::to_string(k + 1); }

}  // namespace wheelset
