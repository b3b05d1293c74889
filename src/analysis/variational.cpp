#include "wheelset/analysis/variational.hpp"

namespace wheelset {

FlowSensitivity flow_with_sensitivity(const Model& m, const State& x0, double t0, double duration,
                                      const IntegratorSettings& o, bool with_speed) {
  FlowSensitivity r;
  VariationalSystem sys(m, with_speed);
  VariationalState z = VariationalSystem::initial(x0);
  r.stats = integrate::integrate_with(o, sys, z, t0, t0 + duration);
  r.x = VariationalSystem::state(z);
  r.Phi = VariationalSystem::phi(z);
  r.dx_dv = VariationalSystem::speed_sensitivity(z);
  r.ok = r.stats.stop == integrate::Stop::Completed && z.allFinite();
  return r;
}

bool flow(const Model& m, State& x, double t0, double duration, const IntegratorSettings& o) {
  WheelsetSystem sys(m);
  const auto st = integrate::integrate_with(o, sys, x, t0, t0 + duration);
  return st.stop == integrate::Stop::Completed && x.allFinite();
}

}  // namespace wheelset
