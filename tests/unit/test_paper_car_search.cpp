// The car stage of `wheelset paper` (paper/car.cpp) finds the tolerance over every phase of
// every wheel (docs/model.md §29.10) with fewer points than sweeps::vehicle_gpe_tolerance:
// a candidate admissible at the smallest limit found so far is not bisected. Under §16.1's
// monotonicity that is the same e_tol, next_gpe and criterion; here both searches run on the
// same candidates and are compared bit for bit, so a skipped candidate that would have lowered
// the tolerance fails the test.
#include <gtest/gtest.h>

#include <vector>

#include "paper/stages.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"

using namespace wheelset;

TEST(PaperCarSearch, SameToleranceAsBisectingEveryCandidate) {
  // §2's wheelsets in the default bogie at 100 m/s (0.86 of its v_cr, 116.2 m/s, §29.8), where
  // e = 0 is admissible and the candidates' limits differ (lift near 2.7 mm, one wheelset alone
  // hunting near 1 mm: §29.10); short runs and a coarse resolution keep it to seconds.
  Parameters p;
  p.vehicle.vehicle = Vehicle::bogie;
  sweeps::ToleranceOptions o;
  o.point.attractor.settle = 1.0;
  o.point.attractor.window = 0.5;
  o.point.threads = 2;
  o.gpe_max = 3e-3;
  o.gpe_resolution = 1e-4;
  o.beta_points = 2;
  o.speeds = {100.0};
  const std::vector<sweeps::VehicleToleranceResult> full = sweeps::vehicle_gpe_tolerance(p, o, paper::car_probe_gpe);
  ASSERT_EQ(full.size(), 1u);
  ASSERT_TRUE(full[0].any);
  // the same candidates as vehicle_gpe_tolerance builds them
  const sweeps::SingleWheelResponses resp = sweeps::single_wheel_responses(p, 100.0, o.point, paper::car_probe_gpe);
  std::vector<sweeps::WheelPhases> candidates = sweeps::worst_phase_candidates(resp);
  for (sweeps::WheelPhases& w : sweeps::same_phase_candidates(2, o.beta_points)) candidates.push_back(std::move(w));
  ASSERT_EQ(candidates.size(), full[0].candidates.size());
  int checks = 0;
  const sweeps::VehicleToleranceResult fast = paper::min_over_candidates(p, 100.0, candidates, o, checks);
  std::printf("e_tol %.9e (%s), points %d against %d, %d checks\n", fast.e_tol, to_string(fast.limited_by),
              fast.points, full[0].points - 1, checks);
  EXPECT_EQ(fast.e_tol, full[0].e_tol);
  EXPECT_EQ(fast.next_gpe, full[0].next_gpe);
  EXPECT_EQ(fast.limited_by, full[0].limited_by);
  // the limits differ between candidates here, so some are skipped: fewer points
  EXPECT_LT(fast.points, full[0].points - 1);
  EXPECT_GT(checks, 0);
}
