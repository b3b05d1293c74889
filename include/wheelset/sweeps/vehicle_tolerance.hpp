#pragma once
// The GPE tolerance over every phase of every wheel of a bogie or a car (docs/model.md
// §29.10): per speed, the largest e_tol such that the vehicle with e_L, e_R <= e_tol on
// every wheelset, at any phase of every wheel, passes every criterion of the stability map
// on every wheel (sweeps/vehicle_points.hpp).
//
// The search (§29.10): below instability the response is, to first order, linear in the
// unbalance forces, each wheel's a phasor at the common rotation frequency Omega. The
// single-wheel responses A_oj (output o, wheel j, measured on the vehicle with wheel j alone
// unbalanced) then give, for each output, the worst combination of phases: the one that
// aligns the phasors, phi_j = -arg A_oj, whose amplitude e sum_j |A_oj| no other combination
// exceeds, and which grows with each e_j (so every wheel at e is the worst vertex). The
// outputs are every wheelset's y, Y/Q of each wheel, SumY and each wheel's load: one
// candidate combination each. The nonlinear model adds what the linear argument rules out
// (same_phase_candidates): every wheelset at each phase of §16.1's grid, each wheelset alone,
// each wheel alone. e_lim of each candidate is bisected in e on the full model; e_tol is the
// smallest.

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "wheelset/sweeps/gpe_tolerance.hpp"

namespace wheelset::sweeps {

// Wheel j of a vehicle: j = 2 i for wheelset i's left wheel, 2 i + 1 for its right (0-based).
// The phase of wheel j is its mass angle's offset: wheelset i's sigma_L (left) and
// sigma_L + beta (right) [rad] (docs/model.md §5, §29.5).

// The responses of a vehicle's outputs to each wheel's unbalance at one speed.
struct SingleWheelResponses {
  double speed = 0.0;                 // [m/s]
  std::vector<std::string> outputs;   // "wheelset1.y", "wheelset1.YQ_L", ..., "wheelset2.N_R"
  // response[o][j]: complex amplitude of output o (its unit per metre of e) to wheel j's
  // GPE at phase 0, o(t) = Re(A exp(i Omega t)) in the settled response
  std::vector<std::vector<std::complex<double>>> response;
  bool settled = true;  // every probe run completed (no derailment, blow-up, stop)
};

// The outputs of §29.10 for n_wheelsets: per wheelset y [m], YQ_L, YQ_R [-], SumY [N], N_L, N_R [N].
std::vector<std::string> vehicle_output_names(int n_wheelsets);

// The fundamentals (complex amplitudes at Omega, o(t) = Re(A exp(i Omega t)), in each
// output's unit) of every output of vehicle_output_names in the settled response of the
// vehicle p carries, run from rest for o.point.attractor.settle rounded up to whole rotation
// periods, then Fourier-analysed over `periods` periods of 32 samples. Empty if the run did not
// complete (derailment, blow-up, the stop flag).
std::optional<std::vector<std::complex<double>>> output_fundamentals(const Parameters& p, double speed, const MapOptions& o,
                                                                     int periods = 8);

// The single-wheel responses at `speed`: 2 N runs of the vehicle from rest, wheel j alone
// at e = probe_gpe [m], settled for o.attractor.settle (rounded up to whole rotation
// periods) and Fourier-analysed at Omega over `periods` periods (32 samples each).
SingleWheelResponses single_wheel_responses(const Parameters& p, double speed, const MapOptions& o, double probe_gpe,
                                            int periods = 8);

// One candidate combination of phases: the one that aligns output `aligned_output`'s phasors.
struct WheelPhases {
  std::string aligned_output;  // empty: every wheel at phase 0
  std::vector<double> phase;   // per wheel [rad], wheel 0 at 0 (a common shift is a time shift)
  double amplitude_per_gpe = 0.0;  // the linear prediction of the output's amplitude, sum_j |A_oj| [unit / m]
  std::vector<bool> loaded;  // per wheel: unbalanced at e (empty: every wheel)
};

// One candidate per output, from r.
std::vector<WheelPhases> worst_phase_candidates(const SingleWheelResponses& r);

// What the linear response does not see (docs/model.md §29.10): both wheels of a wheelset
// near the same phase unload together, the creep forces fall and the wheelset runs to its
// flange below the lift limit. Candidates as §16.1's first grid: every wheelset at the phase
// beta_k = k pi / (beta_points - 1) between its wheels, the wheelsets at sigma_L = 0
// ("same_beta_k"). And the vertices the linear argument rules out but the nonlinear model does
// not (a balanced wheelset beside an unbalanced one: measured on §2's bogie at 100 m/s, wheelset 1
// alone at 2 mm runs on its flange): each wheelset alone at each beta_k
// ("wheelset1_alone_beta_k"), and each wheel alone ("wheelset1_L_alone").
std::vector<WheelPhases> same_phase_candidates(int n_wheelsets, int beta_points);

// p with e [m] on every wheel that `loaded` marks (empty: every wheel), 0 on the others, and
// the wheels at the phases `phase` (per wheel).
Parameters with_wheel_phases(const Parameters& p, double e, const std::vector<double>& phase,
                             const std::vector<bool>& loaded = {});

struct VehiclePhaseLimit {
  WheelPhases phases;
  double e_lim = 0.0;      // largest admissible e found [m]
  double next_gpe = 0.0;   // smallest inadmissible e found [m] (0: none up to gpe_max)
  LimitingCriterion limited_by = LimitingCriterion::search_end;
  int points = 0;          // vehicle points evaluated
};

struct VehicleToleranceResult {
  double speed = 0.0;     // [m/s]
  bool any = false;       // e = 0 is admissible
  double e_tol = 0.0;     // [m]
  double next_gpe = 0.0;  // [m]
  LimitingCriterion limited_by = LimitingCriterion::none;
  WheelPhases worst;      // the candidate of the binding limit
  int points = 0;
  std::vector<VehiclePhaseLimit> candidates;  // in the order of worst_phase_candidates
};

// The bisection of one candidate at one speed, starting from e = 0 admissible.
VehiclePhaseLimit vehicle_phase_limit(const Parameters& p, double speed, const WheelPhases& w, const ToleranceOptions& o);

// Every speed of o.speeds; the candidates' bisections run on o.point.threads threads (each
// writes its own slot: the result does not depend on the thread count), and where
// vehicle_points_use_lanes takes the vehicle (o.point.simd_lanes) the point e = 0 and the
// bisections run in the vehicle's SIMD lanes, bit for bit (docs/model.md §29.17); the
// single-wheel responses' runs stay on the scalar path. probe_gpe [m]: the
// single-wheel responses' GPE. The candidates: worst_phase_candidates, then
// same_phase_candidates(N, o.beta_points). Empty if o.point.attractor.stop was set.
std::vector<VehicleToleranceResult> vehicle_gpe_tolerance(const Parameters& p, const ToleranceOptions& o,
                                                          double probe_gpe = 1e-4, const PointProgress& progress = {});

}  // namespace wheelset::sweeps
