// The contact model in the equations of motion (docs/model.md §14): the Hertz patch against
// its defining power law, the Hertz patch at the static load against the fixed one, the
// spin kinematics against the cone's geometry, the per-law small-creepage slope against
// Kalker's coefficients, and the Jacobian of every law against finite differences of rhs().
#include <gtest/gtest.h>

#include <cmath>

#include "wheelset/model/jacobian.hpp"
#include "wheelset/model/wheelset_model.hpp"

using namespace wheelset;

namespace {

Parameters with_contact(CreepLaw law, PatchModel patch, bool spin) {
  Parameters p;
  p.contact.law = law;
  p.contact.patch = patch;
  p.contact.spin = spin;
  return p;
}

// A state with creepages in the cubic range of the laws, yaw rate for the spin term.
State generic_state() {
  State x;
  x << 1e-4, 2e-3, 1e-3, 1e-3, 2e-2, 3e-2;
  return x;
}

}  // namespace

TEST(HertzPatch, SemiAxesScaleWithTheCubeRootOfTheLoad) {
  const Model m = make_model(with_contact(CreepLaw::kalker_linear, PatchModel::hertz, false), 25.0);
  // Kalker's linear force is G a b C11 xi_x: its ratio between two loads is (a b) / (a0 b0)
  // = (N / N0)^(2/3); the factors 8 and 1/8 make the cube roots exact in floating point
  for (double ratio : {8.0, 0.125, 0.37, 1.9}) {
    const double N = ratio * m.p.N0;
    EXPECT_DOUBLE_EQ(patch_scale(m.contact, N), std::cbrt(ratio));
    const double F = wheel_creep_force(m.contact, 1e-4, 0.0, 0.0, N).Fx;
    const double F0 = wheel_creep_force(m.contact, 1e-4, 0.0, 0.0, m.p.N0).Fx;
    EXPECT_NEAR(F / F0, std::pow(ratio, 2.0 / 3.0), 1e-14);
  }
  EXPECT_EQ(wheel_creep_force(m.contact, 1e-4, 1e-4, 0.0, 0.0).Fx, 0.0);  // lifted: no patch
}

TEST(HertzPatch, AtTheStaticLoadIsTheFixedPatchBitForBit) {
  // without GPE the normal load is N0 at all times, so the right-hand sides are identical
  for (CreepLaw law : creep_laws) {
    const Model fixed = make_model(with_contact(law, PatchModel::fixed, true), 25.0);
    const Model hertz = make_model(with_contact(law, PatchModel::hertz, true), 25.0);
    State f1, f2;
    rhs(fixed, generic_state(), 0.3, FlangeBranch::Free, f1);
    rhs(hertz, generic_state(), 0.3, FlangeBranch::Free, f2);
    for (int i = 0; i < state_size; ++i) EXPECT_EQ(f1[i], f2[i]) << to_string(law) << " " << i;
  }
  // and the paper's law through the general path equals its closed form
  const Model paper = make_model(Parameters{}, 25.0);
  const Model vj_hertz = make_model(with_contact(CreepLaw::vermeulen_johnson, PatchModel::hertz, false), 25.0);
  State f1, f2;
  rhs(paper, generic_state(), 0.3, FlangeBranch::Free, f1);
  rhs(vj_hertz, generic_state(), 0.3, FlangeBranch::Free, f2);
  for (int i = 0; i < state_size; ++i) EXPECT_EQ(f1[i], f2[i]) << i;
}

TEST(SpinCreepage, OfTheConeHasOppositeSignsAndTheYawRateTerm) {
  const Model m = make_model(with_contact(CreepLaw::kalker_linear, PatchModel::fixed, true), 25.0);
  const double gamma = std::atan(m.p.lambda);
  // psidot = 0: -s_j sin(gamma) / rbar, opposite on the two wheels (docs/model.md §14)
  EXPECT_NEAR(spin_creepage(m, 0.0, wheel_sign[LEFT]), -std::sin(gamma) / m.p.r0, 1e-15);
  EXPECT_EQ(spin_creepage(m, 0.0, wheel_sign[LEFT]), -spin_creepage(m, 0.0, wheel_sign[RIGHT]));
  // the yaw-rate part is the same on both wheels, psidot cos(gamma) / v
  const double d = spin_creepage(m, 0.5, wheel_sign[LEFT]) - spin_creepage(m, 0.0, wheel_sign[LEFT]);
  EXPECT_NEAR(d, 0.5 * std::cos(gamma) / 25.0, 1e-15);
  Forces f;
  evaluate_forces(m, generic_state(), 0.0, FlangeBranch::Free, f);
  EXPECT_EQ(f.wheel[LEFT].phi, spin_creepage(m, generic_state()[PSIDOT], wheel_sign[LEFT]));
  // without spin the creepage is zero and the law sees none
  const Model no_spin = make_model(with_contact(CreepLaw::kalker_linear, PatchModel::fixed, false), 25.0);
  evaluate_forces(no_spin, generic_state(), 0.0, FlangeBranch::Free, f);
  EXPECT_EQ(f.wheel[LEFT].phi, 0.0);
  EXPECT_EQ(f.wheel[LEFT].Mz, 0.0);
}

TEST(WheelCreep, SmallCreepageSlopeIsKalkersForTheLawsBuiltOnHisCoefficients) {
  // G a b C_ii to 1e-6 (the bound): the laws are linear to O(creepage) there
  for (CreepLaw law : {CreepLaw::kalker_linear, CreepLaw::shen_hedrick_elkins, CreepLaw::fastsim}) {
    Parameters p = with_contact(law, PatchModel::fixed, false);
    p.contact.fastsim_nx = p.contact.fastsim_ny = 200;
    const Model m = make_model(p, 25.0);
    const geometry::KalkerCoefficients C = geometry::kalker_coefficients(p.a / p.b, p.contact.poisson);
    const double xi = 1e-9;
    const double Gab = p.G * p.a * p.b;
    const WheelCreepForce fx = wheel_creep_force(m.contact, xi, 0.0, 0.0, p.N0);
    const WheelCreepForce fy = wheel_creep_force(m.contact, 0.0, xi, 0.0, p.N0);
    // FASTSIM's discretisation of the strip integral converges as 1/n^2 (docs/model.md §13.5)
    const double tol = law == CreepLaw::fastsim ? 1e-3 : 1e-6;
    EXPECT_NEAR(-fx.Fx / (Gab * xi), C.C11, tol * C.C11) << to_string(law);
    EXPECT_NEAR(-fy.Fy / (Gab * xi), C.C22, tol * C.C22) << to_string(law);
  }
}

TEST(WheelCreep, JacobianOfEveryContactModelMatchesFiniteDifferencesOfRhs) {
  // the law's derivatives are central differences (docs/model.md §14); against a central
  // difference of the whole right-hand side with steps 1e-6 of the state scales the two
  // agree to ~1e-6 of the largest entry of the row
  const double scale[state_size] = {1e-3, 1e-3, 1e-3, 0.1, 0.1, 0.1};
  for (CreepLaw law : creep_laws) {
    for (PatchModel patch : {PatchModel::fixed, PatchModel::hertz}) {
      Parameters p = with_contact(law, patch, true);
      p.e_L = p.e_R = 3e-3;  // load varies: the N-derivative of the Hertz patch matters
      p.beta = 0.7;
      const Model m = make_model(p, 60.0);
      const State x = generic_state();
      const double t = 0.11;
      StateMatrix J;
      rhs_jacobian(m, x, t, FlangeBranch::Free, J);
      for (int j = 0; j < state_size; ++j) {
        const double h = 1e-6 * scale[j];
        State xp = x, xm = x, fp, fm;
        xp[j] += h;
        xm[j] -= h;
        rhs(m, xp, t, FlangeBranch::Free, fp);
        rhs(m, xm, t, FlangeBranch::Free, fm);
        const State col = (fp - fm) / (2.0 * h);
        for (int i = 0; i < state_size; ++i) {
          const double row_scale = J.row(i).cwiseAbs().maxCoeff() + 1.0;
          EXPECT_NEAR(J(i, j), col[i], 1e-5 * row_scale)
              << to_string(law) << " " << to_string(patch) << " J(" << i << "," << j << ")";
        }
      }
    }
  }
}
