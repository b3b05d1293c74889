#pragma once
// One Dormand-Prince trial step of up to max_lanes integrations of the variational equations
// (analysis/variational.hpp: the state, its sensitivity Phi = dx/dx0 and s = dx/dv, 48
// components; docs/model.md §7 and §10) at once, in the SIMD vectors of lanes/lane_step.hpp:
// the shooting and continuation's flow maps of several runs (docs/stability.md §3). The
// right-hand side is variational_rhs_on, the scalar path's template, on the paper's contact
// (no spin, round wheels, the ideal track), each lane locked to its flange branch as
// VariationalSystem::set_region locks the scalar run, so a lane's stages equal
// DormandPrince54::try_step with VariationalSystem bit for bit. The error's norm is the scalar
// path's (integrate::detail::error_mean_square on the lane's columns), computed by the caller.

#include "wheelset/analysis/variational.hpp"
#include "wheelset/lanes/lane_step.hpp"

namespace wheelset::lanes {

inline constexpr int n_variational_state = variational_size;

struct VariationalLaneBatch {
  int lanes = 0;            // lanes in use, 1..max_lanes
  bool with_speed = true;   // every lane integrates s = dx/dv (VariationalSystem's with_speed)
  alignas(64) double t0[max_lanes];
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n_variational_state][max_lanes];
  alignas(64) double k[8][n_variational_state][max_lanes];  // k[1] .. k[7]; k[0] unused
  alignas(64) double flange_offset[max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[max_lanes];      // 1: a flange branch, 0: free
  alignas(64) double x1[n_variational_state][max_lanes];
  alignas(64) double err[n_variational_state][max_lanes];
};

void try_variational_steps(const LaneConstants& c, VariationalLaneBatch& b);

// The trial step of lane `lane`: from z0 at t0 [s] with step h [s] and first stage k1, on the
// flange branch `branch` (clearance delta [m]).
void set_variational_lane_step(VariationalLaneBatch& b, int lane, const double* z0, const double* k1, double t0,
                               double h, FlangeBranch branch, double delta);

inline void park_lane(VariationalLaneBatch& b, int lane) noexcept { b.h[lane] = 0.0; }

}  // namespace wheelset::lanes
