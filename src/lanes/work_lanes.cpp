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
  // the stage times of integrate::dormand_prince_trial, computed as it computes them, and the
  // radii the scalar right-hand side reads there (docs/model.md §3)
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  const double t[6] = {t0 + c2 * h, t0 + c3 * h, t0 + c4 * h, t0 + c5 * h, t0 + h, t0 + h};
  for (int k = 0; k < 6; ++k) {
    const std::array<double, 2> R = centred_radii(m, t[k]);
    b.radius[k][LEFT][lane] = R[LEFT];
    b.radius[k][RIGHT][lane] = R[RIGHT];
  }
}

}  // namespace wheelset::lanes
