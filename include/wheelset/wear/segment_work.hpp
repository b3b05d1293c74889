#pragma once
// Frictional work per wear segment per revolution (docs/model.md §8, paper eqs. 20-22).
//
// Segment timing (docs/model.md §1): the material point in contact is
// sigma_c(t) = (-Omega t) mod 2*pi, so with T_seg = T_rev / n_seg the contact sweeps one
// segment per T_seg, in descending order: during [i, i+1) * T_seg (i = 0, 1, ...) it is
// in segment k = n_seg - 1 - (i mod n_seg) (t = 0 is the start boundary of segment 0,
// just after it segment n-1 is in contact). The integration is split at every boundary
// t_i = i * T_seg, so no step straddles two segments and the work of each segment is the
// quadrature component at the end of its own piece (reset to 0 at its start).
//
// GPE orientation: the left eccentric mass sits at the wheel-fixed angle sigma_L, a
// parameter of the model (docs/model.md §5); the wear loop sets it from [wear] gpe_angle.

#include <vector>

#include "wheelset/integrate/system.hpp"
#include "wheelset/integrate/settings.hpp"
#include "wheelset/model/enum_names.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::wear {

enum class SimulationStatus { Ok, Derailed, BlowUp, StepUnderflow };
inline constexpr EnumName<SimulationStatus> simulation_status_names[] = {{SimulationStatus::Ok, "completed"},
                                                                         {SimulationStatus::Derailed, "derailed"},
                                                                         {SimulationStatus::BlowUp, "blow_up"},
                                                                         {SimulationStatus::StepUnderflow, "step_size_underflow"}};
constexpr std::span<const EnumName<SimulationStatus>> enum_names(SimulationStatus) noexcept {
  return simulation_status_names;
}
using wheelset::to_string;  // the name table's, beside wear's own to_string(WearEnd)

struct SegmentWorkStatistics {
  long steps = 0, rejected_steps = 0, flange_events = 0, rhs_evaluations = 0;
  long revolutions = 0;     // revolutions simulated
  double max_abs_y = 0.0;   // [m]
  bool wheel_lift = false;  // a wheel's normal load reached 0 at a step end
};

struct SegmentWorkRequest {
  int settle = 0;         // revolutions simulated before averaging [-]
  int n_rev = 1;          // revolutions averaged [-]
  double derail_limit = 0.03;  // |y| that stops the simulation [m]
};

// Simulates settle + n_rev revolutions of `model` from the dynamic state x, which is
// replaced by the state at the end (an integer number of revolutions later, so the
// rotation phase is where it started). Writes the mean frictional work per revolution
// of every segment, Wbar[j][k] [J], for wheel j = LEFT, RIGHT (vectors of n_seg,
// allocated by the caller; the function allocates nothing). Statistics are added to st.
SimulationStatus simulate_segment_work(const Model& model, const IntegratorSettings& integrator,
                                       const SegmentWorkRequest& request, State& x,
                                       std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st);

}  // namespace wheelset::wear
