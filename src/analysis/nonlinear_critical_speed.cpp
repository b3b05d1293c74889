#include "wheelset/analysis/nonlinear_critical_speed.hpp"

namespace wheelset {

NonlinearCriticalSpeed nonlinear_critical_speed(const Parameters& p, const LinearCriticalSpeed& lin, double v_top,
                                                const std::atomic<bool>* stop, FlowSource* flows) {
  NonlinearCriticalSpeed n;
  ContinuationOptions co;
  co.v_max = v_top;
  co.stop = stop;
  co.flows = flows;
  n.continuation = continue_hunting_cycle(p, lin, co);
  RampOptions ro;
  ro.tol = 0.02;
  ro.attractor.stop = stop;
  if (stop == nullptr || !stop->load()) n.ramp = ramp_down(without_eccentricity(p), lin.v_cr + 5.0, ro);
  return n;
}

}  // namespace wheelset
