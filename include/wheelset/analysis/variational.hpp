#pragma once
// Variational equations of the wheelset (docs/model.md §7 and §10): the state x together
// with its sensitivity Phi = dx(t)/dx(t0) (6 x 6) and s = dx(t)/dv (6), integrated as one
// 48-component system by the same Dormand-Prince integrator as the motion itself:
//   x'   = f(x, t)
//   Phi' = J(x, t) Phi,             Phi(t0) = I
//   s'   = J(x, t) s + df/dv,       s(t0)   = 0
// J is the analytic Jacobian of model/jacobian.hpp. Across the flange kink the vector field
// is continuous, so the saltation matrix is the identity; the system delegates the switching
// functions and the branch locking to WheelsetSystem, so the integrator's event location
// keeps every stage on one smooth branch and the sensitivities accurate.

#include <array>
#include <type_traits>

#include <Eigen/Core>

#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/jacobian.hpp"

namespace wheelset {

inline constexpr int variational_size = state_size + state_size * state_size + state_size;
using VariationalState = Eigen::Matrix<double, variational_size, 1>;

// The products of the variational equations: dPhi = J Phi and ds = J s + df/dv (s' = 0
// without df_dv), Phi stored by columns after x in z and s after Phi, each sum over k in
// ascending order: the order of Eigen's fixed-size product, so that the lanes round as the
// scalar path does.
// Generic over the number type, as the Jacobian (model/jacobian.hpp).
template <class Matrix, class Z, class StateV>
[[gnu::always_inline]] inline void variational_products(const Matrix& J, const Z& z, const StateV* df_dv,
                                                        Z& dz) noexcept {
  constexpr int n = state_size, phi = n, speed = n + n * n;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) {
      auto acc = J(r, 0) * z[phi + n * c];
      for (int k = 1; k < n; ++k) acc = acc + J(r, k) * z[phi + k + n * c];
      dz[phi + r + n * c] = acc;
    }
  for (int r = 0; r < n; ++r) {
    if (df_dv == nullptr) {
      dz[speed + r] = 0.0;
      continue;
    }
    auto acc = J(r, 0) * z[speed];
    for (int k = 1; k < n; ++k) acc = acc + J(r, k) * z[speed + k];
    dz[speed + r] = acc + (*df_dv)[r];
  }
}

// The variational equations' right-hand side on the fixed patch (not the profiles' table)
// at (x, t) on the flange branch `branch`, (s_th, c_th) the sine and cosine of the left mass
// angle: the forces once, then f, J and df/dv from them (model/jacobian.hpp). Generic over
// the model M and the number type, so that the scalar path (VariationalSystem) and the
// lanes (lanes/variational_lanes.hpp) run this code.
template <class M, class StateT, class Z, class Real, class Branch>
[[gnu::always_inline]] inline void variational_rhs_on(const M& m, const StateT& x, const Z& z, Real t, Real s_th,
                                                      Real c_th, Branch branch, bool with_speed, Z& dz) noexcept {
  ForcesOf<Real, Branch> f;
  StateT dxdt;
  if constexpr (std::is_same_v<M, Model>) {
    evaluate_forces(m, x, t, s_th, c_th, branch, f);
    rhs_from_forces(m, x, f, dxdt);
  } else {
    evaluate_forces_on<ContactPath::paper>(m, x, t, s_th, c_th, branch, f);
    rhs_from_forces_on<ContactPath::paper>(m, x, f, dxdt);
  }
  for (int r = 0; r < state_size; ++r) dz[r] = dxdt[r];
  CreepDerivativeOf<Real> cd[2];
  wheel_creep_derivatives(m, f, cd);
  StateMatrixOf<Real> J;
  jacobian_from_forces_on(m, x, f, cd, J);
  StateT df_dv;
  if (with_speed) speed_derivative_from_forces_on(m, x, t, s_th, c_th, cd, nullptr, df_dv);
  variational_products(J, z, with_speed ? &df_dv : nullptr, dz);
}

class VariationalSystem {
 public:
  using state_type = VariationalState;
  static constexpr int n_switching = WheelsetSystem::n_switching;
  static constexpr int phi_offset = state_size;
  static constexpr int speed_offset = state_size + state_size * state_size;

  // with_speed = false skips the df/dv column (Floquet/Lyapunov need only Phi).
  explicit VariationalSystem(const Model& model, bool with_speed = true) noexcept
      : sys_(model), with_speed_(with_speed) {}

  void operator()(const VariationalState& z, VariationalState& dz, double t) const noexcept;
  std::array<double, n_switching> switching_functions(const VariationalState& z, double t) const noexcept {
    return sys_.switching_functions(z.head<state_size>(), t);
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept { sys_.set_region(signs); }
  const Model& model() const noexcept { return sys_.model(); }
  // the flange branch the event locator locked (what the lanes' trial step takes)
  FlangeBranch branch() const noexcept { return sys_.branch(); }

  // Packs x with Phi = I and s = 0.
  static VariationalState initial(const State& x) {
    VariationalState z = VariationalState::Zero();
    z.head<state_size>() = x;
    Eigen::Map<StateMatrix>(z.data() + phi_offset).setIdentity();
    return z;
  }
  static State state(const VariationalState& z) { return z.head<state_size>(); }
  static StateMatrix phi(const VariationalState& z) { return Eigen::Map<const StateMatrix>(z.data() + phi_offset); }
  static State speed_sensitivity(const VariationalState& z) { return z.segment<state_size>(speed_offset); }

 private:
  WheelsetSystem sys_;
  bool with_speed_;
};

// Result of integrating the motion with its sensitivities over [t0, t0 + duration].
struct FlowSensitivity {
  State x = State::Zero();              // x(t0 + duration)
  StateMatrix Phi = StateMatrix::Identity();  // dx(t0 + duration)/dx(t0)
  State dx_dv = State::Zero();          // dx(t0 + duration)/dv at fixed duration [state units / (m/s)]
  integrate::Statistics stats;
  bool ok = false;                      // completed with finite values
};

// The result of an integration of the variational system that ended at z with `stats`.
inline FlowSensitivity flow_sensitivity_at_end(const VariationalState& z, const integrate::Statistics& stats) {
  FlowSensitivity r;
  r.stats = stats;
  r.x = VariationalSystem::state(z);
  r.Phi = VariationalSystem::phi(z);
  r.dx_dv = VariationalSystem::speed_sensitivity(z);
  r.ok = stats.stop == integrate::Stop::Completed && z.allFinite();
  return r;
}

// Integration settings of the stability analyses: dopri5, tighter than a plain run
// (Newton and Floquet analysis need the flow map to near machine accuracy).
inline constexpr IntegratorSettings flow_settings = dopri5_settings(1e-10, 1e-13, 2e-3);

// Motion and sensitivities from (x0, t0) over `duration` [s].
FlowSensitivity flow_with_sensitivity(const Model& m, const State& x0, double t0, double duration,
                                      const IntegratorSettings& o, bool with_speed = true);
// Where the continuation's flow maps come from (analysis/continuation.hpp): flow_with_sensitivity
// on the calling thread, or an implementation that runs them elsewhere (the SIMD lanes'
// batcher, lanes/variational_batcher.hpp) and returns flow_with_sensitivity's result bit for
// bit, so that a caller's results do not depend on the source. Called from several threads.
class FlowSource {
 public:
  virtual ~FlowSource() = default;
  virtual FlowSensitivity flow(const Model& m, const State& x0, double t0, double duration,
                               const IntegratorSettings& o, bool with_speed) = 0;
};

// Motion only; returns false on a blow-up (x then holds the last state).
bool flow(const Model& m, State& x, double t0, double duration, const IntegratorSettings& o);

}  // namespace wheelset
