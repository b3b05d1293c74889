#pragma once
// What the round-trip tests of the results layer share: the edge values every round trip
// carries, bit-for-bit comparison (any NaN equals any NaN) and a scratch directory.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include "wheelset/model/state.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::results_test {

namespace fs = std::filesystem;
using io::format_number;

inline constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();
inline constexpr double inf_ = std::numeric_limits<double>::infinity();
inline constexpr double denormal = std::numeric_limits<double>::denorm_min();

// The values every round trip carries (cycled through the fields).
inline const double edge[] = {0.1, -0.0, 0.0, nan_, inf_, -inf_, 1e308, denormal, -denormal, 1.0 / 3.0,
                       std::numeric_limits<double>::max(), std::numeric_limits<double>::min(), -2.5e-7, 25.0};
inline constexpr std::size_t n_edge = sizeof edge / sizeof edge[0];

inline double value(std::size_t k) { return edge[k % n_edge]; }

// Bit for bit, except that any NaN equals any NaN.
inline ::testing::AssertionResult same(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << io::format_number(a) << " != " << io::format_number(b);
}

inline fs::path dir() {
  const fs::path d = fs::temp_directory_path() / ("wheelset_test_results_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
inline std::string file(const char* name) { return (dir() / name).string(); }

inline void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline State state(std::size_t k) {
  State x;
  for (int i = 0; i < state_size; ++i) x[i] = value(k + static_cast<std::size_t>(i));
  return x;
}

inline void expect_same_state(const State& a, const State& b) {
  for (int i = 0; i < state_size; ++i) EXPECT_TRUE(same(a[i], b[i])) << "state " << i;
}

}  // namespace wheelset::results_test
