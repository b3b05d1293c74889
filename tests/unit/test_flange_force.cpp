// Flange contact law (docs/model.md §6).
#include <gtest/gtest.h>

#include "wheelset/model/contact/flange_force.hpp"
#include "wheelset/model/parameters.hpp"

using namespace wheelset;

TEST(FlangeForce, DeadBandAndLinearSpring) {
  const Parameters p;
  EXPECT_EQ(flange_force(0.0, p.k0, p.delta), 0.0);
  EXPECT_EQ(flange_force(0.999 * p.delta, p.k0, p.delta), 0.0);
  EXPECT_EQ(flange_force(-0.999 * p.delta, p.k0, p.delta), 0.0);
  // y - delta carries the round-off of delta (~1e-18 m), hence 1e-12 relative
  EXPECT_NEAR(flange_force(p.delta + 1e-3, p.k0, p.delta), -p.k0 * 1e-3, 1e-12 * p.k0 * 1e-3);
  EXPECT_NEAR(flange_force(-p.delta - 2e-3, p.k0, p.delta), p.k0 * 2e-3, 1e-12 * p.k0 * 2e-3);
  // 14.6 MN/m over 1 mm of penetration is 14.6 kN
  EXPECT_NEAR(flange_force(p.delta + 1e-3, p.k0, p.delta), -14.6e3, 1e-6);
}

TEST(FlangeForce, ContinuousAtTheClearanceAndOdd) {
  const Parameters p;
  for (double s : {+1.0, -1.0}) {
    EXPECT_NEAR(flange_force(s * (p.delta + 1e-12), p.k0, p.delta), 0.0, p.k0 * 2e-12);
    EXPECT_EQ(flange_force(s * p.delta, p.k0, p.delta), 0.0);
  }
  for (double y : {0.0, 0.005, 0.0091, 0.01, 0.02})
    EXPECT_EQ(flange_force(-y, p.k0, p.delta), -flange_force(y, p.k0, p.delta));
}

TEST(FlangeForce, BranchesExtendSmoothly) {
  const Parameters p;
  EXPECT_EQ(flange_branch(0.01, p.delta), FlangeBranch::Left);
  EXPECT_EQ(flange_branch(-0.01, p.delta), FlangeBranch::Right);
  EXPECT_EQ(flange_branch(0.0, p.delta), FlangeBranch::Free);
  // the locked Left branch evaluated just inside the clearance is the linear extension
  EXPECT_NEAR(flange_force(p.delta - 1e-4, p.k0, p.delta, FlangeBranch::Left), p.k0 * 1e-4, 1e-10 * p.k0 * 1e-4);
  EXPECT_EQ(flange_force(p.delta + 1e-4, p.k0, p.delta, FlangeBranch::Free), 0.0);
}
