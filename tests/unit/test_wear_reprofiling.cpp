// Reprofiling cycles (docs/model.md §19): the first turning comes exactly where a run without
// reprofiling stops at its limit; a turned wheelset is round and both wheels equal; the
// cycles repeat (after a turning the wheels start round again, only a few micrometres
// smaller); worn + machined mass equals the mass removed from the profiles; the run ends at
// the wheel's life, the radius-loss limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/reprofiling.hpp"
#include "wheelset/wear/wear_loop.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

// the paper's egg case (docs/wear.md §7) with limits small enough for a few cycles
Scenario egg_cycles(bool reprofile) {
  return input::parse_scenario(std::string("[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n"
                                    "[integrator]\nrtol = 1e-9\natol = 1e-13\n"
                                    "[wear]\ndistance = \"1000000 km\"\nmax_depth_per_step = \"1 um\"\n"
                                    "limit_oor = \"8 um\"\nlimit_radius_loss = \"40 um\"\nmachining_allowance = \"3 um\"\n"
                                    "reprofile = ") +
                            (reprofile ? "true" : "false") + "\n",
                        "cycles.toml");
}

WearState run(const Scenario& s) {
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  return st;
}

}  // namespace

TEST(ReprofilingCycles, TurnsAtTheLimitKeepsTheMassBookkeepingAndEndsAtTheLife) {
  const Scenario s = egg_cycles(true);
  const WearState st = run(s);
  ASSERT_EQ(st.status, SimulationStatus::Ok);
  EXPECT_EQ(st.end, WearEnd::LimitRadiusLoss);
  ASSERT_GE(st.reprofilings.size(), 3u);

  // up to the first turning the run is the run without reprofiling: the first turning
  // is exactly where that one stops at limit_oor
  const WearState plain = run(egg_cycles(false));
  EXPECT_EQ(plain.end, WearEnd::LimitOor);
  EXPECT_EQ(st.reprofilings.front().distance, plain.limit_distance);
  EXPECT_EQ(st.reprofilings.front().worn_mass[0], plain.worn_mass[0]);

  // the wheels leave the lathe round and equal, the cut below the smallest radius by the
  // allowance; so every cycle starts from the same shape and the intervals repeat. They
  // differ only through the radius, ~11 um (2.4e-5 of r0) smaller per cycle, and the
  // carried dynamic state (measured: 1e-4 per cycle); 1e-3 allows that over the cycles.
  double distance = 0.0;
  for (const Reprofiling& r : st.reprofilings) {
    EXPECT_EQ(r.trigger, WearEnd::LimitOor);
    distance += r.interval;
    EXPECT_NEAR(r.distance, distance, 1e-9 * r.distance);
    EXPECT_NEAR(r.interval, st.reprofilings.front().interval, 1e-3 * st.reprofilings.front().interval);
    // the cut takes off more than the allowance on every segment: machined >= allowance
    // times all segments' mass per radius
    for (int j = 0; j < 2; ++j)
      EXPECT_GE(r.machined_mass[j], s.wear.machining_allowance * s.parameters.n_seg *
                                        segment_mass_per_radius(s.parameters) * (1.0 - 1e-12));
  }
  const double last_cut = st.reprofilings.back().radius_after;
  for (int j = 0; j < 2; ++j)
    for (double r : st.radius[static_cast<std::size_t>(j)]) EXPECT_LT(r, last_cut);

  // mass bookkeeping: worn (k_w x work, docs/model.md §8) + machined = the mass removed from
  // the profiles, rho T x the radius removed, summed over the segments. The radii are
  // 0.457 m and the removed sum ~60 x 40 um, so round-off is ~1e-16 x 0.457 x sqrt(steps)
  // per segment over 2.4e-3 m: below 1e-12 of the total.
  for (int j = 0; j < 2; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    double removed = 0.0;
    for (std::size_t k = 0; k < st.radius[jj].size(); ++k) removed += st.initial_radius[jj][k] - st.radius[jj][k];
    const double removed_mass = segment_mass_per_radius(s.parameters) * removed;
    EXPECT_NEAR(st.worn_mass[j] + st.machined_mass[j], removed_mass, 1e-12 * removed_mass) << "wheel " << j;
    double worn = 0.0, machined = 0.0;
    for (const Reprofiling& r : st.reprofilings) worn += r.worn_mass[j], machined += r.machined_mass[j];
    EXPECT_EQ(machined, st.machined_mass[j]);
    EXPECT_LT(worn, st.worn_mass[j]);  // the wear since the last turning is not in a row
  }

  // the life ends when the mean radius loss reaches the limit within a step (then it equals
  // the limit) or when the next cut would take it there (then the cut is not made)
  const double loss = limit_measure(WearEnd::LimitRadiusLoss, st.initial_radius, st.radius);
  EXPECT_LE(loss, s.wear.limits.radius_loss * (1.0 + 1e-9));
  const std::array<std::vector<double>, 2> cut = {
      std::vector<double>(st.radius[0].size(), reprofiled_radius(st.radius, s.wear.machining_allowance)),
      std::vector<double>(st.radius[1].size(), reprofiled_radius(st.radius, s.wear.machining_allowance))};
  EXPECT_TRUE(std::abs(loss - s.wear.limits.radius_loss) < 1e-9 * s.wear.limits.radius_loss ||
              limit_measure(WearEnd::LimitRadiusLoss, st.initial_radius, cut) >= s.wear.limits.radius_loss);
}
