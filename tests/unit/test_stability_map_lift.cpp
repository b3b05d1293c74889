// The stability map above the wheel-lift limit (docs/stability.md §5, "Cells above the
// wheel-lift limit"): the cells of the paper study's Fig. 5 grid in 100-200 m/s and
// 1.4-3 mm, where single cells used to be classed "hunting" or "bistable" among stable
// ones. Re-run with a 20 s window at rtol 1e-10 and with Lyapunov exponents, those cells
// are forced periodic responses (largest exponent about -7 to -8 1/s, stroboscopic
// spread below 1 um without growth); here the map's own settings must class them so.
// A lift point's class does not depend on the tolerance its lift times are resolved to.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <tuple>
#include <vector>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/lyapunov.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {
namespace {

// The Fig. 5 grid of `wheelset paper` (paper/fig5_map.cpp): 60 speeds from 25 m/s
// to 1.3 v_cr, 31 GPEs 0-3 mm, beta = 45 deg, settle 3 s and window 1.5 s.
struct PaperGrid {
  std::vector<double> speeds, gpes;
  sweeps::MapOptions o;
};
PaperGrid paper_grid() {
  PaperGrid g;
  const double v_cr = linear_critical_speed(Parameters{}, 1.0, 1000.0, 400, 1e-4).v_cr;
  for (int i = 0; i < 60; ++i) g.speeds.push_back(25.0 + (1.3 * v_cr - 25.0) * i / 59);
  for (int j = 0; j < 31; ++j) g.gpes.push_back(3e-3 * j / 30);
  g.o.beta = 45.0 * std::numbers::pi / 180.0;
  g.o.attractor.settle = 3.0;
  g.o.attractor.window = 1.5;
  return g;
}

// Cells where the map used to find isolated hunting/bistable classes (speed index, GPE index).
const int odd_cells[][2] = {{21, 27}, {22, 27}, {25, 24}, {27, 26}, {27, 27}, {29, 19}, {30, 21}, {31, 18}};

TEST(StabilityMapLift, CellsAboveTheLiftLimitAreForcedResponses) {
  const PaperGrid g = paper_grid();
  for (const auto& c : odd_cells) {
    const double v = g.speeds[static_cast<std::size_t>(c[0])], e = g.gpes[static_cast<std::size_t>(c[1])];
    Parameters p;
    p.e_L = p.e_R = e;
    p.beta = g.o.beta;
    const AttractorResult rest = run_attractor(make_model(p, v), rest_state(), g.o.attractor);
    const AttractorResult hunt = run_attractor(make_model(p, v), hunting_state(p, g.o.hunting_y0), g.o.attractor);
    std::printf("v = %.2f m/s, e = %.1f mm: from rest: spread early %.3g m, late %.3g m, max|y| early %.3g late %.3g m; "
                "from hunting: spread early %.3g m, late %.3g m, max|y| early %.3g late %.3g m\n",
                v, e * 1e3, rest.spread_early, rest.spread_late, rest.max_abs_y_early, rest.max_abs_y_late,
                hunt.spread_early, hunt.spread_late, hunt.max_abs_y_early, hunt.max_abs_y_late);
    const sweeps::MapPoint q = sweeps::classify_point(Parameters{}, v, e, g.o);
    EXPECT_EQ(q.map_class, sweeps::MapClass::stable) << "v = " << v << " m/s, e = " << e * 1e3 << " mm";
    EXPECT_TRUE(q.flag_lift);
    EXPECT_FALSE(q.admissible);
  }
}

// A point that lifts both wheels once per revolution (220 m/s, 1 mm, beta = 45 deg, the
// map's default run settings): its steps land on the lift times (docs/model.md §25); its
// class and flags are those of the same point at a 100 times tighter tolerance, and its
// largest offset agrees to a tolerance far above the integration error (1e-8 relative, the
// rtol: the offset is a maximum over steps that differ between the two tolerances, so the
// bound is 1e-4 relative, the size of a step's interpolation error of the maximum).
TEST(StabilityMapLift, LiftPointClassedAsAtATightTolerance) {
  sweeps::MapOptions o;
  o.beta = std::numbers::pi / 4;
  sweeps::MapOptions tight = o;
  tight.attractor.flow.rtol *= 1e-2;
  tight.attractor.flow.atol *= 1e-2;
  const sweeps::MapPoint a = sweeps::classify_point(Parameters{}, 220.0, 1e-3, o);
  const sweeps::MapPoint b = sweeps::classify_point(Parameters{}, 220.0, 1e-3, tight);
  ASSERT_TRUE(a.flag_lift);
  auto class_and_flags = [](const sweeps::MapPoint& q) {
    return std::make_tuple(q.map_class, q.from_rest.wheel_lift, q.from_hunting_state.wheel_lift, q.hunting_from_hunting_state, q.flag_YQ, q.flag_SumY, q.flag_lift, q.admissible);
  };
  EXPECT_EQ(class_and_flags(a), class_and_flags(b));
  EXPECT_NEAR(a.from_rest.max_abs_y, b.from_rest.max_abs_y, 1e-4 * b.from_rest.max_abs_y);
  EXPECT_NEAR(a.from_hunting_state.max_abs_y, b.from_hunting_state.max_abs_y, 1e-4 * b.from_hunting_state.max_abs_y);
}

}  // namespace
}  // namespace wheelset
