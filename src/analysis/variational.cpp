#include "wheelset/analysis/variational.hpp"

#include <cmath>

namespace wheelset {

void VariationalSystem::operator()(const VariationalState& z, VariationalState& dz, double t) const noexcept {
  const Model& m = sys_.model();
  const State x = z.head<state_size>();
  const FlangeBranch br = sys_.locked() ? sys_.branch() : flange_branch_at(m, x[Y], t);
  if (m.p.contact_table) {
    // the profiles' Jacobian (model/profile_jacobian.cpp) is the scalar path's only
    State f;
    StateMatrix J;
    rhs_and_jacobian(m, x, t, br, f, J);
    dz.head<state_size>() = f;
    const State df_dv = with_speed_ ? rhs_speed_derivative(m, x, t, br) : State::Zero();
    variational_products(J, z, with_speed_ ? &df_dv : nullptr, dz);
    return;
  }
  // the forces' mass angle as evaluate_forces(m, x, t, branch, f) takes it
  const double vartheta = left_mass_angle(m, t);
  variational_rhs_on(m, x, z, t, std::sin(vartheta), std::cos(vartheta), br, with_speed_, dz);
}

FlowSensitivity flow_with_sensitivity(const Model& m, const State& x0, double t0, double duration,
                                      const IntegratorSettings& o, bool with_speed) {
  VariationalSystem sys(m, with_speed);
  VariationalState z = VariationalSystem::initial(x0);
  const integrate::Statistics stats = integrate::integrate_with(o, sys, z, t0, t0 + duration);
  return flow_sensitivity_at_end(z, stats);
}

bool flow(const Model& m, State& x, double t0, double duration, const IntegratorSettings& o) {
  WheelsetSystem sys(m);
  const auto st = integrate::integrate_with(o, sys, x, t0, t0 + duration);
  return st.stop == integrate::Stop::Completed && x.allFinite();
}

}  // namespace wheelset
