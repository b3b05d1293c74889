// The step-size controller's x^(-1/10) (integrate/step_size_factor.hpp) against std::pow.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wheelset/integrate/step_size_factor.hpp"

using wheelset::integrate::inverse_tenth_root;

namespace {

// The header's bound: the Taylor polynomial's first omitted term (below 4.3e-15 at |d| = 1/65)
// plus the rounding of about ten operations (a few 1e-16), rounded up.
constexpr double bound = 1e-14;

double relative_error(double x) {
  const double ref = std::pow(x, -0.1);
  return std::abs(inverse_tenth_root(x) - ref) / ref;
}

TEST(StepSizeFactor, TablesAreTheLibrarysPowers) {
  // the entries lie in [0.5, 1), where one ulp is 1.1e-16: a correctly rounded entry and the
  // library's pow/exp2 (within an ulp of the exact power) differ by at most 2e-16
  namespace d = wheelset::integrate::detail;
  for (int j = 0; j < 32; ++j) {
    const double c = (65.0 + 2 * j) / 64.0;  // exact
    EXPECT_NEAR(d::cell_tenth_root[j], std::pow(c, -0.1), 2e-16) << j;
    EXPECT_EQ(d::cell_inverse[j], 1.0 / c) << j;
  }
  for (int r = 0; r < 10; ++r) EXPECT_NEAR(d::tenth_power_of_half[r], std::exp2(-r / 10.0), 2e-16) << r;
}

TEST(StepSizeFactor, WithinItsBoundOverTheNormalDoubles) {
  std::mt19937_64 gen(20261222);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1022, 1022);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) worst = std::max(worst, relative_error(std::ldexp(mantissa(gen), exponent(gen))));
  EXPECT_LT(worst, bound);
  EXPECT_GT(worst, 0.0);  // it is an approximation, not the library's value
}

TEST(StepSizeFactor, EveryCellEdgeAndEveryRemainderOfTheExponent) {
  // the polynomial's worst points are the cells' edges (|d| = 1/65); the exponent's split
  // e = 10 q + r is exercised for negative and positive e and every r
  for (int e = -25; e <= 25; ++e)
    for (int j = 0; j <= 32; ++j) {
      const double x = std::ldexp(1.0 + j / 32.0, e);
      EXPECT_LT(relative_error(x), bound) << x;
      EXPECT_LT(relative_error(std::nextafter(x, 0.0)), bound) << x;
    }
  EXPECT_LT(relative_error(0x1p-1022), bound);
  EXPECT_LT(relative_error(std::nextafter(0x1p1023, 0.0)), bound);
}

TEST(StepSizeFactor, OutsideTheNormalDoublesItIsTheLibrarys) {
  EXPECT_EQ(inverse_tenth_root(0.0), HUGE_VAL);
  EXPECT_EQ(inverse_tenth_root(HUGE_VAL), 0.0);
  EXPECT_TRUE(std::isnan(inverse_tenth_root(std::nan(""))));
  // the fallback exp2(-0.1 log2 s) is within a few ulp of pow; 1e-12 is far above that and
  // far below the error of a wrong branch
  EXPECT_NEAR(inverse_tenth_root(1e-310), std::pow(1e-310, -0.1), 1e-12 * std::pow(1e-310, -0.1));
  EXPECT_NEAR(inverse_tenth_root(1.5e308), std::pow(1.5e308, -0.1), 1e-12 * std::pow(1.5e308, -0.1));
}

TEST(StepSizeFactor, DecreasesWithTheError) {
  // the controller shrinks the step for a larger error: monotone across cells and exponents
  double previous = inverse_tenth_root(1e-12);
  for (double x = 1e-12 * 1.0001; x < 1e12; x *= 1.0001) {
    const double y = inverse_tenth_root(x);
    ASSERT_LE(y, previous) << x;
    previous = y;
  }
}

}  // namespace
