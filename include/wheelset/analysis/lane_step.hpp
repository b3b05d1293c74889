#pragma once
// One Dormand-Prince trial step of up to max_lanes independent runs of the paper's model
// (Vermeulen-Johnson law on the fixed patch, rigid vertical, round wheels, no spin;
// docs/model.md §3-7) at once, in SIMD vectors (Google Highway, compiled per target and
// chosen at run time among AVX-512, AVX2, SSE4, SSSE3 and scalar code). Each lane does the operations of
// DormandPrince54::try_step with WheelsetSystem's right-hand side in the same order, and the
// lane code is compiled without floating-point contraction (-ffp-contract=off), so a lane's
// stages equal the scalar path's bit for bit (docs/performance.md, "SIMD lanes").
// Inputs and outputs are structures of arrays, lane index last.

#include <cstdint>

#include "wheelset/model/contact/flange_force.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/wheel_angle.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::lanes {

inline constexpr int max_lanes = 8;
inline constexpr int n_state = 6;

// The constants of each lane's Model that the right-hand side uses (docs/model.md §4-7);
// negated ones are stored negated, as the scalar expressions negate them first.
struct LaneConstants {
  alignas(64) double inv_v[max_lanes];
  alignas(64) double b0[max_lanes];
  alignas(64) double lambda_side[2][max_lanes];  // s_j lambda [-]
  alignas(64) double rbar[max_lanes], inv_rbar[max_lanes];
  alignas(64) double neg_Fc[2][max_lanes], Fc[2][max_lanes];  // unbalance magnitudes [N]
  alignas(64) double N0[max_lanes], cos_beta[max_lanes], sin_beta[max_lanes];
  alignas(64) double inv_h1[max_lanes], inv_h2[max_lanes], Gpiab[max_lanes], mu[max_lanes];
  alignas(64) double Gpiab_over_mu[max_lanes], Gpiab_third[max_lanes], Gpiab_27th[max_lanes];
  alignas(64) double neg_k0[max_lanes];
  alignas(64) double neg_two_s_x[max_lanes], two_k_x[max_lanes], neg_two_s_y[max_lanes], two_k_y[max_lanes];
  alignas(64) double neg_yaw_stiffness[max_lanes], yaw_damping[max_lanes], inv_m[max_lanes], inv_I[max_lanes];
};

// Copies the constants of model m into lane `lane`.
void set_lane_model(LaneConstants& c, int lane, const Model& m);

// One trial step per lane: from x0 at t0 with step h, first stage k[1] given; the sines and
// cosines of the left mass angle at the stage times t0 + c_i h (stages 2..7, as
// WheelsetSystem's WheelAngle gives them) and the locked flange branch of each lane.
// Writes stages k[2..7], the 5th-order result x1 and the error estimate err.
struct LaneBatch {
  int lanes = 0;  // lanes in use, 1..max_lanes
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n_state][max_lanes];
  alignas(64) double k[8][n_state][max_lanes];  // k[1] .. k[7]; k[0] unused
  alignas(64) double sin_th[8][max_lanes], cos_th[8][max_lanes];  // per stage 2..7
  alignas(64) double flange_offset[max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[max_lanes];      // 1: a flange branch, 0: free
  alignas(64) double x1[n_state][max_lanes];
  alignas(64) double err[n_state][max_lanes];
};

void try_steps(const LaneConstants& c, LaneBatch& b);

// The inputs of lane `lane`: the trial step (x0, t0 [s], h [s]) with first stage k1, on the
// flange branch `branch` (clearance delta [m]); the wheel angle's sin/cos at the stage times
// come from `angle` (the run's WheelAngle: WheelsetSystem computes them so).
void set_lane_step(LaneBatch& b, int lane, const State& x0, const State& k1, double t0, double h,
                   FlangeBranch branch, double delta, WheelAngle& angle);

// Doubles per vector of the target the dispatcher chose (1 on the scalar target).
int vector_lanes();

// The Highway targets (HWY_AVX3, HWY_AVX2, ...) that this CPU supports and the library was
// compiled for, as a mask; for tests and benchmarks that force one with force_target.
std::int64_t supported_targets();
// Runs the lanes on `target` (one supported target; 0 or any other value: the best
// supported one again). Not thread-safe: call while no lane runs.
void force_target(std::int64_t target);
// Name of a target ("AVX3", "AVX2", ...).
const char* target_name(std::int64_t target);

}  // namespace wheelset::lanes
