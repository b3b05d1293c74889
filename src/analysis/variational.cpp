#include "wheelset/analysis/variational.hpp"

namespace wheelset {

integrate::AdaptiveOptions adaptive_options(const FlowOptions& o) {
  integrate::AdaptiveOptions a;
  a.rtol = o.rtol;
  a.atol = o.atol;
  a.h_max = o.max_step;
  a.locate_events = true;
  return a;
}

FlowSensitivity flow_with_sensitivity(const Model& m, const State& x0, double t0, double duration,
                                      const FlowOptions& o, bool with_speed) {
  FlowSensitivity r;
  VariationalSystem sys(m, with_speed);
  VariationalState z = VariationalSystem::initial(x0);
  integrate::DormandPrince54<VariationalState> dp;
  r.stats = integrate::integrate_adaptive(dp, sys, z, t0, t0 + duration, adaptive_options(o),
                                          [](const auto&) { return true; });
  r.x = VariationalSystem::state(z);
  r.Phi = VariationalSystem::phi(z);
  r.dx_dv = VariationalSystem::speed_sensitivity(z);
  r.ok = r.stats.stop == integrate::Stop::Completed && z.allFinite();
  return r;
}

bool flow(const Model& m, State& x, double t0, double duration, const FlowOptions& o) {
  WheelsetSystem sys(m);
  integrate::DormandPrince54<State> dp;
  const auto st = integrate::integrate_adaptive(dp, sys, x, t0, t0 + duration, adaptive_options(o),
                                                [](const auto&) { return true; });
  return st.stop == integrate::Stop::Completed && x.allFinite();
}

}  // namespace wheelset
