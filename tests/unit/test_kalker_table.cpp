// Kalker's creepage coefficients and their interpolation (docs/model.md §13.1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "wheelset/geometry/kalker_table.hpp"

using namespace wheelset;
using namespace wheelset::geometry;

namespace {
// The printed table has three significant digits: a node is reproduced to its rounding.
constexpr double printed = 1e-12;

double max_relative_step(double C0, double C1) { return std::fabs(C1 - C0) / std::fabs(C0); }
}  // namespace

TEST(KalkerTable, CheckValuesAtTheCircle) {
  // Kalker 1990 Table E.3 at a/b = 1, the check values of the circular patch.
  const double nu[] = {0.0, 0.25, 0.5};
  const double C11[] = {3.40, 4.12, 5.20}, C22[] = {3.40, 3.67, 3.98}, C23[] = {1.33, 1.47, 1.63};
  for (int k = 0; k < 3; ++k) {
    const KalkerCoefficients c = kalker_coefficients(1.0, nu[k]);
    EXPECT_NEAR(c.C11, C11[k], printed);
    EXPECT_NEAR(c.C22, C22[k], printed);
    EXPECT_NEAR(c.C23, C23[k], printed);
  }
}

TEST(KalkerTable, NodesOfBothBranches) {
  // a few printed entries away from the circle, one per column and branch
  EXPECT_NEAR(kalker_coefficients(0.1, 0.0).C11, 2.51, printed);
  EXPECT_NEAR(kalker_coefficients(0.5, 0.25).C22, 3.01, printed);
  EXPECT_NEAR(kalker_coefficients(0.8, 0.25).C23, 1.25, printed);
  EXPECT_NEAR(kalker_coefficients(0.3, 0.5).C33, 3.72, printed);
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.9, 0.25).C23, 1.59, printed);
  EXPECT_NEAR(kalker_coefficients(2.0, 0.5).C22, 5.56, printed);
  EXPECT_NEAR(kalker_coefficients(10.0, 0.25).C11, 11.7, printed);
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.1, 0.5).C33, 0.228, printed);
}

TEST(KalkerTable, LongitudinalAndLateralCoincideWithoutPoissonEffect) {
  // For nu = 0 the longitudinal and lateral problems are the same problem turned by 90
  // degrees only through the patch shape, and Kalker's C11 = C22 in every row.
  for (double g = 0.1; g <= 10.0; g *= 1.07) {
    const KalkerCoefficients c = kalker_coefficients(g, 0.0);
    EXPECT_NEAR(c.C11, c.C22, 1e-12) << "a/b = " << g;
  }
}

TEST(KalkerTable, NarrowPatchApproachesKalkersAsymptote) {
  // Kalker's asymptotes for a/b -> 0 (as in CONTACT's linrol): C11 -> pi^2/(4 (1 - nu)),
  // C22 -> pi^2/4. At a/b = 0.1 the table lies within 3 % of them (the next term is O(g):
  // 1.7 % for C11 at nu = 0.5, 2.5 % for C22 at nu = 0.5); C22 approaches from above.
  const double pi2 = std::numbers::pi * std::numbers::pi;
  for (double nu : {0.0, 0.25, 0.5}) {
    const KalkerCoefficients c = kalker_coefficients(0.1, nu);
    EXPECT_NEAR(c.C11 / (pi2 / (4.0 * (1.0 - nu))), 1.0, 0.03) << nu;
    EXPECT_NEAR(c.C22 / (pi2 / 4.0), 1.0, 0.03) << nu;
    EXPECT_GT(c.C22, pi2 / 4.0) << nu;
  }
}

TEST(KalkerTable, LinearBetweenNodes) {
  // midway between two nodes (in the branch's own abscissa) and two Poisson ratios
  const KalkerCoefficients lo = kalker_coefficients(0.6, 0.25), hi = kalker_coefficients(0.7, 0.25);
  const KalkerCoefficients mid = kalker_coefficients(0.65, 0.25);
  EXPECT_NEAR(mid.C23, 0.5 * (lo.C23 + hi.C23), 1e-12);
  // on a > b the abscissa is b/a: b/a = 0.55 is midway between b/a = 0.5 and 0.6
  const KalkerCoefficients l2 = kalker_coefficients(2.0, 0.0), h2 = kalker_coefficients(1.0 / 0.6, 0.0);
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.55, 0.0).C33, 0.5 * (l2.C33 + h2.C33), 1e-12);
  const KalkerCoefficients n0 = kalker_coefficients(0.4, 0.0), n1 = kalker_coefficients(0.4, 0.25);
  EXPECT_NEAR(kalker_coefficients(0.4, 0.125).C11, 0.5 * (n0.C11 + n1.C11), 1e-12);
  EXPECT_NEAR(kalker_coefficients(0.4, 0.28).C11,
              n1.C11 + 0.12 * (kalker_coefficients(0.4, 0.5).C11 - n1.C11), 1e-12);
}

TEST(KalkerTable, ContinuousAcrossTheCircleAndEverywhere) {
  const double eps = 1e-9;
  for (double nu : {0.0, 0.1, 0.28, 0.5}) {
    const KalkerCoefficients below = kalker_coefficients(1.0 - eps, nu);
    const KalkerCoefficients above = kalker_coefficients(1.0 + eps, nu);
    // the slope in a/b is below 2 per unit, so the jump over 2e-9 is below 4e-9
    EXPECT_NEAR(below.C11, above.C11, 4e-9);
    EXPECT_NEAR(below.C22, above.C22, 4e-9);
    EXPECT_NEAR(below.C23, above.C23, 4e-9);
    EXPECT_NEAR(below.C33, above.C33, 4e-9);
  }
  // dense sweep in log(a/b): a piecewise-linear interpolant moves by at most its largest
  // segment slope times the step; the largest relative slope of the table is that of C23
  // near a/b = 0.1 (0.334 -> 0.483 over 0.1, 45 % per 0.1), so a step of 1e-4 in log(a/b)
  // (at most 1e-3 in a/b) moves each coefficient by less than 0.5 %.
  KalkerCoefficients prev = kalker_coefficients(0.1, 0.28);
  for (double lg = std::log(0.1); lg <= std::log(10.0); lg += 1e-4) {
    const KalkerCoefficients c = kalker_coefficients(std::exp(lg), 0.28);
    EXPECT_LT(max_relative_step(prev.C11, c.C11), 5e-3);
    EXPECT_LT(max_relative_step(prev.C22, c.C22), 5e-3);
    EXPECT_LT(max_relative_step(prev.C23, c.C23), 5e-3);
    EXPECT_LT(max_relative_step(prev.C33, c.C33), 5e-3);
    prev = c;
  }
}

TEST(KalkerTable, OutsideTheTableIsRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto [g, nu] : {std::pair{0.09, 0.28}, {10.5, 0.28}, {1.0, -0.01}, {1.0, 0.51},
                        {nan, 0.28}, {1.0, nan}, {0.0, 0.28}, {-1.0, 0.28}}) {
    EXPECT_FALSE(kalker_table_covers(g, nu)) << g << " " << nu;
    EXPECT_THROW(kalker_coefficients(g, nu), std::out_of_range) << g << " " << nu;
  }
  try {
    kalker_coefficients(12.0, 0.28);
    FAIL() << "a/b = 12 accepted";
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("a/b = 12"), std::string::npos) << what;
    EXPECT_NE(what.find("[0.1, 10]"), std::string::npos) << what;
  }
  // the ends themselves, also as computed from b/a
  EXPECT_TRUE(kalker_table_covers(0.1, 0.0));
  EXPECT_TRUE(kalker_table_covers(1.0 / 0.1, 0.5));
  EXPECT_NO_THROW(kalker_coefficients(1.0 / 0.1, 0.5));
}
