// write_number's own formatting of short decimals (the times of an output grid) against
// std::to_chars, which it must equal byte for byte.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "wheelset/io/number_format.hpp"

using namespace wheelset::io;

TEST(NumberFormat, ShortDecimalsAreToCharsText) {
  // write_number formats decimals of at most 15 digits that are whole multiples of 1e-9
  // below 1e6 itself (the times of an output grid); the text must stay std::to_chars's,
  // which is also the reference for every value around them: the grid times as a run
  // computes them (i * dt and sums of dt), i / 10^k, their neighbours one ulp off, powers of
  // ten at the fixed/exponent boundary, and random doubles over the decades
  std::vector<double> values;
  for (double dt : {1e-3, 1e-4, 2.5e-4, 0.1, 1.0 / 3.0}) {
    double sum = 0.0;
    for (int i = 0; i <= 20000; ++i, sum += dt) {
      values.push_back(i * dt);
      values.push_back(sum);
    }
  }
  for (int k = 0; k <= 12; ++k)
    for (long long i = 1; i <= 20000; ++i) {
      const double v = static_cast<double>(i * 37 + (i % 7)) / std::pow(10.0, k);
      values.push_back(v);
      values.push_back(std::nextafter(v, 0.0));
      values.push_back(std::nextafter(v, 1e300));
    }
  for (int k = -12; k <= 16; ++k) {
    const double p = std::pow(10.0, k);
    for (double m : {1.0, 1.2, 9.99, 999999.999999999, 0.5, 5.0, 123456789012345.0})
      for (double v : {p * m, std::nextafter(p * m, 0.0), std::nextafter(p * m, 1e300)}) values.push_back(v);
  }
  for (double v : {999999.999999999, 1e6, 999999.9999999999, 1e-9, 5e-10, 1.5e-9, 1e15 / 1e9, 66670.0, 0.001,
                   0.0001, 0.00012, 0.0012, 123456.123456789, 12345.1234567891})
    values.push_back(v);
  std::uint64_t bits = 0x9e3779b97f4a7c15u;
  for (int i = 0; i < 200000; ++i) {
    bits = bits * 6364136223846793005u + 1442695040888963407u;
    const double log10_v = -11.0 + 18.0 * static_cast<double>(bits >> 11) * 0x1p-53;
    values.push_back(std::pow(10.0, log10_v));
  }
  long differences = 0;
  for (double magnitude : values)
    for (double v : {magnitude, -magnitude}) {
      char ours[number_chars], theirs[number_chars];
      const std::string_view a(ours, write_number(ours, ours + number_chars, v) - ours);
      const std::string_view b(theirs, std::to_chars(theirs, theirs + number_chars, v).ptr - theirs);
      if (a != b && ++differences <= 10) ADD_FAILURE() << a << " != to_chars " << b;
    }
  EXPECT_EQ(differences, 0);
}
