#include "wheelset/analysis/bifurcation.hpp"

#include <cmath>

#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

std::vector<SweepPoint> speed_sweep(const Parameters& p, const std::vector<double>& speeds, bool down,
                                    const State& x_start, const AttractorOptions& o,
                                    const std::function<void(std::size_t)>& progress, bool reseed) {
  std::vector<SweepPoint> out;
  out.reserve(speeds.size());
  State x = x_start;
  for (double v : speeds) {
    SweepPoint sp;
    sp.speed = v;
    sp.down = down;
    sp.attractor = run_attractor(make_model(p, v), x, o);
    if (sp.attractor.stopped) break;
    // a derailed or blown-up run restarts the next speed from the initial state
    x = (sp.attractor.derailed || sp.attractor.blow_up) ? x_start : sp.attractor.end_state;
    if (reseed && std::abs(x[Y]) < std::abs(x_start[Y]) && sp.attractor.envelope.max_abs_y < std::abs(x_start[Y]))
      x[Y] += x_start[Y];
    out.push_back(std::move(sp));
    if (progress) progress(out.size());
  }
  return out;
}

}  // namespace wheelset
