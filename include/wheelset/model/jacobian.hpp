#pragma once
// Analytic Jacobian of the right-hand side of docs/model.md §3-7 with respect to the
// six states, at any state and time and on any flange branch, and its derivative with
// respect to the speed v. One code path serves the eigenvalues at the centred equilibrium
// (docs/model.md §10, v_cr), the variational equations of shooting and Floquet analysis,
// and the Lyapunov exponents. Inline, fixed-size, allocation-free: it runs inside the
// integrator's stages. Like the rest of model/, it knows nothing about integrators.
//
// Differentiated pieces (see docs/stability.md for the formulas):
//   creepages  xi_x,j = xdot/v - s_j b0 psidot/v + (rbar - R_j - s_j lambda y)/rbar,
//              xi_y   = ydot/v - psi                                      (docs/model.md §3)
//   creep law  F = -G pi a b g(u) (xi_x/h1, xi_y/h2), g = 1 - u/3 + u^2/27 below
//              saturation, F = -mu N q/|q| at u >= 3, zero on a lifted wheel (docs/model.md §4)
//   flange     dF_T/dy = -k0 on a contact branch, 0 on the free one          (docs/model.md §6)
//   unbalance  d(sin(psi) * (F_cx,L + F_cx,R))/dpsi = cos(psi) * (F_cx,L + F_cx,R) (docs/model.md §7)

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "wheelset/model/equations_of_motion.hpp"

namespace wheelset {

using StateMatrix = Eigen::Matrix<double, state_size, state_size>;

// A state-by-state matrix of any number type (model/number.hpp), for the generic Jacobian below.
template <class Real>
struct StateMatrixOf {
  Real a[state_size][state_size];
  Real& operator()(int r, int c) noexcept { return a[r][c]; }
  const Real& operator()(int r, int c) const noexcept { return a[r][c]; }
};

// Derivatives of the creep force (Fx, Fy) [N] and spin moment Mz [N m] of one wheel with
// respect to its creepages (xi_x, xi_y) [-], its spin creepage phi [1/m] and its normal
// load N [N]. The phi and Mz entries stay zero for the paper's contact. Generic over the
// number type (model/number.hpp), as the law itself (model/contact/creep_force.hpp).
template <class Real>
struct CreepDerivativeOf {
  Real dFx_dxix = 0.0, dFx_dxiy = 0.0, dFy_dxix = 0.0, dFy_dxiy = 0.0;  // [N]
  Real dFx_dN = 0.0, dFy_dN = 0.0;                                        // [-]
  Real dFx_dphi = 0.0, dFy_dphi = 0.0;                                    // [N m]
  Real dMz_dxix = 0.0, dMz_dxiy = 0.0, dMz_dphi = 0.0, dMz_dN = 0.0;     // [N m], [N m], [N m^2], [m]
};
using CreepDerivative = CreepDerivativeOf<double>;

// The Vermeulen-Johnson law's derivatives (docs/model.md §4). The lanes compute every case
// and blend; the scalar path computes the one that holds, with the same operations.
template <class Real>
inline CreepDerivativeOf<Real> creep_force_derivative(const CreepConstantsOf<Real>& c, Real xi_x, Real xi_y,
                                                      Real N) noexcept {
  using std::sqrt;
  CreepDerivativeOf<Real> d;
  const auto loaded = N > 0.0;
  if (no_lane(loaded)) return d;  // lifted wheel: no creep force, no derivative
  const Real qx = xi_x * c.inv_h1;
  const Real qy = xi_y * c.inv_h2;
  const Real xi_R = sqrt(qx * qx + qy * qy);
  const Real muN = c.mu * N;
  const Real u = c.Gpiab_over_mu / N * xi_R;  // as creep_force()
  const auto below = u < 3.0;
  const auto creeping = xi_R > 0.0;
  // dF/dq, with q = (xi_x/h1, xi_y/h2) [N]; below saturation F = -C g(u) q,
  // g = 1 - u/3 + u^2/27, du/dq = (C/muN) q/xi_R, and at zero creepage the limit -C times
  // the identity (the law is C1 there); saturated F = -mu N q / xi_R (xi_R > 0 since u >= 3)
  const Real C = c.Gpiab;
  const auto g = [&] { return 1.0 + u * (-1.0 / 3.0 + u * (1.0 / 27.0)); };
  const auto gp = [&] { return -1.0 / 3.0 + u * (2.0 / 27.0); };  // dg/du
  const auto w = [&] { return gp() * C / (muN * xi_R); };
  const auto k = [&] { return muN / (xi_R * xi_R * xi_R); };
  const Real axx = choose(
      below, [&] { return choose(creeping, [&] { return -C * (g() + w() * qx * qx); }, [&] { return -C; }); },
      [&] { return -k() * qy * qy; });
  const Real axy = choose(
      below, [&] { return select(creeping, -C * w() * qx * qy, 0.0); }, [&] { return k() * qx * qy; });
  const Real ayy = choose(
      below, [&] { return choose(creeping, [&] { return -C * (g() + w() * qy * qy); }, [&] { return -C; }); },
      [&] { return -k() * qx * qx; });
  // below saturation du/dN = -u/N, so dF/dN = C g'(u) u q / N
  const Real dN = C * gp() * u / N;
  d.dFx_dN = select(loaded, choose(below, [&] { return dN * qx; }, [&] { return -c.mu * qx / xi_R; }), 0.0);
  d.dFy_dN = select(loaded, choose(below, [&] { return dN * qy; }, [&] { return -c.mu * qy / xi_R; }), 0.0);
  d.dFx_dxix = select(loaded, axx * c.inv_h1, 0.0);
  d.dFx_dxiy = select(loaded, axy * c.inv_h2, 0.0);
  d.dFy_dxix = select(loaded, axy * c.inv_h1, 0.0);
  d.dFy_dxiy = select(loaded, ayy * c.inv_h2, 0.0);
  return d;
}

// Central difference step for an argument of size |v| with scale `floor` (same unit).
inline double difference_step(double v, double floor) noexcept { return std::max(1e-6 * std::abs(v), floor); }

// Derivatives of a contact model other than the paper's (docs/model.md §14): central
// differences of the law, whose closed forms differ per law (FASTSIM has none). Steps:
// 1e-6 of the argument, at least 1e-9 of a creepage, 1e-9 1/m of spin, 1e-6 N0 of load.
inline CreepDerivative general_creep_derivative(const ContactConstants& c, const WheelPatch& patch, double xi_x,
                                                double xi_y, double phi, double N) noexcept {
  CreepDerivative d;
  if (!(N > 0.0)) return d;  // lifted wheel: no creep force, no derivative
  struct Slope { double Fx, Fy, Mz; };
  auto slope = [&](double h, double dxx, double dxy, double dph, double dN) {
    const WheelCreepForce p = wheel_creep_force(c, patch, xi_x + h * dxx, xi_y + h * dxy, phi + h * dph, N + h * dN);
    const WheelCreepForce q = wheel_creep_force(c, patch, xi_x - h * dxx, xi_y - h * dxy, phi - h * dph, N - h * dN);
    const double inv = 0.5 / h;
    return Slope{(p.Fx - q.Fx) * inv, (p.Fy - q.Fy) * inv, (p.Mz - q.Mz) * inv};
  };
  const Slope sx = slope(difference_step(xi_x, 1e-9), 1, 0, 0, 0);
  const Slope sy = slope(difference_step(xi_y, 1e-9), 0, 1, 0, 0);
  const Slope sN = slope(std::min(difference_step(N, 1e-6 * c.N0), 0.5 * N), 0, 0, 0, 1);
  d.dFx_dxix = sx.Fx;
  d.dFy_dxix = sx.Fy;
  d.dFx_dxiy = sy.Fx;
  d.dFy_dxiy = sy.Fy;
  d.dFx_dN = sN.Fx;
  d.dFy_dN = sN.Fy;
  if (c.spin) {
    const Slope sp = slope(difference_step(phi, 1e-9), 0, 0, 1, 0);
    d.dFx_dphi = sp.Fx;
    d.dFy_dphi = sp.Fy;
    d.dMz_dxix = sx.Mz;
    d.dMz_dxiy = sy.Mz;
    d.dMz_dphi = sp.Mz;
    d.dMz_dN = sN.Mz;
  }
  return d;
}

// The same on the model's own patch (docs/model.md §14).
inline CreepDerivative general_creep_derivative(const ContactConstants& c, double xi_x, double xi_y, double phi,
                                                double N) noexcept {
  return general_creep_derivative(c, parameters_patch(c), xi_x, xi_y, phi, N);
}

// The creep derivative of wheel w under the model's contact; on a table with each
// contact's patch (docs/model.md §27.9), on that patch.
inline CreepDerivative wheel_creep_derivative(const Model& m, const WheelContact& w,
                                              const WheelPatch* table_patch = nullptr) noexcept {
  if (!m.contact.general) return creep_force_derivative(m.creep, w.xi_x, w.xi_y, w.N);
  if (table_patch) return general_creep_derivative(m.contact, *table_patch, w.xi_x, w.xi_y, w.phi, w.N);
  return general_creep_derivative(m.contact, w.xi_x, w.xi_y, w.phi, w.N);
}

// The flange spring's term of dydot'/dy (docs/model.md §6): -k0/m_w on a contact branch, none
// on the free one. The lanes have their own overload for their per-lane branch.
inline double with_flange_stiffness(double J_yy, double k0_over_m, FlangeBranch branch) noexcept {
  return branch != FlangeBranch::Free ? J_yy - k0_over_m : J_yy;
}

// The creep derivatives of the wheels whose forces f holds: the model's law (model/contact/)
// on the scalar path, the paper's law in the lanes (M their model, lanes_apply).
template <class M, class Real, class Branch>
[[gnu::always_inline]] inline void wheel_creep_derivatives(const M& m, const ForcesOf<Real, Branch>& f,
                                                           CreepDerivativeOf<Real> (&cd)[2]) noexcept {
  for (int j = 0; j < 2; ++j) {
    const WheelContactOf<Real>& w = f.wheel[j];
    if constexpr (std::is_same_v<M, Model>) cd[j] = wheel_creep_derivative(m, w);
    else cd[j] = creep_force_derivative(m.creep, w.xi_x, w.xi_y, w.N);
  }
}

// The Jacobian J = df/dx [1/s and mixed SI units, J(i, j) = df_i/dx_j] of the right-hand side
// of docs/model.md §3-7 on the fixed patch (not the profiles' table: profile_rhs_and_jacobian)
// from the forces f at x and the wheels' creep derivatives cd. Generic over the model M (Model,
// or the lanes' model: no spin) and the matrix (anything with J(i, j)), so that the lanes'
// variational equations are this code (lanes/variational_lanes.hpp).
template <class M, class StateT, class Real, class Branch, class Matrix>
[[gnu::always_inline]] inline void jacobian_from_forces_on(const M& m, const StateT& x, const ForcesOf<Real, Branch>& f,
                                                           const CreepDerivativeOf<Real> (&cd)[2], Matrix& J) noexcept {
  using std::cos;
  constexpr bool scalar = std::is_same_v<M, Model>;
  const auto& p = m.p;
  for (int r = 0; r < state_size; ++r)
    for (int c = 0; c < state_size; ++c) J(r, c) = 0.0;
  J(X, XDOT) = 1.0;
  J(Y, YDOT) = 1.0;
  J(PSI, PSIDOT) = 1.0;
  // sums over the wheels of the creep force gradients, as rows over the states
  std::array<Real, state_size> dFx_sum, dFx_diff, dFy_sum, dMz_sum;  // dFx_diff: d(F_x,R - F_x,L)
  for (int c = 0; c < state_size; ++c) dFx_sum[c] = dFx_diff[c] = dFy_sum[c] = dMz_sum[c] = 0.0;
  // spin creepage gradient: phi_j depends on psidot only (docs/model.md §14); the lanes have no spin
  bool spin = false;
  double dphi_dpsidot = 0.0;
  if constexpr (scalar) {
    spin = m.contact.spin;
    dphi_dpsidot = spin ? m.contact.cos_gamma * m.inv_v : 0.0;
  }
  for (int j = 0; j < 2; ++j) {
    const double s = wheel_sign[j];
    const CreepDerivativeOf<Real>& d = cd[j];
    // creepage gradients (docs/model.md §3): xi_x depends on xdot, psidot, y; xi_y on ydot, psi
    const Real dxix_dxdot = m.inv_v;
    const Real dxix_dpsidot = -s * p.b0 * m.inv_v;
    const Real dxix_dy = -s * p.lambda * m.inv_rbar;
    const Real dxiy_dydot = m.inv_v;
    const double dxiy_dpsi = -1.0;
    std::array<Real, state_size> gx, gy;
    for (int c = 0; c < state_size; ++c) gx[c] = gy[c] = 0.0;
    gx[XDOT] = d.dFx_dxix * dxix_dxdot;
    gx[PSIDOT] = d.dFx_dxix * dxix_dpsidot;
    gx[Y] = d.dFx_dxix * dxix_dy;
    gx[YDOT] = d.dFx_dxiy * dxiy_dydot;
    gx[PSI] = d.dFx_dxiy * dxiy_dpsi;
    gy[XDOT] = d.dFy_dxix * dxix_dxdot;
    gy[PSIDOT] = d.dFy_dxix * dxix_dpsidot;
    gy[Y] = d.dFy_dxix * dxix_dy;
    gy[YDOT] = d.dFy_dxiy * dxiy_dydot;
    gy[PSI] = d.dFy_dxiy * dxiy_dpsi;
    if constexpr (scalar) {
      if (spin) {
        gx[PSIDOT] += d.dFx_dphi * dphi_dpsidot;
        gy[PSIDOT] += d.dFy_dphi * dphi_dpsidot;
        std::array<double, state_size> gm{};
        gm[XDOT] = d.dMz_dxix * dxix_dxdot;
        gm[PSIDOT] = d.dMz_dxix * dxix_dpsidot + d.dMz_dphi * dphi_dpsidot;
        gm[Y] = d.dMz_dxix * dxix_dy;
        gm[YDOT] = d.dMz_dxiy * dxiy_dydot;
        gm[PSI] = d.dMz_dxiy * dxiy_dpsi;
        for (int c = 0; c < state_size; ++c) dMz_sum[c] += gm[c];
      }
    }
    for (int c = 0; c < state_size; ++c) {
      dFx_sum[c] += gx[c];
      dFx_diff[c] += (j == RIGHT ? 1.0 : -1.0) * gx[c];
      dFy_sum[c] += gy[c];
    }
  }
  const Real b0_inv_I = p.b0 * m.inv_I;
  for (int c = 0; c < state_size; ++c) {
    J(XDOT, c) = dFx_sum[c] * m.inv_m;
    J(PSIDOT, c) = b0_inv_I * dFx_diff[c];
    if (spin) J(PSIDOT, c) += m.inv_I * dMz_sum[c];
    J(YDOT, c) = dFy_sum[c] * m.inv_m;
  }
  J(XDOT, X) = J(XDOT, X) - m.two_s_x * m.inv_m;
  J(XDOT, XDOT) = J(XDOT, XDOT) - m.two_k_x * m.inv_m;
  J(PSIDOT, PSI) = J(PSIDOT, PSI) - m.yaw_stiffness * m.inv_I;
  J(PSIDOT, PSIDOT) = J(PSIDOT, PSIDOT) - m.yaw_damping * m.inv_I;
  J(YDOT, Y) = J(YDOT, Y) - m.two_s_y * m.inv_m;
  J(YDOT, YDOT) = J(YDOT, YDOT) - m.two_k_y * m.inv_m;
  J(YDOT, Y) = with_flange_stiffness(J(YDOT, Y), p.k0 * m.inv_m, f.branch);
  J(YDOT, PSI) = J(YDOT, PSI) + cos(x[PSI]) * (f.wheel[LEFT].Fcx + f.wheel[RIGHT].Fcx) * m.inv_m;
}

// Right-hand side f(x, t) [state units / s] and its Jacobian J = df/dx [1/s and mixed
// SI units, row = derivative of f_i] at state x and time t [s] on the flange branch
// `branch` (off its own region: the smooth extension of that branch, as in rhs()).
void profile_rhs_and_jacobian(const Model& m, const State& x, double t, State& dxdt, StateMatrix& J) noexcept;

inline void rhs_and_jacobian(const Model& m, const State& x, double t, FlangeBranch branch,
                             State& dxdt, StateMatrix& J) noexcept {
  if (m.p.contact_table) {
    profile_rhs_and_jacobian(m, x, t, dxdt, J);
    return;
  }
  Forces f;
  evaluate_forces(m, x, t, branch, f);
  rhs_from_forces(m, x, f, dxdt);
  CreepDerivative cd[2];
  wheel_creep_derivatives(m, f, cd);
  jacobian_from_forces_on(m, x, f, cd, J);
}

inline void rhs_jacobian(const Model& m, const State& x, double t, FlangeBranch branch,
                         StateMatrix& J) noexcept {
  State dxdt;
  rhs_and_jacobian(m, x, t, branch, dxdt, J);
}

// The Jacobian on the branch given by y (docs/model.md §6).
inline StateMatrix rhs_jacobian(const Model& m, const State& x, double t) noexcept {
  StateMatrix J;
  rhs_jacobian(m, x, t, flange_branch_at(m, x[Y], t), J);
  return J;
}

// Partial derivative of f(x, t) with respect to the speed v [state units / (s m/s)] at fixed
// state and time, for round wheels (the only wheels a scenario describes): v enters through
// 1/v in the creepages, through Omega = v/rbar in the mass angle theta = Omega t, and through
// F_c = m_w e Omega^2 in the unbalance force (docs/model.md §3, §5). On a worn wheel the radius
// term R_j(sigma_c(t)) also depends on v; that term is not included (documented limit).
//
// Generic over the model M (Model, or the lanes' model: the fixed patch, no spin) as
// jacobian_from_forces_on: at (x, t), from the sine and cosine (s_th, c_th) of the left mass
// angle, the wheels' creep derivatives cd at the forces there and, on the
// scalar path, the profiles' table contact tc (null on the fixed patch).
template <class M, class StateT, class Real, class Out>
[[gnu::always_inline]] inline void speed_derivative_from_forces_on(const M& m, const StateT& x, Real t, Real s_th,
                                                                   Real c_th, const CreepDerivativeOf<Real> (&cd)[2],
                                                                   const TableContact* tc, Out& d) noexcept {
  using std::sin, std::sqrt;
  constexpr bool scalar = std::is_same_v<M, Model>;
  bool spin = false, table = false;
  if constexpr (scalar) {
    spin = m.contact.spin;
    table = tc != nullptr;
  }
  const auto& p = m.p;
  const MassAnglesOf<Real> ma = mass_angles(m, s_th, c_th);
  const Real dtheta_dv = t * m.inv_rbar;
  Real dFx[2], dFy[2], dFcx[2], dMz[2] = {0.0, 0.0}, dFn[2] = {0.0, 0.0};
  for (int j = 0; j < 2; ++j) {
    const double s = wheel_sign[j];
    const Real dxix = -(x[XDOT] - s * p.b0 * x[PSIDOT]) * m.inv_v * m.inv_v;
    const Real dxiy = -x[YDOT] * m.inv_v * m.inv_v;
    const Real dFc = 2.0 * m.F_c[j] * m.inv_v;  // F_c ~ v^2
    const Real dQ = dFc * ma.cos_v[j] - m.F_c[j] * ma.sin_v[j] * dtheta_dv;
    Real dN = dQ, dFx_phi = 0.0, dFy_phi = 0.0;
    if constexpr (scalar) {
      // on the profiles' table (docs/model.md §27.3) the normal load is Q sec(gamma) and the
      // lateral normal force -s Q tan(gamma): both follow dQ/dv
      const double tan_g = table ? tc->tan_gamma[j] : 0.0;
      if (table) dN = dQ * std::sqrt(1.0 + tan_g * tan_g);
      dFn[j] = -s * dQ * tan_g;
      if (spin) {
        // spin creepage: d(psidot cos(gamma)/v)/dv (docs/model.md §14)
        const double dphi = table ? -x[PSIDOT] / std::sqrt(1.0 + tan_g * tan_g) * m.inv_v * m.inv_v
                                  : -x[PSIDOT] * m.contact.cos_gamma * m.inv_v * m.inv_v;
        dMz[j] = cd[j].dMz_dxix * dxix + cd[j].dMz_dxiy * dxiy + cd[j].dMz_dphi * dphi + cd[j].dMz_dN * dN;
        dFx_phi = cd[j].dFx_dphi * dphi;
        dFy_phi = cd[j].dFy_dphi * dphi;
      }
    }
    dFcx[j] = -dFc * ma.sin_v[j] - m.F_c[j] * ma.cos_v[j] * dtheta_dv;
    const Real fx = cd[j].dFx_dxix * dxix + cd[j].dFx_dxiy * dxiy + cd[j].dFx_dN * dN;
    const Real fy = cd[j].dFy_dxix * dxix + cd[j].dFy_dxiy * dxiy + cd[j].dFy_dN * dN;
    dFx[j] = spin ? fx + dFx_phi : fx;
    dFy[j] = spin ? fy + dFy_phi : fy;
  }
  for (int r = 0; r < state_size; ++r) d[r] = 0.0;
  d[XDOT] = (dFx[LEFT] + dFx[RIGHT] + dFcx[LEFT] + dFcx[RIGHT]) * m.inv_m;
  d[PSIDOT] = p.b0 * (dFx[RIGHT] - dFx[LEFT] + dFcx[RIGHT] - dFcx[LEFT]) * m.inv_I;
  if (spin) d[PSIDOT] += (dMz[LEFT] + dMz[RIGHT]) * m.inv_I;
  d[YDOT] = (dFy[LEFT] + dFy[RIGHT] + sin(x[PSI]) * (dFcx[LEFT] + dFcx[RIGHT])) * m.inv_m;
  if (table) d[YDOT] += (dFn[LEFT] + dFn[RIGHT]) * m.inv_m;
}

inline State rhs_speed_derivative(const Model& m, const State& x, double t,
                                  FlangeBranch branch) noexcept {
  // the table does not depend on v (each wheel looked up relative to its rail, §28.5, as the
  // right-hand side does)
  TableContact tc{};
  if (m.p.contact_table) {
    const std::array<double, 2> y_rail = lateral_relative_to_rails(m, x[Y], t);
    tc = m.p.contact_table->at(y_rail[LEFT], y_rail[RIGHT]);
  }
  const double vartheta = left_mass_angle(m, t);
  const double s_th = std::sin(vartheta), c_th = std::cos(vartheta);
  Forces f;
  evaluate_forces(m, x, t, s_th, c_th, branch, f);
  CreepDerivative cd[2];
  for (int j = 0; j < 2; ++j) {
    const double sec_g = std::sqrt(1.0 + tc.tan_gamma[j] * tc.tan_gamma[j]);
    const WheelPatch patch = tc.has_patch ? table_wheel_patch(m, tc, j, sec_g) : WheelPatch{};
    cd[j] = wheel_creep_derivative(m, f.wheel[j], tc.has_patch ? &patch : nullptr);
  }
  State d;
  speed_derivative_from_forces_on(m, x, t, s_th, c_th, cd, m.p.contact_table ? &tc : nullptr, d);
  return d;
}

}  // namespace wheelset
