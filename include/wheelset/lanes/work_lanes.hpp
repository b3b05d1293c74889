#pragma once
// One Dormand-Prince trial step of up to max_lanes runs of the wheelset with its frictional
// work (wear/frictional_work_system.hpp: the paper's model, docs/model.md §3-7, and the two
// work integrals W_L, W_R of §8) at once, in the SIMD vectors of lanes/lane_step.hpp, on
// round or worn wheels. A worn wheel's radius is the periodic spline of its segment radii at
// the contact angle (§3): the lanes evaluate WheelProfile::radius_at's operations in the
// vectors, each lane's four spline values gathered from its own wheels, so a lane's stages
// equal DormandPrince54::try_step with FrictionalWorkSystem's right-hand side bit for bit
// (the paper's contact, no spin, the ideal track, the flange branch locked).

#include "wheelset/lanes/lane_step.hpp"

namespace wheelset::lanes {

inline constexpr int n_work_state = state_size + 2;  // [x, y, psi, xdot, ydot, psidot, W_L, W_R]

// Inputs and outputs as LaneBatch's, on the 8 components of the work state. The error's norm
// is the scalar path's (integrate::detail::error_mean_square on the lane's columns), computed
// by the caller, as for the track model's batch.
struct WorkLaneBatch {
  int lanes = 0;  // lanes in use, 1..max_lanes
  alignas(64) double t0[max_lanes];
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n_work_state][max_lanes];
  alignas(64) double k[8][n_work_state][max_lanes];  // k[1] .. k[7]; k[0] unused
  LaneAngleCells cells;
  alignas(64) double flange_offset[max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[max_lanes];      // 1: a flange branch, 0: free
  // each lane's wheels (docs/model.md §3): a worn wheel's segment radii and its spline's
  // curvatures (null on a round wheel), its segment count and n / 2 pi; the radius of a round
  // wheel (rbar on round wheels, the wheel's mean beside a worn one); Delta r0 / 2 [m]
  const double* segment_radius[2][max_lanes];
  const double* segment_curvature[2][max_lanes];
  alignas(64) double segments[2][max_lanes];
  alignas(64) double inv_alpha[2][max_lanes];   // [1/rad]
  alignas(64) double round_radius[2][max_lanes];
  alignas(64) double half_radius_difference[max_lanes];
  alignas(64) double speed[max_lanes];          // Model::v [m/s], for the frictional power
  alignas(64) double x1[n_work_state][max_lanes];
  alignas(64) double err[n_work_state][max_lanes];
};

void try_work_steps(const LaneConstants& c, WorkLaneBatch& b);

// The trial step of lane `lane` (x0 at t0 [s], step h [s], first stage k1) on the flange
// branch `branch` of model m, with m's rolling radii at the trial's stage times.
void set_work_lane_step(WorkLaneBatch& b, int lane, const Model& m, const double* x0, const double* k1, double t0,
                        double h, FlangeBranch branch);

// A lane without a run: a zero step on round wheels (the finished run's profiles may be gone).
inline void park_lane(WorkLaneBatch& b, int lane) noexcept {
  b.h[lane] = 0.0;
  for (int j = 0; j < 2; ++j) b.segment_radius[j][lane] = b.segment_curvature[j][lane] = nullptr;
}

}  // namespace wheelset::lanes
