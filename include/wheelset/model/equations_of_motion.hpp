#pragma once
// Forces and equations of motion of the eccentric wheelset (docs/model.md §3-7).
// Everything here is inline, fixed-size and allocation-free: it is the hot path.
// This header knows nothing about integrators; WheelsetSystem is a plain callable
// rhs(x, dxdt, t) plus the switching functions of the flange law.
//
// The paper's right-hand side (evaluate_forces_on, accelerations_on, rhs_from_forces_on) is
// generic over the number type Real (model/number.hpp) and the model's constants M: with
// double and Model it is the scalar path, with the SIMD lanes' types (one run per lane) the
// lanes' (lanes/lane_step.cpp), so both are one text (docs/architecture.md, "Physics for
// the scalar path and the lanes").

#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/contact/flange_force.hpp"
#include "wheelset/model/irregularity/rail_hook.hpp"
#include "wheelset/model/lift_times.hpp"
#include "wheelset/model/number.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/unbalance.hpp"
#include "wheelset/model/wheel_angle.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

// Contact quantities of one wheel at one instant.
template <class Real>
struct WheelContactOf {
  Real r = 0.0;     // rolling radius at the contact point [m]
  Real xi_x = 0.0;  // longitudinal creepage [-]
  Real xi_y = 0.0;  // lateral creepage [-]
  Real phi = 0.0;   // spin creepage (0 unless the contact model has spin) [1/m]
  Real N = 0.0;     // normal load [N] (<= 0: lifted)
  Real Fx = 0.0;    // longitudinal creep force [N]
  Real Fy = 0.0;    // lateral creep force [N]
  Real Mz = 0.0;    // spin moment about the contact normal [N m]
  Real u = 0.0;     // normalised creepage of the Vermeulen-Johnson law [-]
  Real Fcx = 0.0;   // longitudinal unbalance force [N]
  Real Fn_y = 0.0;  // lateral component of the normal force on the wheelset (profiles only, §27) [N]
};
using WheelContact = WheelContactOf<double>;

// All forces at one instant: the workspace shared by the right-hand side and the
// derived outputs, so that both use one code path. Branch: the flange branch's type
// (FlangeBranch, or the lanes' per-lane branch).
template <class Real, class Branch>
struct ForcesOf {
  WheelContactOf<Real> wheel[2];
  Real F_flange = 0.0;  // flange force F_T on the wheelset [N]
  Branch branch{};      // FlangeBranch::Free for the scalar path
};
using Forces = ForcesOf<double, FlangeBranch>;

// Wheel-fixed angle of the material point in contact, sigma_c = (-Omega t) mod 2*pi [rad].
inline double contact_angle(const Model& m, double t) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double s = -m.Omega * t;
  return s - two_pi * std::floor(s / two_pi);
}

// Sines and cosines of the mass angles vartheta_j of both wheels (docs/model.md §5),
// from those of the left one: vartheta_R = vartheta_L + beta by angle addition.
template <class Real>
struct MassAnglesOf {
  Real sin_v[2], cos_v[2];
};
using MassAngles = MassAnglesOf<double>;

template <class M, class Real>
inline MassAnglesOf<Real> mass_angles(const M& m, Real sin_vL, Real cos_vL) noexcept {
  return {{sin_vL, sin_vL * m.cos_beta + cos_vL * m.sin_beta}, {cos_vL, cos_vL * m.cos_beta - sin_vL * m.sin_beta}};
}

// Left mass angle vartheta_L = Omega t + sigma_L [rad] at time t [s].
inline double left_mass_angle(const Model& m, double t) noexcept { return m.Omega * t + m.p.sigma_L; }

// Normal load of a wheel with unbalance force ub [N] (docs/model.md §5).
template <class M, class Real>
inline Real normal_load(const M& m, const UnbalanceForceOf<Real>& ub) noexcept {
  return m.p.N0 + ub.dN;
}

// Normal loads of both wheels at time t [s]: they depend on time only [N].
inline std::array<double, 2> normal_loads(const Model& m, double t) noexcept {
  const double v = left_mass_angle(m, t);
  const MassAngles a = mass_angles(m, std::sin(v), std::cos(v));
  std::array<double, 2> N;
  for (int j = 0; j < 2; ++j) N[j] = normal_load(m, unbalance_force(m.F_c[j], a.sin_v[j], a.cos_v[j]));
  return N;
}

// Rolling radii of both wheels in the centred position at time t [s]: rbar for round wheels,
// the profiles' radii at the contact angle otherwise (docs/model.md §3), each plus s_j Delta r0
// / 2 (§1.1; + 0.0 leaves a radius bit for bit). The paper's and the table's lanes: round wheels
// (their overload); the work lanes' worn wheels: this function's radii (lanes/work_lanes.hpp).
inline std::array<double, 2> centred_radii(const Model& m, double t) noexcept {
  const double h = m.half_radius_difference;
  if (m.round_wheels) return {m.rbar + h, m.rbar - h};
  const double sigma_c = contact_angle(m, t);
  return {m.profile[LEFT].radius_at(sigma_c) + h, m.profile[RIGHT].radius_at(sigma_c) - h};
}

// What the creepages of both contact paths start from (docs/model.md §3, §4): the wheels'
// mass angles, the longitudinal creepage's common part xdot / v and yaw part b0 psidot / v
// [-], the lateral creepage ydot / v - psi [-] and the centred radii R_j(t) [m].
template <class Real>
struct CreepageBaseOf {
  MassAnglesOf<Real> ma;
  Real xi_x_common, yaw_term, xi_y;
  std::array<Real, 2> R;
};
template <class M, class StateT, class Real>
[[gnu::always_inline]] inline CreepageBaseOf<Real> creepage_base(const M& m, const StateT& x, Real t, Real s_th,
                                                                Real c_th) noexcept {
  return {mass_angles(m, s_th, c_th), x[XDOT] * m.inv_v, m.p.b0 * x[PSIDOT] * m.inv_v, x[YDOT] * m.inv_v - x[PSI],
          centred_radii(m, t)};
}

}  // namespace wheelset
// the table's generic forces (they read the types and hooks above)
#include "wheelset/model/table_forces.hpp"
namespace wheelset {

// Spin creepage of the wheel with sign s (s_L = +1, s_R = -1) at yaw rate psidot [rad/s]
// and contact angle gamma: phi = psidot cos(gamma)/v - s sin(gamma)/rbar [1/m]
// (docs/model.md §14; the cone's gamma = atan(lambda), the table's gamma_j(y), §27).
inline double spin_creepage(const Model& m, double psidot, double s, double sin_gamma, double cos_gamma) noexcept {
  return psidot * cos_gamma * m.inv_v - s * sin_gamma * m.inv_rbar;
}
inline double spin_creepage(const Model& m, double psidot, double s) noexcept {
  return spin_creepage(m, psidot, s, m.contact.sin_gamma, m.contact.cos_gamma);
}

// Creep force of wheel w (sign s) under a contact model other than the paper's
// (docs/model.md §14). Kept out of line so that the paper's path of evaluate_forces stays
// small enough to be inlined into the right-hand side, as before the contact models.
[[gnu::noinline]] inline void general_contact_forces(const Model& m, double psidot, double s, double sin_gamma,
                                                     double cos_gamma, WheelContact& w) noexcept {
  w.phi = m.contact.spin ? spin_creepage(m, psidot, s, sin_gamma, cos_gamma) : 0.0;
  const WheelCreepForce cf = wheel_creep_force(m.contact, w.xi_x, w.xi_y, w.phi, w.N);
  w.Fx = cf.Fx;
  w.Fy = cf.Fy;
  w.Mz = m.contact.spin ? cf.Mz : 0.0;
  w.u = cf.u;
}

// The patch of wheel j at its contact on the table (docs/model.md §27.9): the table's
// semi-axes at the table's point load N0 sec(gamma_j) (docs/model.md §26.5), Kalker's
// coefficients at their a/b. Only for tc.has_patch.
inline WheelPatch table_wheel_patch(const Model& m, const TableContact& tc, int j, double sec_gamma) noexcept {
  return table_patch(m.contact, tc.a[j], tc.b[j], tc.kalker[j], m.p.N0 * sec_gamma);
}

// Creep force of wheel w (sign s) on its own patch of the table (docs/model.md §27.9), every
// law through the dispatcher; out of line as general_contact_forces.
[[gnu::noinline]] inline void table_patch_contact_forces(const Model& m, double psidot, double s, double sin_gamma,
                                                         double cos_gamma, const WheelPatch& patch,
                                                         WheelContact& w) noexcept {
  w.phi = m.contact.spin ? spin_creepage(m, psidot, s, sin_gamma, cos_gamma) : 0.0;
  const WheelCreepForce cf = wheel_creep_force(m.contact, patch, w.xi_x, w.xi_y, w.phi, w.N);
  w.Fx = cf.Fx;
  w.Fy = cf.Fy;
  w.Mz = m.contact.spin ? cf.Mz : 0.0;
  w.u = cf.u;
}

// Which creep-force code a force evaluation is compiled with: the paper's closed form
// alone (docs/model.md §4), or the dispatcher over the contact models (§14). The paper's
// path then holds no branch on the contact model, no spin term and no call, as it was
// before the contact models; Model::contact.general says which path a model takes.
enum class ContactPath { paper, general };

// Evaluates every force at state x and time t [s] with the flange law on `branch`;
// s_th, c_th are sin and cos of the left mass angle vartheta_L = Omega t + sigma_L, y_rail
// the wheelset's lateral displacement relative to each rail [m] (docs/model.md §28.5: y itself
// on the ideal track; the caller reads the rails once for this and the flange branch).
// normal_load_of(j, ub) is wheel j's normal load [N] given its unbalance force ub: the
// rigid contact's N0 + dN (docs/model.md §5) or the Hertz load of the track model
// (docs/model.md §17). Always inlined, so each caller gets its own straight-line code.
template <ContactPath path, class M, class StateT, class Real, class Branch, class NormalLoadOf>
[[gnu::always_inline]] inline void evaluate_forces_on(const M& m, const StateT& x, Real t, Real s_th, Real c_th,
                                                      Branch branch, const std::array<Real, 2>& y_rail,
                                                      ForcesOf<Real, Branch>& f, NormalLoadOf&& normal_load_of) noexcept {
  const auto& p = m.p;
  const auto [ma, xi_x_common, yaw_term, xi_y, R] = creepage_base(m, x, t, s_th, c_th);
  // the geometry hook (docs/model.md §27): on the profiles' contact table (general path
  // only; the lanes' table runs take table_forces.hpp below) the radii, contact angles and
  // normal loads come from it, each wheel's at its displacement relative to its own rail (§28.5)
  [[maybe_unused]] const ContactTableLookup* table = nullptr;
  [[maybe_unused]] TableContact tc;
  if constexpr (path == ContactPath::general) {
    // Vermeulen-Johnson's law on the table: the text the lanes share (model/table_forces.hpp)
    if (table_forces_are_generic(m)) {
      evaluate_table_forces_on(m, x, t, s_th, c_th, y_rail, f, normal_load_of);
      return;
    }
    table = p.contact_table.get();
    if (table) tc = table->at(y_rail[LEFT], y_rail[RIGHT]);
  }

  for (int j = 0; j < 2; ++j) {
    WheelContactOf<Real>& w = f.wheel[j];
    const double s = wheel_sign[j];
    w.r = R[j] + s * p.lambda * y_rail[j];
    if constexpr (path == ContactPath::general)
      if (table) w.r = R[j] + tc.dr[j];
    w.xi_x = xi_x_common - s * yaw_term + (m.rbar - w.r) * m.inv_rbar;
    w.xi_y = xi_y;
    const UnbalanceForceOf<Real> ub = unbalance_force(m.F_c[j], ma.sin_v[j], ma.cos_v[j]);
    w.Fcx = ub.Fcx;
    w.N = normal_load_of(j, ub);
    if constexpr (path == ContactPath::paper) {
      // the paper's contact in its closed form (docs/model.md §4)
      const CreepForceOf<Real> cf = creep_force(m.creep, w.xi_x, w.xi_y, w.N);
      w.Fx = cf.Fx;
      w.Fy = cf.Fy;
      w.u = cf.u;
    } else if (table) {
      // vertical equilibrium of wheel j: N cos(gamma) = Q, the lateral component of the
      // normal force -s Q tan(gamma) (docs/model.md §27.3)
      const double tan_g = tc.tan_gamma[j];
      const double sec_g = std::sqrt(1.0 + tan_g * tan_g);
      const double Q = w.N;
      w.N = Q * sec_g;
      w.Fn_y = -s * Q * tan_g;
      if (tc.has_patch) {
        // each contact's own patch and coefficients (docs/model.md §27.9)
        table_patch_contact_forces(m, x[PSIDOT], s, tan_g / sec_g, 1.0 / sec_g, table_wheel_patch(m, tc, j, sec_g), w);
      } else {
        general_contact_forces(m, x[PSIDOT], s, tan_g / sec_g, 1.0 / sec_g, w);
      }
    } else {
      general_contact_forces(m, x[PSIDOT], s, m.contact.sin_gamma, m.contact.cos_gamma, w);
    }
  }
  if constexpr (path == ContactPath::general) {
    if (table) {
      // the flange is the table's: no dead band and spring (docs/model.md §27.4)
      f.branch = Branch{};
      f.F_flange = f.wheel[LEFT].Fn_y + f.wheel[RIGHT].Fn_y;
      return;
    }
  }
  f.branch = branch;
  f.F_flange = flange_force(flange_displacement(y_rail, branch), p.k0, p.delta, branch);
}

// The rigid model on an irregular track (docs/model.md §28.5) from one reading r of the rails
// at t (model/irregularity/rail_hook.hpp): the wheelset relative to each rail, and the wheels
// following the rails' heights, their loads N0 + dN plus m_w v^2 z_rail,j''.
template <ContactPath path, class StateT>
[[gnu::always_inline]] inline void evaluate_forces_on_rails(const Model& m, const StateT& x, double t, double s_th,
                                                            double c_th, FlangeBranch branch, const RailReading& r,
                                                            Forces& f) noexcept {
  const std::array<double, 2> dN = rail_curvature_loads(m, r.vertical);
  evaluate_forces_on<path>(m, x, t, s_th, c_th, branch, relative_to_rails(r, x[Y]), f,
                           [&m, dN](int j, const UnbalanceForce& ub) noexcept { return normal_load(m, ub) + dN[j]; });
}

// The ideal track's forces: the wheelset's y relative to both rails, the normal load following
// the unbalance directly (docs/model.md §5).
template <ContactPath path, class M, class StateT, class Real, class Branch>
[[gnu::always_inline]] inline void evaluate_forces_on_ideal_track(const M& m, const StateT& x, Real t, Real s_th,
                                                                  Real c_th, Branch branch,
                                                                  ForcesOf<Real, Branch>& f) noexcept {
  const std::array<Real, 2> y_rail{x[Y], x[Y]};
  evaluate_forces_on<path>(m, x, t, s_th, c_th, branch, y_rail, f,
                           [&m](int, const UnbalanceForceOf<Real>& ub) noexcept { return normal_load(m, ub); });
}

// The paper's model on the model's track.
// Always inlined: left to the compiler, it was called out of line once the function grew,
// and the forces then went through memory.
template <ContactPath path, class M, class StateT, class Real, class Branch>
[[gnu::always_inline]] inline void evaluate_forces_on(const M& m, const StateT& x, Real t, Real s_th, Real c_th,
                                                      Branch branch, ForcesOf<Real, Branch>& f) noexcept {
  if constexpr (std::is_same_v<M, Model>) {
    if (m.irregularity) {
      evaluate_forces_on_rails<path>(m, x, t, s_th, c_th, branch, rigid_model_rails(m, t), f);
      return;
    }
  } else if (m.rails.any) {  // the lanes' runs on irregular tracks: the same loads (src/lanes/lane_step.cpp)
    evaluate_forces_on<path>(m, x, t, s_th, c_th, branch, lateral_relative_to_rails(m, x[Y], t), f,
                             [&m](int j, const UnbalanceForceOf<Real>& ub) noexcept {
                               return rail_loaded(m, j, normal_load(m, ub));
                             });
    return;
  }
  evaluate_forces_on_ideal_track<path>(m, x, t, s_th, c_th, branch, f);
}

// Either contact path, chosen by the model, with a given normal load (the track model).
template <class NormalLoadOf>
inline void evaluate_forces_with(const Model& m, const State& x, double t, double s_th, double c_th,
                                 FlangeBranch branch, Forces& f, NormalLoadOf&& normal_load_of) noexcept {
  const std::array<double, 2> y_rail = lateral_relative_to_rails(m, x[Y], t);
  if (m.contact.general)
    evaluate_forces_on<ContactPath::general>(m, x, t, s_th, c_th, branch, y_rail, f, normal_load_of);
  else
    evaluate_forces_on<ContactPath::paper>(m, x, t, s_th, c_th, branch, y_rail, f, normal_load_of);
}

inline void evaluate_forces(const Model& m, const State& x, double t, double s_th, double c_th,
                            FlangeBranch branch, Forces& f) noexcept {
  if (m.contact.general) evaluate_forces_on<ContactPath::general>(m, x, t, s_th, c_th, branch, f);
  else evaluate_forces_on<ContactPath::paper>(m, x, t, s_th, c_th, branch, f);
}

inline void evaluate_forces(const Model& m, const State& x, double t, FlangeBranch branch,
                            Forces& f) noexcept {
  const double v = left_mass_angle(m, t);
  evaluate_forces(m, x, t, std::sin(v), std::cos(v), branch, f);
}

// Accelerations from the forces (docs/model.md §7): returns {xddot, yddot, psiddot}.
template <class Real>
struct AccelerationsOf {
  Real xddot, yddot, psiddot;  // [m/s^2], [m/s^2], [rad/s^2]
};
using Accelerations = AccelerationsOf<double>;

// sin(psi) for the yaw angle: yaw stays far below 0.01 rad in practice, where the
// 5th-order Taylor polynomial is exact to round-off (next term psi^7/5040 < 2e-18).
template <class Real>
[[gnu::always_inline]] inline Real sin_yaw(Real psi) noexcept {
  using std::abs, std::sin;
  const Real p2 = psi * psi;
  return select_else_rare(abs(psi) < 0.01, psi * (1.0 + p2 * (-1.0 / 6.0 + p2 * (1.0 / 120.0))),
                          [&] { return sin(psi); });
}

// Always inlined, as evaluate_forces_on: called out of line, the forces and the slopes
// would go through memory on every stage.
template <ContactPath path, class M, class StateT, class Real, class Branch>
[[gnu::always_inline]] inline AccelerationsOf<Real> accelerations_on(const M& m, const StateT& x, const ForcesOf<Real, Branch>& f) noexcept {
  const WheelContactOf<Real>& L = f.wheel[LEFT];
  const WheelContactOf<Real>& R = f.wheel[RIGHT];
  // left/right pairs are summed first so that mirroring the state mirrors the result
  // bit for bit (floating-point addition is commutative but not associative); the creep
  // forces, the last to be known in a right-hand side, are added last, so that the stages
  // wait for one add after them instead of three
  const Real Fcx_sum = L.Fcx + R.Fcx;
  AccelerationsOf<Real> a;
  a.xddot = ((-m.two_s_x * x[X] - m.two_k_x * x[XDOT] + Fcx_sum) + (L.Fx + R.Fx)) * m.inv_m;
  Real yaw_moment = (-m.yaw_stiffness * x[PSI] - m.yaw_damping * x[PSIDOT] + m.p.b0 * (R.Fcx - L.Fcx)) +
                      m.p.b0 * (R.Fx - L.Fx);  // [N m]
  // the spin moments enter only with spin (docs/model.md §14): otherwise the sum of §7
  if constexpr (path == ContactPath::general)
    if (m.contact.spin) yaw_moment += L.Mz + R.Mz;
  a.psiddot = yaw_moment * m.inv_I;
  a.yddot = ((-m.two_s_y * x[Y] - m.two_k_y * x[YDOT] + f.F_flange + sin_yaw(x[PSI]) * Fcx_sum) + (L.Fy + R.Fy)) *
            m.inv_m;
  return a;
}

inline Accelerations accelerations(const Model& m, const State& x, const Forces& f) noexcept {
  return m.contact.general ? accelerations_on<ContactPath::general>(m, x, f) : accelerations_on<ContactPath::paper>(m, x, f);
}

// Right-hand side dx/dt = f(x, t) from evaluated forces.
template <ContactPath path, class M, class StateT, class Real, class Branch>
[[gnu::always_inline]] inline void rhs_from_forces_on(const M& m, const StateT& x, const ForcesOf<Real, Branch>& f, StateT& dxdt) noexcept {
  const AccelerationsOf<Real> a = accelerations_on<path>(m, x, f);
  dxdt[X] = x[XDOT];
  dxdt[Y] = x[YDOT];
  dxdt[PSI] = x[PSIDOT];
  dxdt[XDOT] = a.xddot;
  dxdt[YDOT] = a.yddot;
  dxdt[PSIDOT] = a.psiddot;
}

inline void rhs_from_forces(const Model& m, const State& x, const Forces& f, State& dxdt) noexcept {
  if (m.contact.general) rhs_from_forces_on<ContactPath::general>(m, x, f, dxdt);
  else rhs_from_forces_on<ContactPath::paper>(m, x, f, dxdt);
}

// Right-hand side dx/dt = f(x, t) on a given flange branch.
inline void rhs(const Model& m, const State& x, double t, FlangeBranch branch, State& dxdt) noexcept {
  Forces f;
  evaluate_forces(m, x, t, branch, f);
  rhs_from_forces(m, x, f, dxdt);
}

// The creep forces' work rate on the creepages, Fx xi_x + Fy xi_y [N] (docs/model.md §8),
// for the scalar path and the lanes; frictional_power adds the spin moment's term.
template <class Real>
[[gnu::always_inline]] inline Real creep_work_rate(const WheelContactOf<Real>& w) noexcept {
  return w.Fx * w.xi_x + w.Fy * w.xi_y;
}

// Frictional power of one wheel, P_j = -v (F_x,j xi_x,j + F_y,j xi_y,j + M_z,j phi_j) >= 0
// [W] (docs/model.md §8, the spin term §14).
inline double frictional_power(const Model& m, const WheelContact& w) noexcept {
  double work_rate = creep_work_rate(w);  // [N]
  if (m.contact.spin) work_rate += w.Mz * w.phi;
  return -m.v * work_rate;
}

// Derived outputs of docs/model.md §7 and §8 at one instant (SI units).
struct Outputs {
  double N[2], Fx[2], Fy[2];  // normal loads, creep forces [N]
  double xi_x[2], xi_y[2];    // creepages [-]
  double F_flange;            // flange force [N]
  double Y[2];                // guiding force per wheel [N]
  double YQ[2];               // derailment quotient Y/Q (0 while the wheel is lifted) [-]
  double SumY;                // track-shifting force Y_L + Y_R [N]
  double P[2];                // frictional power per wheel [W]
  double yddot;               // lateral acceleration [m/s^2]
  bool lifted[2];             // N <= 0
  double dQ[2];               // wheel load change (N - N0) / N0 [-] (-1: lifted)
  // the track model's vertical coordinates (docs/model.md §17): z [m], phi [rad], rail,
  // sleeper, ballast under the left then the right wheel [m]; only with has_vertical
  bool has_vertical = false;
  double vertical[8] = {};
};

// The outputs from forces evaluated at state x (f.branch is the flange branch).
inline Outputs outputs_from_forces(const Model& m, const State& x, const Forces& f) noexcept {
  const FlangeBranch branch = f.branch;
  const Accelerations a = accelerations(m, x, f);
  Outputs o;
  for (int j = 0; j < 2; ++j) {
    const WheelContact& w = f.wheel[j];
    o.N[j] = w.N;
    o.Fx[j] = w.Fx;
    o.Fy[j] = w.Fy;
    o.xi_x[j] = w.xi_x;
    o.xi_y[j] = w.xi_y;
    o.Y[j] = w.Fy;
    if (m.p.contact_table) o.Y[j] += w.Fn_y;  // the normal force's lateral part (docs/model.md §27.5)
    o.P[j] = frictional_power(m, w);
    o.lifted[j] = !(w.N > 0.0);
  }
  o.F_flange = f.F_flange;
  // the flange force acts through the flanging wheel (L for y > delta, R for y < -delta)
  if (branch == FlangeBranch::Left) o.Y[LEFT] += f.F_flange;
  if (branch == FlangeBranch::Right) o.Y[RIGHT] += f.F_flange;
  for (int j = 0; j < 2; ++j) o.YQ[j] = o.lifted[j] ? 0.0 : o.Y[j] / o.N[j];
  for (int j = 0; j < 2; ++j) o.dQ[j] = (o.N[j] - m.p.N0) / m.p.N0;
  o.SumY = o.Y[LEFT] + o.Y[RIGHT];
  o.yddot = a.yddot;
  return o;
}

// The outputs at state x and time t [s] on the flange branch `branch`, given the sine s_th
// and cosine c_th of the left mass angle (WheelAngle's, for a caller that evaluates them at
// every step and would otherwise call the library).
inline Outputs evaluate_outputs(const Model& m, const State& x, double t, double s_th, double c_th,
                                FlangeBranch branch) noexcept {
  Forces f;
  evaluate_forces(m, x, t, s_th, c_th, branch, f);
  return outputs_from_forces(m, x, f);
}

// On an irregular track one reading of the rails gives the flange branch and the forces.
inline Outputs evaluate_outputs(const Model& m, const State& x, double t, double s_th, double c_th) noexcept {
  if (!m.irregularity) return evaluate_outputs(m, x, t, s_th, c_th, flange_branch(x[Y], m.p.delta));
  const RailReading r = rigid_model_rails(m, t);
  const FlangeBranch branch = flange_branch_relative(relative_to_rails(r, x[Y]), m.p.delta);
  Forces f;
  if (m.contact.general) evaluate_forces_on_rails<ContactPath::general>(m, x, t, s_th, c_th, branch, r, f);
  else evaluate_forces_on_rails<ContactPath::paper>(m, x, t, s_th, c_th, branch, r, f);
  return outputs_from_forces(m, x, f);
}

inline Outputs evaluate_outputs(const Model& m, const State& x, double t, FlangeBranch branch) noexcept {
  const double v = left_mass_angle(m, t);
  return evaluate_outputs(m, x, t, std::sin(v), std::cos(v), branch);
}

inline Outputs evaluate_outputs(const Model& m, const State& x, double t) noexcept {
  const double v = left_mass_angle(m, t);
  return evaluate_outputs(m, x, t, std::sin(v), std::cos(v));
}

// The wheelset as a dynamical system for the integrators.
// Plain use: sys(x, dxdt, t), with the flange branch chosen from y (docs/model.md §6).
// Switched use (an event-locating integrator): the two switching functions
// g0 = y - delta and g1 = y + delta define the flange regions; set_region() locks the
// branch to the region given by their signs, so that within a step the right-hand side
// is the smooth extension of one branch.
// Time breakpoints: the lift-off and landing times of the wheels (docs/model.md §25), where
// the rigid contact's normal load, a function of t alone, has its kink at N = 0.
class WheelsetSystem {
 public:
  using state_type = State;
  static constexpr int n_switching = 2;

  explicit WheelsetSystem(const Model& model) noexcept
      : m_(&model),
        table_ideal_(table_forces_are_generic(model) && !model.irregularity),
        angle_(model.Omega, model.p.sigma_L),
        lift_(model) {}

  // Always inlined, like the force evaluation below it: a stepper's stages then keep the
  // state and the slopes in registers (DormandPrince54::try_step).
  [[gnu::always_inline]] inline void operator()(const State& x, State& dxdt, double t) const noexcept {
    if (m_->contact.general) [[unlikely]] {
      if (table_ideal_) table_rhs(x, dxdt, t);
      else general_rhs(x, dxdt, t);
      return;
    }
    Forces f;
    rhs_on<ContactPath::paper>(x, dxdt, t, f);
  }

  // The right-hand side together with the forces it came from (for systems that wrap
  // this one and integrate quantities of the forces, such as the frictional work).
  // Always inlined: the caller's Forces is then a local whose unused fields (and their
  // zero initialisation) the compiler drops, as in a plain rhs call.
  [[gnu::always_inline]] inline void rhs(const State& x, State& dxdt, double t, Forces& f) const noexcept {
    // one branch on the contact path per evaluation, none inside it
    if (m_->contact.general) rhs_on<ContactPath::general>(x, dxdt, t, f);
    else rhs_on<ContactPath::paper>(x, dxdt, t, f);
  }

  std::array<double, n_switching> switching_functions(const State& x, double t) const noexcept {
    return flange_switching_functions(*m_, x[Y], t);
  }
  // signs[i] is the side (+1 or -1) of switching function i that the motion is on.
  void set_region(const std::array<int, n_switching>& signs) noexcept {
    locked_ = true;
    branch_ = signs[0] > 0 ? FlangeBranch::Left
                           : (signs[1] < 0 ? FlangeBranch::Right : FlangeBranch::Free);
  }
  void unlock() noexcept { locked_ = false; }
  bool locked() const noexcept { return locked_; }
  // the first lift-off or landing time after t [s] (+infinity when no wheel lifts)
  double next_breakpoint(double t) const noexcept { return lift_.next_after(t); }
  FlangeBranch branch() const noexcept { return branch_; }
  const Model& model() const noexcept { return *m_; }

 private:
  template <ContactPath path>
  [[gnu::always_inline]] inline void rhs_on(const State& x, State& dxdt, double t, Forces& f) const noexcept {
    double s, c;
    angle_.sincos(t, s, c);
    // the forces inlined once per track (two copies a stage, not the generic evaluation's
    // test of the track again beside them)
    if (m_->irregularity) {
      // one reading of the rails for the flange branch and the forces (docs/model.md §28.5)
      const RailReading r = rigid_model_rails(*m_, t);
      const FlangeBranch br = locked_ ? branch_ : flange_branch_relative(relative_to_rails(r, x[Y]), m_->p.delta);
      evaluate_forces_on_rails<path>(*m_, x, t, s, c, br, r, f);
    } else {
      const FlangeBranch br = locked_ ? branch_ : flange_branch(x[Y], m_->p.delta);
      evaluate_forces_on_ideal_track<path>(*m_, x, t, s, c, br, f);
    }
    rhs_from_forces_on<path>(*m_, x, f, dxdt);
  }

  // The other contact models' right-hand side (docs/model.md §14), out of line with its own
  // Forces: inlined next to the paper's, it made the paper's path, which every default run and
  // map takes, longer in instructions.
  [[gnu::noinline]] void general_rhs(const State& x, State& dxdt, double t) const noexcept {
    Forces f;
    rhs_on<ContactPath::general>(x, dxdt, t, f);
  }

  // The table's generic forces on the ideal track (model/table_forces.hpp), taken directly:
  // evaluate_forces_on's operations for such a model (the same forces to the bit) without its
  // tests of the track, the table and the law on every evaluation (docs/model.md §27.3).
  [[gnu::noinline]] void table_rhs(const State& x, State& dxdt, double t) const noexcept {
    double s, c;
    angle_.sincos(t, s, c);
    Forces f;
    evaluate_table_forces_on(*m_, x, t, s, c, std::array<double, 2>{x[Y], x[Y]}, f,
                             [this](int, const UnbalanceForce& ub) noexcept { return normal_load(*m_, ub); });
    rhs_from_forces_on<ContactPath::general>(*m_, x, f, dxdt);
  }

  const Model* m_;
  bool table_ideal_;  // table_forces_are_generic(model) on the ideal track: table_rhs
  mutable WheelAngle angle_;  // workspace: cached sin/cos of the wheel angle grid
  LiftTimes lift_;
  bool locked_ = false;
  FlangeBranch branch_ = FlangeBranch::Free;
};

}  // namespace wheelset
