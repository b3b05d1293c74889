#pragma once
// One Dormand-Prince trial step of up to max_lanes independent runs of the paper's model
// (Vermeulen-Johnson law on the fixed patch, rigid vertical, round wheels, no spin;
// docs/model.md §3-7) at once, in SIMD vectors (Google Highway, compiled per target and
// chosen at run time among AVX-512, AVX2, SSE4, SSSE3 and scalar code). Each lane does the operations of
// DormandPrince54::try_step with WheelsetSystem's right-hand side in the same order, and the
// lane code is compiled without floating-point contraction (-ffp-contract=off), so a lane's
// stages equal the scalar path's bit for bit (docs/performance.md, "SIMD lanes").
// Inputs and outputs are structures of arrays, lane index last.

#include <cstddef>
#include <cstdint>
#include <limits>

#include "wheelset/model/contact/flange_force.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/track/system.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::lanes {

inline constexpr int max_lanes = 8;
inline constexpr int n_state = 6;

// The constants of each lane's Model that the right-hand side reads (docs/model.md §4-7),
// under Model's names.
struct LaneConstants {
  alignas(64) double b0[max_lanes], lambda[max_lanes], N0[max_lanes], k0[max_lanes], delta[max_lanes];  // Model::p
  alignas(64) double inv_v[max_lanes], rbar[max_lanes], inv_rbar[max_lanes], half_radius_difference[max_lanes];
  alignas(64) double F_c[2][max_lanes];  // unbalance magnitudes [N]
  alignas(64) double cos_beta[max_lanes], sin_beta[max_lanes];
  alignas(64) double two_s_x[max_lanes], two_k_x[max_lanes], two_s_y[max_lanes], two_k_y[max_lanes];
  alignas(64) double yaw_stiffness[max_lanes], yaw_damping[max_lanes], inv_m[max_lanes], inv_I[max_lanes];
  alignas(64) double Gpiab[max_lanes], inv_h1[max_lanes], inv_h2[max_lanes], mu[max_lanes];  // Model::creep
  alignas(64) double Gpiab_over_mu[max_lanes], Gpiab_third[max_lanes], Gpiab_27th[max_lanes];
  alignas(64) double Omega[max_lanes], phase[max_lanes];  // the wheel angle Omega t + phase [rad/s], [rad]
  // the track model's constants (Model::track, docs/model.md §17), read by try_track_steps only
  alignas(64) double C_H[max_lanes], k_pz[max_lanes], c_pz[max_lanes], k_p[max_lanes], c_p[max_lanes];
  alignas(64) double k_b[max_lanes], c_b[max_lanes], k_f[max_lanes], c_f[max_lanes];
  alignas(64) double track_N0[max_lanes], track_b0[max_lanes], track_d[max_lanes], delta0[max_lanes];
  alignas(64) double inv_mass[max_lanes], inv_I_x[max_lanes], inv_m_r[max_lanes], inv_m_s[max_lanes], inv_m_b[max_lanes];
  // the profiles' contact table of each lane's run (docs/model.md §27; null on the cone) and its
  // law's constants (model/table_forces.hpp's TableLaw; hertz 1 or 0), read by try_table_steps only
  const ContactTableLookup* table[max_lanes];
  alignas(64) double table_G_pi[max_lanes], table_mu[max_lanes], table_hertz[max_lanes];
};

// Copies the constants of model m into lane `lane`.
void set_lane_model(LaneConstants& c, int lane, const Model& m);

// The grid cell of each lane's wheel angle last used and its sin/cos (WheelAngle's cache,
// model/wheel_angle.hpp): sin/cos(k 2 pi/16) depend on k only, so the cache never goes stale,
// whichever run a lane holds; a lane whose stage falls into another cell recomputes it.
struct LaneAngleCells {
  alignas(64) double k[max_lanes];  // grid index (NaN: none yet)
  alignas(64) double a[max_lanes], sin_a[max_lanes], cos_a[max_lanes];  // a = k 2 pi/16 [rad]
  LaneAngleCells() noexcept {
    for (int i = 0; i < max_lanes; ++i) {
      k[i] = std::numeric_limits<double>::quiet_NaN();
      a[i] = sin_a[i] = 0.0;
      cos_a[i] = 1.0;
    }
  }
  void refresh(std::size_t lane, double cell_k) noexcept;  // makes k[lane] = cell_k
};

// One trial step per lane: from x0 at t0 with step h, first stage k[1] given, on the locked
// flange branch of each lane. The sines and cosines of the left mass angle at the stage times
// t0 + c_i h (stages 2..7) are computed in the vectors with WheelAngle's operations.
// Writes stages k[2..7], the 5th-order result x1, the error estimate err and its norm
// err_mean_square, integrate::detail::error_mean_square's bits with the tolerances rtol and atol.
struct LaneBatch {
  int lanes = 0;  // lanes in use, 1..max_lanes
  alignas(64) double t0[max_lanes];
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n_state][max_lanes];
  alignas(64) double k[8][n_state][max_lanes];  // k[1] .. k[7]; k[0] unused
  LaneAngleCells cells;
  alignas(64) double flange_offset[max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[max_lanes];      // 1: a flange branch, 0: free
  // the rails of an irregular track (docs/model.md §28.5) at the trial's stages 2..7: lateral
  // position [m] and extra normal load m_w v^2 z_rail'' [N] of each rail (left, right);
  // rail_on: 1 in a lane on an irregular track (set_lane_rails), 0 on the ideal track
  alignas(64) double rail_y[6][2][max_lanes];
  alignas(64) double rail_dN[6][2][max_lanes];
  alignas(64) double rail_on[max_lanes];
  alignas(64) double x1[n_state][max_lanes];
  alignas(64) double err[n_state][max_lanes];
  alignas(64) double err_mean_square[max_lanes];  // mean square of err scaled by atol + rtol max(|x0|, |x1|) [-]
  double rtol = 0.0;  // relative tolerance of err_mean_square [-]
  double atol = 0.0;  // absolute tolerance of err_mean_square, in the units of each state component
};

void try_steps(const LaneConstants& c, LaneBatch& b);
// The same trial on the profiles' contact table (model/table_forces.hpp, docs/model.md §27:
// Vermeulen-Johnson's law, each lane's lookup on its own interval); every lane's run has a
// table (c.table), and the flange branch is not read (the table's flange has no dead band).
void try_table_steps(const LaneConstants& c, LaneBatch& b);

// The inputs of lane `lane`: the trial step (x0, t0 [s], h [s]) with first stage k1, on the
// flange branch `branch` (clearance delta [m]).
void set_lane_step(LaneBatch& b, int lane, const State& x0, const State& k1, double t0, double h,
                   FlangeBranch branch, double delta);

// The rails under lane `lane` at the stage times of its trial step (t0, h as set_lane_step
// got them), from m's irregularity; without one the lane is on the ideal track.
void set_lane_rails(LaneBatch& b, int lane, const Model& m, double t0, double h);
// The same into the columns of any batch of the rigid model: rail_y, rail_dN, rail_on as
// LaneBatch's (a vehicle's batch holds them per wheelset, lanes/vehicle_lane_step.hpp).
void set_rigid_lane_rails(double (&rail_y)[6][2][max_lanes], double (&rail_dN)[6][2][max_lanes],
                          double (&rail_on)[max_lanes], int lane, const Model& m, double t0, double h);

// Lane `lane` holds no run: its column keeps its last state and takes steps of size 0, so
// its stage times stay in one grid cell of the wheel angle (a column left with a step that
// crosses a cell would recompute a grid point's sin/cos at two stages of every trial).
inline void park_lane(LaneBatch& b, int lane) noexcept { b.h[lane] = 0.0; }

// One Dormand-Prince trial step of up to max_lanes runs of the track model (docs/model.md
// §17: the paper's lateral model on the Hertz loads of the vertical model over a lumped track;
// the ideal or an irregular track, round wheels, the paper's contact), each lane locked to its flange branch and
// its two contact branches as TrackWheelsetSystem::set_region locks the scalar run, with
// TrackWheelsetSystem's right-hand side (track_rhs_on) and DormandPrince54::try_step's
// operations in the same order. Writes stages k[2..7], the 5th-order result x1 and the error
// estimate err; the error's norm is the scalar path's (integrate::detail::error_mean_square
// on the lane's columns), computed by the caller.
inline constexpr int n_track_state = track_state_size;
struct TrackLaneBatch {
  int lanes = 0;  // lanes in use, 1..max_lanes
  alignas(64) double t0[max_lanes];
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n_track_state][max_lanes];
  alignas(64) double k[8][n_track_state][max_lanes];  // k[1] .. k[7]; k[0] unused
  LaneAngleCells cells;
  alignas(64) double flange_offset[max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[max_lanes];      // 1: a flange branch, 0: free
  alignas(64) double in_contact[2][max_lanes];  // 1: wheel j on its Hertz contact, 0: lifted
  // the rails of an irregular track (docs/model.md §28.5) at the trial's stages 2..7: lateral
  // position [m] and height [m] of each rail (left, right); rail_on: 1 in a lane on an
  // irregular track (set_track_lane_rails), 0 on the ideal track
  alignas(64) double rail_y[6][2][max_lanes];
  alignas(64) double rail_z[6][2][max_lanes];
  alignas(64) double rail_on[max_lanes];
  alignas(64) double x1[n_track_state][max_lanes];
  alignas(64) double err[n_track_state][max_lanes];
};

void try_track_steps(const LaneConstants& c, TrackLaneBatch& b);
// try_track_steps on each lane's contact table (LaneConstants::table): Vermeulen-Johnson's law
// without spin (model/table_forces.hpp) on the track model's Hertz loads.
void try_table_track_steps(const LaneConstants& c, TrackLaneBatch& b);

// The inputs of lane `lane` of a track-model batch: the trial step (x0, t0 [s], h [s]) with
// first stage k1, on the flange branch `branch` (clearance delta [m]) and the contact
// branches in_contact (left, right).
void set_track_lane_step(TrackLaneBatch& b, int lane, const TrackState& x0, const TrackState& k1, double t0, double h,
                         FlangeBranch branch, double delta, bool in_contact_left, bool in_contact_right);
inline void park_lane(TrackLaneBatch& b, int lane) noexcept { b.h[lane] = 0.0; }

// The rails under lane `lane` of a track-model batch at the stage times of its trial step, as
// set_lane_rails: their lateral positions and heights, from m's irregularity.
void set_track_lane_rails(TrackLaneBatch& b, int lane, const Model& m, double t0, double h);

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
