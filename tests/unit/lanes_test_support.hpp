#pragma once
// What the SIMD lanes' bitwise tests share: the bits of a double, every compiled Highway target
// this CPU supports, and a target forced for a scope (lanes/lane_step.hpp's force_target).

#include <bit>
#include <cstdint>
#include <vector>

#include "wheelset/lanes/lane_step.hpp"

namespace wheelset::lanes_test {

inline std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

inline std::vector<std::int64_t> targets() {
  std::vector<std::int64_t> out;
  for (std::int64_t t = lanes::supported_targets(); t != 0; t &= t - 1) out.push_back(t & ~(t - 1));
  return out;
}

struct ForcedTarget {
  explicit ForcedTarget(std::int64_t t) { lanes::force_target(t); }
  ~ForcedTarget() { lanes::force_target(0); }
  ForcedTarget(const ForcedTarget&) = delete;
  ForcedTarget& operator=(const ForcedTarget&) = delete;
};

}  // namespace wheelset::lanes_test
