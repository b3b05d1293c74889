#pragma once
// Brute-force bifurcation diagram (docs/model.md §10): a sweep over speed in which each
// speed starts from the previous speed's end state (the attractor is followed, as on a test
// rig), recording the max |y| and the Poincare section points of the attractor reached:
// the plane ydot = 0, y > 0 for e = 0, stroboscopic at the rotation period for e != 0.
// The continuation branch (analysis/continuation.hpp) adds the unstable cycles.

#include <functional>
#include <string>
#include <vector>

#include "wheelset/analysis/attractor.hpp"

namespace wheelset {

struct SweepPoint {
  double speed = 0.0;              // [m/s]
  bool down = false;               // direction of the sweep that produced it
  AttractorResult attractor;       // statistics and section points over the window
  const std::vector<SectionPoint>& section(bool forced) const {
    return forced ? attractor.strobe : attractor.plane;
  }
};

// Sweeps the given speeds in the given order. The first speed starts from x_start; each
// later one from the end state of the one before. With reseed, a motion that has decayed
// below the lateral offset of x_start gets that offset added again before the next speed
// (a real track always disturbs the wheelset; without it an up-sweep that has settled on
// the exact equilibrium would stay there above v_cr). A speed whose run was stopped
// (o.stop) ends the sweep and is not returned.
std::vector<SweepPoint> speed_sweep(const Parameters& p, const std::vector<double>& speeds, bool down,
                                    const State& x_start, const AttractorOptions& o,
                                    const std::function<void(std::size_t)>& progress = {}, bool reseed = false);

}  // namespace wheelset
