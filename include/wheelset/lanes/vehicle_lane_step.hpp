#pragma once
// One Dormand-Prince trial step of up to max_lanes independent runs of a bogie or a car
// (docs/model.md §29: each wheelset the paper's model on the cone or its contact table, rigid
// vertical, round wheels, the ideal or an irregular track, §29.12; the frames and the body on
// their suspensions) at once, in the SIMD
// vectors of lanes/lane_step.hpp: VehicleSystem's right-hand side (model/vehicle/system.hpp)
// and DormandPrince54::try_step instantiated with the lanes' number type, each lane locked to
// its wheelsets' flange branches, bit for bit with the scalar path. Structures of arrays,
// lane index last; the error's norm is the scalar path's, computed by the caller.

#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/model/vehicle/vehicle_model.hpp"

namespace wheelset::lanes {

// The constants of each lane's VehicleModel that the right-hand side reads (§29.3): every
// wheelset's Model in its own LaneConstants, the frames' and the body's under
// VehicleModel's names.
template <int N>
struct VehicleLaneConstants {
  LaneConstants wheelset[N];
  alignas(64) double a_b[max_lanes], h_p[max_lanes], h_fs[max_lanes], k_spsi[max_lanes], c_spsi[max_lanes];  // bogie
  alignas(64) double h_cs[max_lanes], l_c[max_lanes];                                                       // car
  alignas(64) double inv_m_f[max_lanes], inv_I_fz[max_lanes], inv_I_fx[max_lanes];
  alignas(64) double inv_m_c[max_lanes], inv_I_cz[max_lanes], inv_I_cx[max_lanes];
  alignas(64) double primary_roll_stiffness[max_lanes], primary_roll_damping[max_lanes];
  alignas(64) double two_k_sy[max_lanes], two_c_sy[max_lanes];
  alignas(64) double secondary_roll_stiffness[max_lanes], secondary_roll_damping[max_lanes];
};

// Copies the constants of vehicle vm (N wheelsets) into lane `lane`.
template <int N>
void set_lane_model(VehicleLaneConstants<N>& c, int lane, const VehicleModel& vm);

// One trial step per lane: from x0 at t0 with step h, first stage k[1] given, each wheelset
// on its locked flange branch. Writes stages k[2..7], the 5th-order result x1 and the error
// estimate err.
template <int N>
struct VehicleLaneBatch {
  static constexpr int n = VehicleLayout<N>::size;
  int lanes = 0;  // lanes in use, 1..max_lanes
  bool table = false;  // every wheelset on its profiles' contact table (c.wheelset[i].table)
  alignas(64) double t0[max_lanes];
  alignas(64) double h[max_lanes];
  alignas(64) double x0[n][max_lanes];
  alignas(64) double k[8][n][max_lanes];  // k[1] .. k[7]; k[0] unused
  LaneAngleCells cells[N];                // each wheelset's wheel angle
  alignas(64) double flange_offset[N][max_lanes];  // delta on the left branch, -delta on the right [m]
  alignas(64) double flange_on[N][max_lanes];      // 1: a flange branch, 0: free
  // each wheelset's rails on an irregular track at the trial's stages 2..7, read at its own
  // distance along the track (docs/model.md §28.5, §29.12), as LaneBatch's rail_y, rail_dN, rail_on
  alignas(64) double rail_y[N][6][2][max_lanes];
  alignas(64) double rail_dN[N][6][2][max_lanes];
  alignas(64) double rail_on[N][max_lanes];
  alignas(64) double x1[n][max_lanes];
  alignas(64) double err[n][max_lanes];
};

void try_vehicle_steps(const VehicleLaneConstants<2>& c, VehicleLaneBatch<2>& b);
void try_vehicle_steps(const VehicleLaneConstants<4>& c, VehicleLaneBatch<4>& b);

// The inputs of lane `lane`: the trial step (x0, t0 [s], h [s]) with first stage k1, on the
// flange branches of sys (locked, VehicleSystem::set_region), and each wheelset's rails at the
// stage times from its model's irregularity (lanes::set_rigid_lane_rails).
template <int N>
void set_vehicle_lane_step(VehicleLaneBatch<N>& b, int lane, const typename VehicleSystem<N>::state_type& x0,
                           const typename VehicleSystem<N>::state_type& k1, double t0, double h,
                           const VehicleSystem<N>& sys);
template <int N>
inline void park_lane(VehicleLaneBatch<N>& b, int lane) noexcept {
  b.h[lane] = 0.0;
}

// Defined in src/lanes/vehicle_lanes.cpp for the bogie and the car.
extern template void set_lane_model<2>(VehicleLaneConstants<2>&, int, const VehicleModel&);
extern template void set_lane_model<4>(VehicleLaneConstants<4>&, int, const VehicleModel&);
extern template void set_vehicle_lane_step<2>(VehicleLaneBatch<2>&, int, const VehicleSystem<2>::state_type&,
                                              const VehicleSystem<2>::state_type&, double, double,
                                              const VehicleSystem<2>&);
extern template void set_vehicle_lane_step<4>(VehicleLaneBatch<4>&, int, const VehicleSystem<4>::state_type&,
                                              const VehicleSystem<4>::state_type&, double, double,
                                              const VehicleSystem<4>&);

}  // namespace wheelset::lanes
