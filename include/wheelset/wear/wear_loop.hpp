#pragma once
// The wear-dynamics loop of docs/model.md §8 (paper eqs. 20-23), one wear step at a
// time: simulate with frozen radius profiles (settle, then average the frictional work
// over n_rev revolutions), turn the work into a radius decrement per revolution
//   dr_j,k = k_w * Wbar_j,k / (rho * T),   T = r0 * alpha * c,   alpha = 2*pi/n_seg,
// choose the number of revolutions N of the step so that no segment loses more than
// max_depth (and so that the step ends exactly on the next profile snapshot and on the
// requested distance), and remove N * dr from the profiles; rbar follows through the
// next make_model(). Everything a step needs is in WearState, so that a run can stop
// after any step and continue bit for bit (wear/checkpoint.hpp).

#include <array>
#include <optional>
#include <vector>

#include "wheelset/wear/reprofiling.hpp"
#include "wheelset/wear/wear_end.hpp"
#include "wheelset/wear/wear_settings.hpp"
#include "wheelset/model/jacobian.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/wheelset_model.hpp"
#include "wheelset/wear/segment_work.hpp"

namespace wheelset::wear {

struct WearState {
  long step = 0;              // wear steps done
  double distance = 0.0;      // distance run [m]
  double revolutions = 0.0;   // wheel revolutions run (real: the last step is partial) [-]
  std::array<std::vector<double>, 2> radius;          // segment radii, physical frame [m]
  std::array<std::vector<double>, 2> initial_radius;  // at distance 0 [m]
  State x = State::Zero();    // dynamic state at the end of the last simulation
  // with wear.newton_resettle: the monodromy matrix the Newton start uses (docs/model.md §23);
  // recomputed when has_monodromy is false (the start, a turning, a weak Newton step)
  StateMatrix monodromy = StateMatrix::Identity();
  bool has_monodromy = false;
  double worn_mass[2] = {0.0, 0.0};  // total worn mass per wheel [kg]
  double machined_mass[2] = {0.0, 0.0};  // total mass cut on the lathe per wheel [kg] (docs/model.md §19)
  std::vector<Reprofiling> reprofilings;  // every turning so far, in order
  double work[2] = {0.0, 0.0};       // total frictional work per wheel [J]
  std::array<std::vector<double>, 2> first_work, last_work;  // Wbar of the first / last step [J/rev]
  double first_work_distance = 0.0, last_work_distance = 0.0;  // distance at which they were simulated [m]
  double last_step_revolutions = 0.0;  // N of the last step [-]
  double last_max_dr = 0.0;            // largest dr of the last step [m/rev]
  long snapshots = 0;                  // profile snapshots taken (the k-th at k * interval)
  SimulationStatus status = SimulationStatus::Ok;
  WearEnd end = WearEnd::Running;      // why the run ended (docs/model.md §15)
  double limit_distance = 0.0;         // distance at which a limit or the OOR guard was reached [m]
  SegmentWorkStatistics stats;         // summed over all steps
};

// Fresh state from the scenario (initial profiles, initial dynamic state).
WearState initial_wear_state(const WearSpec& s);

// Distance between profile snapshots [m] (wear.output_interval, or distance/10).
double snapshot_interval(const WearSpec& s);
// Distance of snapshot k [m] (the last one is exactly wear.distance).
double snapshot_distance(const WearSpec& s, long k);

bool wear_finished(const WearSpec& s, const WearState& st);

struct WearStepResult {
  bool on_snapshot = false;  // the step ended on snapshot distance (st.snapshots is advanced)
};

// One wear step (requires !wear_finished). On a failed simulation (derailment, blow-up)
// the profiles are left unchanged and st.status says why. A step that reaches a
// reprofiling limit or the OOR guard is cut where it does, and the run ends there
// (st.end, st.limit_distance), unless wear.reprofile turns the wheelset there and the run
// goes on (docs/model.md §19); one that leaves too short a step for the distance left
// within wear.max_steps ends the run with WearEnd::GuardStepFloor.
WearStepResult wear_step(const WearSpec& s, WearState& st);

// wear_step in parts, for a driver that runs the step's simulations itself (the SIMD lanes,
// wear/life_lanes.hpp): the step's model from st's profiles, then while next(st) gives a
// request, simulate_segment_work(model(), s.integrator, *request, run_state(), work(),
// st.stats) and finished(its status, st); then finish(st). wear_step is exactly this loop.
// Holds the model the runs integrate: not copied or moved while one runs.
class WearStepRun {
 public:
  WearStepRun(const WearSpec& s, const WearState& st);
  WearStepRun(const WearStepRun&) = delete;
  WearStepRun& operator=(const WearStepRun&) = delete;
  std::optional<SegmentWorkRequest> next(WearState& st);
  void finished(SimulationStatus status, WearState& st);
  WearStepResult finish(WearState& st);
  const Model& model() const noexcept { return model_; }
  State& run_state() noexcept { return *run_x_; }
  std::vector<double> (&work() noexcept)[2] { return Wbar_; }

 private:
  enum class Phase { Start, Plain, Settle, Probe, AverageNext, Average, Done };
  const WearSpec* s_;
  Parameters p_;
  Model model_;
  State x_, x1_ = State::Zero(), start_ = State::Zero();  // the carried state, the probe's end, the Newton start
  State* run_x_ = &x_;
  std::vector<double> Wbar_[2];
  SegmentWorkRequest request_;
  double probe_residual_ = 0.0;
  SimulationStatus status_ = SimulationStatus::Ok;
  Phase phase_ = Phase::Start;
};

}  // namespace wheelset::wear
