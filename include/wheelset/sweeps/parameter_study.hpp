#pragma once
// A parameter study (docs/model.md §10): for each value of one parameter, the linear
// critical speed v_cr and hunting frequency of the centred wheelset, and optionally the
// nonlinear critical speed v_lim by continuation and by ramp-down
// (analysis/nonlinear_critical_speed.hpp). The values are independent points: they run on a
// PointRunner (threads, or the MPI ranks of a front end), each writing only its own record,
// so the study does not depend on where or in which order its values ran.

#include <atomic>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "wheelset/analysis/hopf_criticality.hpp"
#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/model/parameters.hpp"

namespace wheelset::sweeps {

struct ParameterStudyPoint {
  double value = 0.0;  // of the studied parameter [SI]
  double v_cr = std::numeric_limits<double>::quiet_NaN();                  // [m/s]
  double hunting_frequency_hz = std::numeric_limits<double>::quiet_NaN();  // [Hz]
  double v_lim_continuation = std::numeric_limits<double>::quiet_NaN();    // [m/s]
  HopfCriticality criticality = HopfCriticality::not_computed;             // of the Hopf point
  double v_lim_ramp = std::numeric_limits<double>::quiet_NaN();            // [m/s]
};

struct ParameterStudyOptions {
  double vcr_min = 1.0, vcr_max = 1000.0;  // v_cr search range [m/s]
  double tol = 1e-3;                       // v_cr bisection tolerance [m/s]
  bool nonlinear = false;                  // also v_lim (continuation up to v_cr + 50 m/s, ramp-down)
  int threads = 1;                         // cores: the default runner's threads, or the lanes' drivers
  // The continuation's flow maps in SIMD lanes (lanes/variational_batcher.hpp) where they pay
  // (variational_lanes_apply): the values then run on parameter_study_threads(o) threads, most
  // of them waiting for their flow maps; the records are the scalar path's bit for bit.
  bool simd_lanes = false;
  // When *stop becomes true no new value starts and the running ones end early; those keep
  // no record.
  const std::atomic<bool>* stop = nullptr;
};

// True if the study of `parameters` runs its flow maps in the lanes: o.simd_lanes and
// o.nonlinear, and the first value's continuation runs there (variational_lanes_apply; a
// value's run that does not takes the scalar path all the same).
bool parameter_study_in_lanes(const std::vector<Parameters>& parameters, const ParameterStudyOptions& o);
// The threads the values run on: o.threads on the scalar path; in the lanes enough to fill
// the lanes of o.threads drivers while some values are between their flow maps.
int parameter_study_threads(const std::vector<Parameters>& parameters, const ParameterStudyOptions& o);

// One value: parameters[i] carries values[i] of the studied parameter (set by the caller,
// which knows the parameter names: model/parameters.hpp set_parameter). Returns one slot per
// value, empty for a value that was stopped. progress (may be empty) gets (done, count) from
// the worker threads. runner: where the values run (default: parameter_study_threads
// threads; a runner given should have as many).
std::vector<std::optional<ParameterStudyPoint>> parameter_study(const std::vector<Parameters>& parameters,
                                                                const std::vector<double>& values,
                                                                const ParameterStudyOptions& o,
                                                                const PointProgress& progress = {},
                                                                PointRunner<ParameterStudyPoint>* runner = nullptr);

}  // namespace wheelset::sweeps
