#pragma once
// simulate_segment_work (wear/segment_work.hpp) as a resumable object, for a driver that
// computes the trial steps of several runs at once (the SIMD lanes, wear/life_lanes.hpp):
// per trial step next_trial(), the trial of run() computed elsewhere with
// DormandPrince54::try_step's arithmetic, then after_trial(e2, load) as AdaptiveRun's. The
// segment pieces, the observer, the step carried from piece to piece and the averaging are
// simulate_segment_work's, so a run equals it bit for bit. Adaptive Dormand-Prince only
// (segment_work_run_applies). Holds the integration's state: not copied or moved.

#include <vector>

#include "wheelset/analysis/safety_envelope.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/wear/frictional_work_system.hpp"
#include "wheelset/wear/segment_work.hpp"

namespace wheelset::wear {

bool segment_work_run_applies(const IntegratorSettings& in);

// Checks the state at a step end and feeds the safety envelope; false stops the simulation.
struct SegmentStepMonitor {
  const Model& m;
  double derail_limit;
  SafetyEnvelopeAccumulator envelope;
  SimulationStatus status = SimulationStatus::Ok;
  bool check(const WorkState& z, double t);
};

// The pieces of a simulation (one segment passage each, segment_work.hpp) and what is
// carried from one to the next: the step size, the statistics, the averaged work.
struct SegmentPieces {
  SegmentPieces(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq,
                SegmentWorkStatistics& st);
  double t_begin(long i) const noexcept { return static_cast<double>(i) * T_seg; }
  double t_end(long i) const noexcept { return static_cast<double>(i + 1) * T_seg; }
  // the end of piece i, which stopped with s and took steps up to h_max_seen; its status
  SimulationStatus end_piece(long i, const integrate::Statistics& s, double h_max_seen, const WorkState& z,
                             const SegmentStepMonitor& mon, std::vector<double> (&Wbar)[2]);
  // the end of the simulation with status (x: the end state of an Ok one)
  SimulationStatus finish(SimulationStatus status, const SegmentStepMonitor& mon, const WorkState& z, State& x,
                          std::vector<double> (&Wbar)[2]);
  SegmentStepMonitor monitor(const Model& model) const;

  int n;
  double T_seg;
  long first_averaged, pieces;
  IntegratorSettings settings;
  bool carry_step;
  const SegmentWorkRequest& rq;
  SegmentWorkStatistics& st;
};

class SegmentWorkRun {
 public:
  using Run = integrate::AdaptiveRun<WorkState, FrictionalWorkSystem>;
  // The run of simulate_segment_work(model, in, rq, x, Wbar, st); x, Wbar and st are written
  // as it writes them, once next_trial() returns false. All must outlive the run.
  SegmentWorkRun(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq, State& x,
                 std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st);
  SegmentWorkRun(const SegmentWorkRun&) = delete;
  SegmentWorkRun& operator=(const SegmentWorkRun&) = delete;

  // Prepares the next trial step (run().t(), run().h(), from run().state() with the stepper's
  // first stage, on run().system().branch()); false once the simulation is over (status()).
  bool next_trial();
  // After the trial: its error's mean square e2 and load() putting it into run().trial_end()
  // and the stepper (AdaptiveRun::after_trial).
  template <class LoadTrial>
  void after_trial(double e2, LoadTrial&& load) {
    auto obs = [this](const auto& step) { return observe(step.step_size(), step.state_end(), step.t_end()); };
    if (!run_.after_trial(obs, e2, load)) stopped_ = true;
  }
  Run& run() noexcept { return run_; }
  SimulationStatus status() const noexcept { return status_; }

 private:
  bool observe(double h, const WorkState& z, double t);

  SegmentWorkRequest rq_;
  SegmentPieces pieces_;
  State& x_;
  std::vector<double> (&Wbar_)[2];
  FrictionalWorkSystem sys_;
  SegmentStepMonitor mon_;
  integrate::DormandPrince54<WorkState> dp_;
  WorkState z_;
  integrate::AdaptiveOptions opt_;
  Run run_;
  long piece_ = 0;
  double h_max_seen_ = 0.0;
  SimulationStatus status_ = SimulationStatus::Ok;
  bool in_piece_ = false, stopped_ = false, over_ = false;
};

}  // namespace wheelset::wear
