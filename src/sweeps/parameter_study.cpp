#include "wheelset/sweeps/parameter_study.hpp"

#include <stdexcept>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/nonlinear_critical_speed.hpp"

namespace wheelset::sweeps {

namespace {

// The 400-point scan of the v_cr search is the one of `wheelset stability` (docs/stability.md §2).
constexpr int vcr_scan_points = 400;
// v_lim's continuation goes up to v_cr + 50 m/s: far enough above v_cr for the subcritical
// branch of the paper's parameters to turn (docs/stability.md §3).
constexpr double continuation_reach = 50.0;  // [m/s]

bool stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(std::memory_order_relaxed); }

}  // namespace

std::vector<std::optional<ParameterStudyPoint>> parameter_study(const std::vector<Parameters>& parameters,
                                                                const std::vector<double>& values,
                                                                const ParameterStudyOptions& o,
                                                                const PointProgress& progress,
                                                                PointRunner<ParameterStudyPoint>* runner) {
  if (parameters.size() != values.size()) throw std::invalid_argument("parameter_study: one parameter set per value");
  ThreadPointRunner<ParameterStudyPoint> threads(o.threads, o.stop);
  std::vector<std::optional<ParameterStudyPoint>> records;
  (runner != nullptr ? *runner : threads).run(values.size(), [&](std::size_t i) -> std::optional<ParameterStudyPoint> {
    const Parameters& q = parameters[i];
    const LinearCriticalSpeed lin = linear_critical_speed(q, o.vcr_min, o.vcr_max, vcr_scan_points, o.tol);
    ParameterStudyPoint row;
    row.value = values[i];
    if (lin.found) row.v_cr = lin.v_cr, row.hunting_frequency_hz = lin.frequency_hz;
    if (o.nonlinear && lin.found) {
      const NonlinearCriticalSpeed nl = nonlinear_critical_speed(q, lin, lin.v_cr + continuation_reach, o.stop);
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
