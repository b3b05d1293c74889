// Analytic Jacobian of the right-hand side (model/jacobian.hpp) against central finite
// differences of rhs() (docs/model.md §3-7), at the centred equilibrium and at generic
// states covering every branch of the creep law (linear-cubic, saturated, lifted wheel),
// both flange branches and the unbalance terms; and the speed derivative df/dv.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "wheelset/model/jacobian.hpp"
#include "wheelset/model/wheelset_model.hpp"

using namespace wheelset;

namespace {

// Finite-difference steps per state component (m, m, rad, m/s, m/s, rad/s).
// At generic states h_j = 1e-6 * (1e-3, 1e-3, 1e-3, 0.1, 0.1, 0.1) keeps both the truncation
// error O(h^2 f''') and the round-off eps |f| / h below 1e-7 of the entries.
// At zero creepage two effects meet. The creep law is C1 but not C2 there (its cubic form
// contains |q| q), so a central difference errs by u/3, u = G pi a b |dq| / (mu N) ~ 660 |dq|:
// the steps keep the creepage change dq below ~4e-10 (error < 1e-7). And the geometric
// creepage (rbar - r)/rbar loses digits to cancellation, an error of ~ulp(rbar)/(2 lambda h_y)
// = 2.7e-7 at h_y = 2e-9 m. Both stay well below the 1e-6 bound.
using Steps = std::array<double, state_size>;
const Steps generic_steps = {1e-9, 1e-9, 1e-9, 1e-7, 1e-7, 1e-7};
const Steps equilibrium_steps = {1e-9, 2e-9, 2e-10, 1e-8, 1e-8, 1e-8};

StateMatrix fd_jacobian(const Model& m, const State& x, double t, FlangeBranch br, const Steps& steps) {
  StateMatrix J;
  for (int j = 0; j < state_size; ++j) {
    const double h = steps[j];
    State xp = x, xm = x, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    rhs(m, xp, t, br, fp);
    rhs(m, xm, t, br, fm);
    J.col(j) = (fp - fm) / (2.0 * h);
  }
  return J;
}

// Largest entry error relative to the largest entry of the same row (rows of f have
// different units, so each row is compared on its own scale).
double rel_error(const StateMatrix& A, const StateMatrix& B) {
  double worst = 0.0;
  for (int i = 0; i < state_size; ++i) {
    const double s = B.row(i).cwiseAbs().maxCoeff();
    if (s == 0.0) {
      worst = std::max(worst, A.row(i).cwiseAbs().maxCoeff());
      continue;
    }
    worst = std::max(worst, (A.row(i) - B.row(i)).cwiseAbs().maxCoeff() / s);
  }
  return worst;
}

void expect_match(const Model& m, const State& x, double t, FlangeBranch br, const char* what,
                  const Steps& steps = generic_steps) {
  StateMatrix J;
  rhs_jacobian(m, x, t, br, J);
  const StateMatrix Jfd = fd_jacobian(m, x, t, br, steps);
  // tolerance: the 1e-6 relative; central differences reach ~1e-9 here
  std::printf("  %s: max relative difference %.3g\n", what, rel_error(J, Jfd));
  EXPECT_LT(rel_error(J, Jfd), 1e-6) << what << "\nanalytic\n" << J << "\nfd\n" << Jfd;
}

}  // namespace

TEST(StabilityJacobian, MatchesFiniteDifferencesAtEquilibrium) {
  const Model m = make_model(Parameters{}, 60.0);
  expect_match(m, State::Zero(), 0.0, FlangeBranch::Free, "centred equilibrium, v = 60 m/s", equilibrium_steps);
  const Model fast = make_model(Parameters{}, 200.0);
  expect_match(fast, State::Zero(), 0.0, FlangeBranch::Free, "centred equilibrium, v = 200 m/s", equilibrium_steps);
}

TEST(StabilityJacobian, MatchesFiniteDifferencesAtGenericStates) {
  Parameters p;
  p.e_L = 0.3e-3;
  p.e_R = 0.2e-3;
  p.beta = 0.7;
  const Model m = make_model(p, 40.0);
  State x;
  // moderate creepage: cubic branch of the creep law (u between 0 and 3)
  x << 1e-4, 2e-3, 1e-3, 0.02, -0.03, 0.05;
  expect_match(m, x, 0.013, FlangeBranch::Free, "cubic branch");
  // large creepage: saturated branch (u >= 3), on the left flange
  x << -2e-4, 11e-3, -8e-3, 0.1, 0.4, -0.9;
  {
    Forces f;
    evaluate_forces(m, x, 0.021, FlangeBranch::Left, f);
    ASSERT_GE(f.wheel[LEFT].u, 3.0);  // the state really is saturated
  }
  expect_match(m, x, 0.021, FlangeBranch::Left, "saturated, left flange");
  x[Y] = -10e-3;
  expect_match(m, x, 0.005, FlangeBranch::Right, "saturated, right flange");
}

TEST(StabilityJacobian, LiftedWheelHasNoCreepDerivative) {
  Parameters p;
  p.e_L = 8e-3;  // unbalance larger than the static load at this speed: the wheel lifts
  const Model m = make_model(p, 60.0);
  const double t_up = 0.5 * rotation_period(m);  // left mass points up: N_L = N0 - F_c
  State x;
  x << 0.0, 1e-3, 1e-3, 0.01, 0.01, 0.01;
  Forces f;
  evaluate_forces(m, x, t_up, FlangeBranch::Free, f);
  ASSERT_LT(f.wheel[LEFT].N, 0.0);
  expect_match(m, x, t_up, FlangeBranch::Free, "left wheel lifted");
}

TEST(StabilityJacobian, SpeedDerivativeMatchesFiniteDifferences) {
  Parameters p;
  p.e_L = 0.3e-3;
  p.e_R = 0.1e-3;
  p.beta = 1.2;
  const double v = 50.0, t = 0.0173, h = 1e-4;  // h: 2e-6 relative, as the generic steps
  State x;
  x << 1e-4, 3e-3, 1e-3, 0.02, -0.03, 0.05;
  State fp, fm;
  rhs(make_model(p, v + h), x, t, FlangeBranch::Free, fp);
  rhs(make_model(p, v - h), x, t, FlangeBranch::Free, fm);
  const State fd = (fp - fm) / (2.0 * h);
  const State an = rhs_speed_derivative(make_model(p, v), x, t, FlangeBranch::Free);
  // same 1e-6 relative bound as the state Jacobian, on the largest component
  EXPECT_LT((an - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff()) << an.transpose() << "\n"
                                                                                << fd.transpose();
}
