#pragma once
// What the SIMD lanes' bitwise tests share: the bits of a double, every compiled Highway target
// this CPU supports, a target forced for a scope (lanes/lane_step.hpp's force_target), and
// S1002 / UIC60's contact table.

#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/parameters.hpp"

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

// S1002 on UIC60 1:40 at 1435 / 1360 mm (docs/model.md §26) on +-12 mm, with each contact's
// patch (Poisson's ratio nu) or without it (§2's patch, §27.8).
inline std::shared_ptr<const ContactTableLookup> s1002_table(const Parameters& p, bool patch) {
  namespace wg = wheelset::geometry;
  wg::TrackLayout layout;
  layout.nominal_radius = p.r0;
  const wg::ContactGeometry g({wg::s1002(), wg::s1002(), wg::uic60()}, layout);
  const wg::ContactTable t = g.table({5e-5, 0.012});
  return std::make_shared<const ContactTableLookup>(
      patch ? ContactTableLookup::from_table(t, p.contact.poisson) : ContactTableLookup::from_table(t));
}

}  // namespace wheelset::lanes_test
