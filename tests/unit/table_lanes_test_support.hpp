#pragma once
// What the contact table's lanes tests share (test_table_lanes.cpp, test_table_track_lanes.cpp):
// S1002 on UIC60 1:40 at 1435 / 1360 mm (docs/model.md §26) on +-12 mm, with each contact's
// patch (Poisson's ratio nu) or without it (§2's patch, §27.8).

#include <memory>

#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/parameters.hpp"

namespace wheelset::lanes_test {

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
