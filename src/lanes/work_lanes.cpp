#include "wheelset/lanes/work_lanes.hpp"

#include "wheelset/model/equations_of_motion.hpp"

namespace wheelset::lanes {

void set_work_lane_step(WorkLaneBatch& b, int lane, const Model& m, const double* x0, const double* k1, double t0,
                        double h, FlangeBranch branch) {
  b.t0[lane] = t0;
  b.h[lane] = h;
  for (int r = 0; r < n_work_state; ++r) {
    b.x0[r][lane] = x0[r];
    b.k[1][r][lane] = k1[r];
  }
  b.flange_on[lane] = branch == FlangeBranch::Free ? 0.0 : 1.0;
  b.flange_offset[lane] = branch == FlangeBranch::Left ? m.p.delta : (branch == FlangeBranch::Right ? -m.p.delta : 0.0);
  b.speed[lane] = m.v;
  // the wheels the kernel's spline reads (WheelProfile::radius_at, centred_radii: docs/model.md §3)
  b.half_radius_difference[lane] = m.half_radius_difference;
  for (int j = 0; j < 2; ++j) {
    const WheelProfile& w = m.profile[j];
    const bool worn = !m.round_wheels && !w.is_round();
    b.segment_radius[j][lane] = worn ? w.segment_radii().data() : nullptr;
    b.segment_curvature[j][lane] = worn ? w.segment_curvatures().data() : nullptr;
    b.segments[j][lane] = worn ? static_cast<double>(w.segments()) : 1.0;
    b.inv_alpha[j][lane] = worn ? w.inverse_segment_angle() : 0.0;
    b.round_radius[j][lane] = m.round_wheels ? m.rbar : w.mean_radius();
  }
}

}  // namespace wheelset::lanes
