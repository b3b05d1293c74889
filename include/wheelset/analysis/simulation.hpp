#pragma once
// One time-domain run of a scenario (`wheelset run`): integrates, monitors the safety
// quantities at every step, and hands uniformly spaced samples to a sink as it goes.
// Derailment, wheel lift and numerical blow-up are results, reported in RunSummary.

#include <cstddef>
#include <functional>
#include <span>
#include <string>

#include "wheelset/integrate/system.hpp"
#include "wheelset/analysis/run_spec.hpp"
#include "wheelset/analysis/safety_envelope.hpp"
#include "wheelset/model/enum_names.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/track/system.hpp"

namespace wheelset {

enum class RunStatus { Completed, Derailed, BlowUp, StepUnderflow, Interrupted };
inline constexpr EnumName<RunStatus> run_status_names[] = {{RunStatus::Completed, "completed"},
                                                          {RunStatus::Derailed, "derailed"},
                                                          {RunStatus::BlowUp, "blow_up"},
                                                          {RunStatus::StepUnderflow, "step_size_underflow"},
                                                          {RunStatus::Interrupted, "interrupted"}};
constexpr std::span<const EnumName<RunStatus>> enum_names(RunStatus) noexcept { return run_status_names; }

struct RunSummary {
  RunStatus status = RunStatus::Completed;
  double t_end = 0.0;              // time reached [s]
  double status_time = 0.0;        // time of derailment / blow-up / interruption [s]
  SafetyEnvelope envelope;         // over the simulated time [0, t_end]
  bool derailed = false;
  long steps = 0, rejected_steps = 0, flange_events = 0, rhs_evaluations = 0;
  long samples = 0;                // rows handed to the sink
  double wall_time_s = 0.0;
  State final_state = State::Zero();
};

// Receives output samples at t = k * output_interval (and the final time of a run that
// stopped early). Only finite values are ever passed.
using SampleSink = std::function<void(double t, const State& x, const Outputs& o)>;
// Called now and then with the simulated fraction done; return false to interrupt.
using ProgressFn = std::function<bool(double fraction)>;

RunSummary simulate(const RunSpec& run, const SampleSink& sink, const ProgressFn& progress = {});

// Receives the whole state of the run's system at each sample instead of its outputs, for
// a receiver that evaluates them elsewhere (on a thread of its own) with SampleOutputs:
// state_size() values, t = k * output_interval as for a SampleSink; only finite states.
using StateSink = std::function<void(double t, std::span<const double> state)>;
// The same run as simulate, except that the outputs of a sample are not evaluated on the
// run's thread. A state can be finite where its outputs are not (an overflow inside them):
// simulate ends the run there as a blow-up, this one cannot know and goes on. So its
// summary equals simulate's exactly when SampleOutputs::evaluate accepts every sample
// handed on; otherwise the caller runs simulate (deterministic: the same run up to there).
RunSummary simulate_states(const RunSpec& run, const StateSink& sink, const ProgressFn& progress = {});
class SampleOutputs;
// The same with the Model of the receiver's SampleOutputs (built from `run`): one Model per run.
RunSummary simulate_states(const RunSpec& run, const SampleOutputs& outputs, const StateSink& sink,
                           const ProgressFn& progress = {});

// The outputs of a sample from what a StateSink got: the same evaluation and the same
// finiteness check as simulate's, so the same bits. Const, so usable from any one thread.
class SampleOutputs {
 public:
  explicit SampleOutputs(const RunSpec& run);
  std::size_t state_size() const noexcept;  // values per state: 6, more with the track model
  // The lateral state and the outputs; false when an output is not finite (simulate's
  // blow-up).
  bool evaluate(double t, std::span<const double> state, State& lateral, Outputs& o) const noexcept;
  const Model& model() const noexcept { return model_; }

 private:
  Model model_;
};

}  // namespace wheelset
