#pragma once
// The track variant of the vertical model (docs/model.md §17): wheelset bounce z and roll
// phi on two Hertz contacts, each over a lumped track (rail on a pad, sleeper on the
// ballast, ballast on the subgrade), and the paper's lateral model on the dynamic loads.
// A system type of its own, with a larger fixed-size state, so that the rigid model's
// right-hand side (equations_of_motion.hpp) pays nothing for it; the analyses choose one
// of the two once, at the top. Inline, fixed-size and allocation-free: the hot path.

#include <array>
#include <cmath>
#include <string_view>

#include <Eigen/Core>

#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/track/constants.hpp"
#include "wheelset/model/track/parameters.hpp"

namespace wheelset {

// The vertical coordinates q (deviations from the static equilibrium, positive
// downward): z [m], phi [rad], then rail, sleeper and ballast displacement [m] under the
// left and under the right wheel.
inline constexpr int vertical_dofs = 8;
enum VerticalIndex : int { VZ = 0, VPHI = 1, VZR_L = 2, VZS_L = 3, VZB_L = 4, VZR_R = 5, VZS_R = 6, VZB_R = 7 };
inline constexpr std::array<std::string_view, vertical_dofs> vertical_names = {
    "z", "phi", "z_r_L", "z_s_L", "z_b_L", "z_r_R", "z_s_R", "z_b_R"};
// index of the rail displacement under wheel j
inline constexpr int rail_index[2] = {VZR_L, VZR_R};

// The vertical state [q, qdot] (16) and the full state of the track model: the lateral
// State of docs/model.md §1 first, then q, then qdot (22).
using VerticalState = Eigen::Matrix<double, 2 * vertical_dofs, 1>;
inline constexpr int track_state_size = state_size + 2 * vertical_dofs;
using TrackState = Eigen::Matrix<double, track_state_size, 1>;
inline constexpr int vertical_position_offset = state_size;                   // index of z
inline constexpr int vertical_velocity_offset = state_size + vertical_dofs;  // index of zdot

// The functions below are templates over the number type Real and the constants C
// (TrackConstants, or the SIMD lanes' one-run-per-lane copy under the same names,
// src/lanes/lane_step.cpp), written with model/number.hpp's operations, so that the lanes run
// the track model by instantiation with the scalar path's bits (docs/architecture.md,
// "Physics for the scalar path and the lanes"). Mask: bool, or the lanes' per-lane bool.

// Hertz compression of contact j, delta0 + z + s_j b0 phi - z_r,j [m] (> 0: in contact).
template <class C, class Real>
inline Real hertz_compression(const C& c, const Real* q, int j) noexcept {
  return c.delta0 + q[VZ] + wheel_sign[j] * c.b0 * q[VPHI] - q[rail_index[j]];
}

// Hertz load C_H pen^(3/2) [N] on the branch `in_contact`, 0 on the lifted one. On the
// contact branch it is continued as C_H pen |pen|^(1/2) below pen = 0: smooth (C1), so
// that a step locked to the branch sees one smooth right-hand side up to the located
// contact-loss event (integrate/event_location.hpp). The lanes compute both branches and
// keep each lane's own (each lane is locked to its branch, as the scalar run is).
template <class C, class Real, class Mask>
inline Real hertz_load(const C& c, Real pen, Mask in_contact) noexcept {
  using std::abs, std::sqrt;
  return choose(in_contact, [&] { return Real(c.v.C_H * pen * sqrt(abs(pen))); }, [] { return Real(0.0); });
}

// Vertical accelerations qdd [8] of docs/model.md §17 at positions q and velocities qd
// [8], with the unbalance's vertical components Fu [N] and the contact branches; the
// normal loads N [N] go out too (the lateral model uses them).
template <class C, class Real, class Mask>
inline void vertical_accelerations(const C& c, const Real* q, const Real* qd, const Real Fu[2],
                                   const Mask in_contact[2], Real N[2], Real* qdd,
                                   const Real* rail_height = nullptr) noexcept {
  const auto& v = c.v;
  Real bounce = 0.0, roll = 0.0;  // -sum of the forces [N] and moments [N m] on the wheelset
  for (int j = 0; j < 2; ++j) {
    const double s = wheel_sign[j];
    // the rail's height rail_height[j] [m] (+ up, docs/model.md §28.5) adds to the compression
    const Real pen = rail_height ? hertz_compression(c, q, j) + rail_height[j] : hertz_compression(c, q, j);
    N[j] = hertz_load(c, pen, in_contact[j]);
    const Real dN = N[j] - c.N0;
    const Real P = v.k_pz * (q[VZ] + s * c.d * q[VPHI]) + v.c_pz * (qd[VZ] + s * c.d * qd[VPHI]);
    bounce += P + dN - Fu[j];
    roll += s * (c.d * P + c.b0 * (dN - Fu[j]));
    // the track under wheel j: rail, sleeper, ballast
    const int r = rail_index[j], sl = r + 1, ba = r + 2;
    const Real pad = v.k_p * (q[r] - q[sl]) + v.c_p * (qd[r] - qd[sl]);
    const Real ballast = v.k_b * (q[sl] - q[ba]) + v.c_b * (qd[sl] - qd[ba]);
    const Real subgrade = v.k_f * q[ba] + v.c_f * qd[ba];
    qdd[r] = (dN - pad) * c.inv_m_r;
    qdd[sl] = (pad - ballast) * c.inv_m_s;
    qdd[ba] = (ballast - subgrade) * c.inv_m_b;
  }
  qdd[VZ] = -bounce * c.inv_mass;
  qdd[VPHI] = -roll * c.inv_I_x;
}

// Vertical components F_u,j = m_w e_j Omega^2 cos(vartheta_j) [N] of both unbalances,
// from sin/cos of the left mass angle (docs/model.md §5, §17).
template <class M, class Real>
inline std::array<Real, 2> vertical_unbalance(const M& m, Real s_th, Real c_th) noexcept {
  const MassAnglesOf<Real> a = mass_angles(m, s_th, c_th);
  return {unbalance_force(m.F_c[LEFT], a.sin_v[LEFT], a.cos_v[LEFT]).dN,
          unbalance_force(m.F_c[RIGHT], a.sin_v[RIGHT], a.cos_v[RIGHT]).dN};
}

// The track model's right-hand side (docs/model.md §17) at state x and time t [s] on the
// flange branch br and the contact branches `contact`, with s_th, c_th the sin and cos of
// the left mass angle, y_rail the wheelset's lateral displacement relative to each rail [m]
// and rail_height the rails' heights [m] (y and nullptr on the ideal track, docs/model.md §28.5):
// the vertical accelerations on the Hertz loads N [N], which go out too, and the lateral
// model of docs/model.md §7 on those loads (f: its forces). StateT: TrackState, or the
// lanes' vector of 22 components. Always inlined, as the rigid model's evaluate_forces_on.
// track_vertical_rhs_on is its vertical half (shared with the lanes' table kernel,
// src/lanes/table_track_lane_step-inl.hpp): the Hertz loads N and dxdt's vertical components.
template <class M, class StateT, class Real, class Mask>
[[gnu::always_inline]] inline void track_vertical_rhs_on(const M& m, const StateT& x, Real s_th, Real c_th,
                                                         const Mask contact[2], const Real* rail_height, Real N[2],
                                                         StateT& dxdt) noexcept {
  const Real* q = &x[vertical_position_offset];
  const Real* qd = &x[vertical_velocity_offset];
  const std::array<Real, 2> Fu = vertical_unbalance(m, s_th, c_th);
  vertical_accelerations(m.track, q, qd, Fu.data(), contact, N, &dxdt[vertical_velocity_offset], rail_height);
  for (int i = 0; i < vertical_dofs; ++i) dxdt[vertical_position_offset + i] = qd[i];
}
template <ContactPath path, class M, class StateT, class Real, class Branch, class Mask>
[[gnu::always_inline]] inline void track_rhs_on(const M& m, const StateT& x, Real t, Real s_th, Real c_th, Branch br,
                                                const Mask contact[2], const std::array<Real, 2>& y_rail,
                                                const Real* rail_height, ForcesOf<Real, Branch>& f, Real N[2],
                                                StateT& dxdt) noexcept {
  track_vertical_rhs_on(m, x, s_th, c_th, contact, rail_height, N, dxdt);
  // the lateral model reads and writes the first state_size components of x and dxdt
  evaluate_forces_on<path>(m, x, t, s_th, c_th, br, y_rail, f,
                           [N](int j, const UnbalanceForceOf<Real>&) noexcept { return N[j]; });
  rhs_from_forces_on<path>(m, x, f, dxdt);
}

// The lateral state of a track-model state.
inline State lateral_state(const TrackState& x) noexcept { return x.head<state_size>(); }

// The track model as a switched system for the integrators. Switching functions:
// g0 = y - delta, g1 = y + delta (flange, docs/model.md §6) and g2, g3 = the Hertz
// compressions of the left and right contact (contact loss and return, §17).
class TrackWheelsetSystem {
 public:
  using state_type = TrackState;
  static constexpr int n_switching = 4;

  explicit TrackWheelsetSystem(const Model& model)
      : m_(&model), angle_(model.Omega, model.p.sigma_L) {}

  void operator()(const TrackState& x, TrackState& dxdt, double t) const noexcept {
    Forces f;
    double N[2];
    rhs(x, dxdt, t, f, N);
  }

  // The right-hand side with the lateral forces and the normal loads N [N] it came from.
  [[gnu::always_inline]] inline void rhs(const TrackState& x, TrackState& dxdt, double t, Forces& f,
                                         double N[2]) const noexcept {
    const double* q = x.data() + vertical_position_offset;
    // one reading of the rails for the branches and the forces (docs/model.md §28.5); the ideal
    // track's y relative to both rails and no heights
    const RailReading r = m_->irregularity ? track_model_rails(*m_, t) : RailReading{};
    const std::array<double, 2> y_rail = m_->irregularity ? relative_to_rails(r, x[Y]) : std::array{x[Y], x[Y]};
    const FlangeBranch br = locked_ ? branch_ : flange_branch_relative(y_rail, m_->p.delta);
    const std::array<double, 2>& w = r.vertical;
    bool contact[2];
    for (int j = 0; j < 2; ++j)
      contact[j] = locked_ ? in_contact_[j] : hertz_compression(m_->track, q, j) + w[j] > 0.0;
    double s, c;
    angle_.sincos(t, s, c);
    const double* rail_height = m_->irregularity ? w.data() : nullptr;
    if (m_->contact.general)
      track_rhs_on<ContactPath::general>(*m_, x, t, s, c, br, contact, y_rail, rail_height, f, N, dxdt);
    else
      track_rhs_on<ContactPath::paper>(*m_, x, t, s, c, br, contact, y_rail, rail_height, f, N, dxdt);
  }

  // The contact branch of each wheel while the system is locked (true: in contact).
  bool in_contact(int j) const noexcept { return in_contact_[j]; }
  FlangeBranch branch() const noexcept { return branch_; }

  std::array<double, n_switching> switching_functions(const TrackState& x, double t) const noexcept {
    const double* q = x.data() + vertical_position_offset;
    const std::array<double, 2> g = flange_switching_functions(*m_, x[Y], t);
    const std::array<double, 2> w = rail_heights(*m_, t);
    return {g[0], g[1], hertz_compression(m_->track, q, LEFT) + w[LEFT], hertz_compression(m_->track, q, RIGHT) + w[RIGHT]};
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept {
    locked_ = true;
    branch_ = signs[0] > 0 ? FlangeBranch::Left
                           : (signs[1] < 0 ? FlangeBranch::Right : FlangeBranch::Free);
    in_contact_[LEFT] = signs[2] > 0;
    in_contact_[RIGHT] = signs[3] > 0;
  }
  void unlock() noexcept { locked_ = false; }
  bool locked() const noexcept { return locked_; }
  const Model& model() const noexcept { return *m_; }
  const TrackConstants& constants() const noexcept { return m_->track; }

 private:
  const Model* m_;
  mutable WheelAngle angle_;  // workspace: cached sin/cos of the wheel angle grid
  bool locked_ = false;
  FlangeBranch branch_ = FlangeBranch::Free;
  bool in_contact_[2] = {true, true};
};

// Derived outputs of the track model at one instant (docs/model.md §7.2, §17): the
// lateral outputs on the dynamic loads, and the vertical coordinates. The contact branch
// follows the sign of the compression (at a located event, both give N = 0).
inline Outputs evaluate_track_outputs(const Model& m, const TrackState& x, double t) noexcept {
  const TrackConstants& c = m.track;
  const State xl = lateral_state(x);
  const double* q = x.data() + vertical_position_offset;
  double N[2];
  const std::array<double, 2> w = rail_heights(m, t);  // docs/model.md §28.5
  for (int j = 0; j < 2; ++j) {
    const double pen = m.irregularity ? hertz_compression(c, q, j) + w[j] : hertz_compression(c, q, j);
    N[j] = hertz_load(c, pen, pen > 0.0);
  }
  const double v = left_mass_angle(m, t);
  Forces f;
  evaluate_forces_with(m, xl, t, std::sin(v), std::cos(v), flange_branch_at(m, xl[Y], t), f,
                       [&N](int j, const UnbalanceForce&) noexcept { return N[j]; });
  Outputs o = outputs_from_forces(m, xl, f);
  o.has_vertical = true;
  for (int i = 0; i < vertical_dofs; ++i) o.vertical[i] = q[i];
  return o;
}

// The vertical part alone, as a plain system on [q, qdot] (16): the vertical model does
// not depend on the lateral one (docs/model.md §17), so its energy balance, modes and
// forced response are checked on this, the same code the full system runs.
class VerticalSystem {
 public:
  using state_type = VerticalState;
  explicit VerticalSystem(const Model& model)
      : m_(&model), angle_(model.Omega, model.p.sigma_L) {}

  void operator()(const VerticalState& x, VerticalState& dxdt, double t) const noexcept {
    const double* q = x.data();
    const double* qd = x.data() + vertical_dofs;
    bool contact[2];
    for (int j = 0; j < 2; ++j) contact[j] = hertz_compression(m_->track, q, j) > 0.0;
    double s, c, N[2];
    angle_.sincos(t, s, c);
    const std::array<double, 2> Fu = vertical_unbalance(*m_, s, c);
    vertical_accelerations(m_->track, q, qd, Fu.data(), contact, N, dxdt.data() + vertical_dofs);
    for (int i = 0; i < vertical_dofs; ++i) dxdt[i] = qd[i];
  }
  const TrackConstants& constants() const noexcept { return m_->track; }

 private:
  const Model* m_;
  mutable WheelAngle angle_;
};

}  // namespace wheelset
