#include "wheelset/sweeps/parameter_study.hpp"

#include <optional>
#include <stdexcept>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/nonlinear_critical_speed.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/variational_batcher.hpp"

namespace wheelset::sweeps {

namespace {

// The 400-point scan of the v_cr search is the one of `wheelset stability` (docs/stability.md §2).
constexpr int vcr_scan_points = 400;
// v_lim's continuation goes up to v_cr + 50 m/s: far enough above v_cr for the subcritical
// branch of the paper's parameters to turn (docs/stability.md §3).
constexpr double continuation_reach = 50.0;  // [m/s]

bool stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(std::memory_order_relaxed); }

}  // namespace

bool parameter_study_in_lanes(const std::vector<Parameters>& parameters, const ParameterStudyOptions& o) {
  if (!o.simd_lanes || !o.nonlinear || parameters.empty()) return false;
  // the rule reads no speed-dependent constant; the continuation's models are of p without e
  const Model m = make_model(without_eccentricity(parameters.front()), 1.0);
  return lanes::variational_lanes_apply(m, ContinuationOptions{}.flow, true);
}

int parameter_study_threads(const std::vector<Parameters>& parameters, const ParameterStudyOptions& o) {
  // a value waits for its flow maps most of the time; one value a lane and one a driver more
  // keep the lanes full while values are in their linear scan or their ramp
  return parameter_study_in_lanes(parameters, o) ? o.threads * (lanes::max_lanes + 1) : o.threads;
}

std::vector<std::optional<ParameterStudyPoint>> parameter_study(const std::vector<Parameters>& parameters,
                                                                const std::vector<double>& values,
                                                                const ParameterStudyOptions& o,
                                                                const PointProgress& progress,
                                                                PointRunner<ParameterStudyPoint>* runner) {
  if (parameters.size() != values.size()) throw std::invalid_argument("parameter_study: one parameter set per value");
  // declared before the runner's threads end their values: the batcher outlives every flow()
  std::optional<lanes::VariationalBatcher> batcher;
  if (parameter_study_in_lanes(parameters, o)) batcher.emplace(o.threads);
  FlowSource* flows = batcher ? &*batcher : nullptr;
  ThreadPointRunner<ParameterStudyPoint> threads(parameter_study_threads(parameters, o), o.stop);
  std::vector<std::optional<ParameterStudyPoint>> records;
  (runner != nullptr ? *runner : threads).run(values.size(), [&](std::size_t i) -> std::optional<ParameterStudyPoint> {
    const Parameters& q = parameters[i];
    const LinearCriticalSpeed lin = linear_critical_speed(q, o.vcr_min, o.vcr_max, vcr_scan_points, o.tol);
    ParameterStudyPoint row;
    row.value = values[i];
    if (lin.found) row.v_cr = lin.v_cr, row.hunting_frequency_hz = lin.frequency_hz;
    if (o.nonlinear && lin.found) {
      const NonlinearCriticalSpeed nl = nonlinear_critical_speed(q, lin, lin.v_cr + continuation_reach, o.stop, flows);
      if (stopped(o.stop)) return std::nullopt;  // unfinished
      row.v_lim_continuation = nl.continuation.v_lim;
      row.criticality = nl.continuation.criticality;
      if (nl.ramp.found) row.v_lim_ramp = nl.ramp.v_lim;
    }
    return row;
  }, records, progress);
  return records;
}

}  // namespace wheelset::sweeps
