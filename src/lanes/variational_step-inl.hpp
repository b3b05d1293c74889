// The lanes' trial step of the variational equations (lanes/variational_lanes.hpp), per
// Highway target: included from lane_step.cpp inside its target namespace, after the lanes'
// model (LaneModel, its flange branch, batch_trial). No include guard: lane_step.cpp is
// compiled once per target.

// The flange spring's term of the Jacobian (model/jacobian.hpp's with_flange_stiffness) on each
// lane's branch.
inline Lanes with_flange_stiffness(Lanes J_yy, Lanes k0_over_m, const LaneFlange& branch) {
  return select(branch.on, J_yy - k0_over_m, J_yy);
}

using VariationalLaneState = LaneVector<n_variational_state>;

// DormandPrince54::try_step with VariationalSystem's right-hand side (variational_rhs_on) for
// the lanes [base, base + Lanes). The forces' mass angle is evaluate_forces(m, x, t, branch, f)'s:
// sin and cos of Omega t + sigma_L from the library, per lane (not the wheel angle's grid).
HWY_INLINE void try_variational_step_chunk(const LaneConstants& c, VariationalLaneBatch& b, std::size_t base) {
  LaneModel m = load_model(c, base);
  m.rails.any = false;
  const LaneFlange branch{load(b.flange_on, base) != 0.0, load(b.flange_offset, base)};
  const bool with_speed = b.with_speed;
  const Lanes Omega = load(c.Omega, base), phase = load(c.phase, base);
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th, c_th;
  auto sys = [&](const VariationalLaneState& z, VariationalLaneState& dz, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      const Lanes vartheta = Omega * t + phase;
      s_th = sin(vartheta);
      c_th = cos(vartheta);
      t_last = t;
    }
    LaneState x;
    for (int i = 0; i < n_state; ++i) x[i] = z[i];
    variational_rhs_on(m, x, z, t, s_th, c_th, branch, with_speed, dz);
  };
  VariationalLaneState z0;
  batch_trial(sys, b, base, z0);
}

HWY_FLATTEN void TryVariationalSteps(const LaneConstants& c, VariationalLaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n)
    try_variational_step_chunk(c, b, base);
}
