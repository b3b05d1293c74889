// The safety-envelope accumulator (analysis/safety_envelope.hpp) against a hand-computed
// sequence of step ends and outputs.
#include <gtest/gtest.h>

#include "wheelset/analysis/safety_envelope.hpp"

using namespace wheelset;

namespace {

Outputs outputs(double yq_l, double yq_r, double sum_y, bool lift_l = false, bool lift_r = false) {
  Outputs o{};
  o.YQ[0] = yq_l;
  o.YQ[1] = yq_r;
  o.SumY = sum_y;
  o.lifted[0] = lift_l;
  o.lifted[1] = lift_r;
  return o;
}

}  // namespace

TEST(SafetyEnvelope, HandComputedSequence) {
  // delta = 1 mm; step ends at t = 0.1, 0.2, 0.3, 0.4 s with y = 0.5, -1.5, -2.0, 0.25 mm
  SafetyEnvelopeAccumulator acc(1e-3);
  const double t[] = {0.0, 0.1, 0.2, 0.3, 0.4};
  const double y[] = {0.0, 0.5e-3, -1.5e-3, -2.0e-3, 0.25e-3};
  const Outputs o[] = {outputs(0, 0, 0), outputs(0.1, -0.2, 1e3), outputs(-0.6, 0.3, -4e3),
                       outputs(0.2, 0.4, 2e3, false, true), outputs(0.0, 0.0, 0.0, true, false)};
  for (int i = 1; i < 5; ++i) {
    acc.add_step_end(t[i - 1], t[i], y[i]);
    acc.add_outputs(t[i], o[i]);
  }
  const SafetyEnvelope e = acc.envelope(0.4);
  EXPECT_EQ(e.max_abs_y, 2.0e-3);
  // contact indicator at the ends: 0, 0, 1, 1, 0 -> trapezoids 0, 0.05, 0.1, 0.05
  EXPECT_NEAR(acc.flange_time(), 0.2, 1e-15);
  EXPECT_NEAR(e.flange_contact_fraction, 0.5, 1e-15);
  EXPECT_EQ(e.max_YQ, 0.6);
  EXPECT_EQ(e.max_SumY, 4e3);
  EXPECT_TRUE(e.wheel_lift);
  EXPECT_EQ(e.wheel_lift_time, 0.3);  // the first lift, not the later one
}

TEST(SafetyEnvelope, StepsOnOneBranchAndDisplacements) {
  SafetyEnvelopeAccumulator acc(1e-3);
  acc.add_step_on_branch(0.0, 0.25, 0.9e-3);   // free
  acc.add_step_on_branch(0.25, 0.5, -1.2e-3);  // in contact
  acc.add_step_on_branch(0.5, 1.0, 1.1e-3);    // in contact
  acc.add_displacement(-3e-3);
  acc.add_displacement(2e-3);
  const SafetyEnvelope e = acc.envelope(1.0);
  EXPECT_EQ(acc.flange_time(), 0.75);
  EXPECT_EQ(e.flange_contact_fraction, 0.75);
  EXPECT_EQ(acc.envelope(0.0).flange_contact_fraction, 0.0);
  EXPECT_EQ(e.max_abs_y, 3e-3);
  EXPECT_FALSE(e.wheel_lift);
  EXPECT_EQ(e.wheel_lift_time, -1.0);
}

TEST(SafetyEnvelope, ContinuesAnEnvelopeAndLiftsFromNormalLoads) {
  SafetyEnvelope start;
  start.max_abs_y = 5e-3;
  SafetyEnvelopeAccumulator acc(1e-3, start);
  acc.add_displacement(1e-3);
  acc.add_normal_loads(0.5, {1.0, 2.0});
  EXPECT_FALSE(acc.wheel_lift());
  acc.add_normal_loads(0.75, {1.0, 0.0});  // N = 0 counts as lifted
  EXPECT_EQ(acc.max_abs_y(), 5e-3);
  EXPECT_TRUE(acc.wheel_lift());
  EXPECT_EQ(acc.envelope(1.0).wheel_lift_time, 0.75);
}

TEST(SafetyEnvelope, NormalLoadsMatchTheForces) {
  Parameters p;
  p.e_L = 2e-3;
  p.e_R = 1e-3;
  p.beta = 2.0;
  p.sigma_L = 0.4;
  const Model m = make_model(p, 60.0);
  for (double t : {0.0, 0.013, 0.27}) {
    const Outputs o = evaluate_outputs(m, State::Zero(), t);
    const auto N = normal_loads(m, t);
    EXPECT_EQ(N[0], o.N[0]);
    EXPECT_EQ(N[1], o.N[1]);
  }
}
