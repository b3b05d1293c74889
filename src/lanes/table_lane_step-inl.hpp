// The profiles' contact table in the SIMD lanes (docs/model.md §27): one Dormand-Prince trial
// of up to max_lanes runs with the table's right-hand side of model/table_forces.hpp, the same
// text as the scalar path's, instantiated with the lanes' types. Each lane looks its own y up
// in its own run's table: its own interval and cubic weights, the nodes gathered lane by lane,
// and ContactTableLookup::at's operations in the same order, so each lane equals the scalar
// path bit for bit (-ffp-contract=off, CMakeLists.txt).
//
// Included by src/lanes/lane_step.cpp once per Highway target, after the paper's kernel, whose
// LaneModel, hooks and trial (try_batch_chunk) it reuses.

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {

// The Hertz patch's cube root (model/table_forces.hpp), lane by lane: the library's cbrt, as
// the scalar path's.
inline Lanes cbrt(Lanes x) {
  return per_lane(x, [](double a) { return std::cbrt(a); });
}

// The paper's constants with each lane's table and its law's constants.
struct TableLaneModel : LaneModel {
  const ContactTableLookup* const* table = nullptr;  // the chunk's lanes' tables (LaneConstants::table + base)
  Lanes y_first, y_last, inv_step, step, last;      // each lane's grid, as ContactTableLookup::at reads it
  LaneMask has_patch;                               // the lane's table carries each contact's patch (§27.9)
  struct {
    Lanes G_pi, mu;
    LaneMask hertz;
  } law;
};

HWY_INLINE void load_table(TableLaneModel& m, const LaneConstants& c, std::size_t base) {
  alignas(64) double y0[max_lanes], y1[max_lanes], inv[max_lanes], st[max_lanes], last[max_lanes], patch[max_lanes];
  m.table = c.table + base;
  for (std::size_t i = 0; i < hn::Lanes(LaneTag()); ++i) {
    const ContactTableLookup& t = *m.table[i];
    y0[i] = t.y_first(), y1[i] = t.y_last(), inv[i] = t.inv_step(), st[i] = t.step();
    last[i] = static_cast<double>(t.size() - 1);
    patch[i] = t.has_patch() ? 1.0 : 0.0;
  }
  m.y_first = load(y0, 0), m.y_last = load(y1, 0), m.inv_step = load(inv, 0), m.step = load(st, 0);
  m.last = load(last, 0);
  m.has_patch = load(patch, 0) != 0.0;
  m.law = {load(c.table_G_pi, base), load(c.table_mu, base), load(c.table_hertz, base) != 0.0};
}

// The table's contact of both wheels, under TableContact's names (model/contact_table_lookup.hpp).
struct LaneTableContact {
  Lanes dr[2], tan_gamma[2], a[2], b[2];
  struct {
    Lanes C11, C22;
  } kalker[2];
  LaneMask has_patch;
};

// Wheel j's channels of ContactTableLookup::at(y, false) in each lane: dr_j, tan_gamma_j and,
// with the patch, a_j, b_j, C11_j, C22_j (the channels Vermeulen-Johnson's law reads, §27.9).
HWY_INLINE void lane_lookup(const TableLaneModel& m, int j, Lanes y, LaneTableContact& out) {
  constexpr std::size_t cap = lane_capacity;
  const std::size_t n = hn::Lanes(LaneTag());
  const bool patch = !no_lane(m.has_patch);
  const int channels = patch ? 6 : 2;
  const Lanes u = (y - m.y_first) * m.inv_step;
  const LaneMask low{hn::Not((u > 0.0).m)};
  const LaneMask inside{hn::AndNot(low.m, (u < m.last).m)};
  const Lanes k(hn::Floor(u.v));
  alignas(64) double k_lane[cap], in_lane[cap], low_lane[cap];
  store(k, k_lane, 0);
  store(select(inside, 1.0, 0.0), in_lane, 0);
  store(select(low, 1.0, 0.0), low_lane, 0);
  // the nodes of each lane's interval (or its end node beyond the table), channel by channel
  alignas(64) double av[6][cap], bv[6][cap], ad[6][cap], bd[6][cap];
  for (std::size_t i = 0; i < n; ++i) {
    const ContactTableLookup& t = *m.table[i];
    const std::size_t idx = in_lane[i] != 0.0 ? static_cast<std::size_t>(k_lane[i]) : (low_lane[i] != 0.0 ? 0 : t.size() - 1);
    const ContactTableLookup::Node& a = t.nodes()[idx];
    const ContactTableLookup::Node& b = in_lane[i] != 0.0 ? t.nodes()[idx + 1] : a;
    const int value[2] = {j, 2 + j};
    for (int q = 0; q < 2; ++q)
      av[q][i] = a.v[value[q]], bv[q][i] = b.v[value[q]], ad[q][i] = a.d[value[q]], bd[q][i] = b.d[value[q]];
    if (patch)
      for (int q = 2; q < 6; ++q) {
        const int ch = 2 * (q - 2) + j;  // a, b, C11, C22 of wheel j
        av[q][i] = a.p[ch], bv[q][i] = b.p[ch], ad[q][i] = a.dp[ch], bd[q][i] = b.dp[ch];
      }
  }
  // the cubic Hermite basis on [0, 1] (ContactTableLookup::at)
  const Lanes t = u - k;
  const Lanes s = 1.0 - t;
  const Lanes h00 = (1.0 + 2.0 * t) * s * s, h01 = t * t * (3.0 - 2.0 * t);
  const Lanes h10 = t * s * s * m.step, h11 = -t * t * s * m.step;
  const bool all_inside = all_lanes(inside);
  // beyond the table: the values continue with the end slopes, the patch held at the end
  const Lanes dy = all_inside ? Lanes(0.0) : select(low, y - m.y_first, y - m.y_last);
  Lanes r[6];
  for (int q = 0; q < channels; ++q) {
    const Lanes A = load(av[q], 0), B = load(bv[q], 0), dA = load(ad[q], 0), dB = load(bd[q], 0);
    r[q] = h00 * A + h01 * B + (h10 * dA + h11 * dB);
    if (!all_inside) r[q] = select(inside, r[q], q < 2 ? A + dA * dy : A);
  }
  out.dr[j] = r[0], out.tan_gamma[j] = r[1];
  if (patch) out.a[j] = r[2], out.b[j] = r[3], out.kalker[j].C11 = r[4], out.kalker[j].C22 = r[5];
}

// The hooks of model/table_forces.hpp for the lanes: each wheel at its displacement relative
// to its own rail (§28.5), and each lane's law.
inline LaneTableContact table_contact(const TableLaneModel& m, const std::array<Lanes, 2>& y_rail) {
  LaneTableContact c;
  lane_lookup(m, LEFT, y_rail[LEFT], c);
  lane_lookup(m, RIGHT, y_rail[RIGHT], c);
  c.has_patch = m.has_patch;
  return c;
}
inline const auto& table_law(const TableLaneModel& m) { return m.law; }

// try_step_chunk's trial (lane_step.cpp) with the table's forces, on the ideal track or an
// irregular one (the rails' hooks of the paper's lanes).
HWY_INLINE void try_table_step_chunk(const LaneConstants& c, LaneBatch& b, std::size_t base) {
  TableLaneModel m;
  static_cast<LaneModel&>(m) = load_model(c, base);
  load_table(m, c, base);
  try_batch_chunk(m, c, b, base,
                  [&](const LaneState& x, Lanes t, Lanes s_th, Lanes c_th, ForcesOf<Lanes, LaneFlange>& f) HWY_ATTR {
                    // the rigid contact's vertical load: N0 + dN, plus m_w v^2 z_rail'' on a track (§28.5)
                    evaluate_table_forces_on(m, x, t, s_th, c_th, lateral_relative_to_rails(m, x[Y], t), f,
                                             [&m](int j, const UnbalanceForceOf<Lanes>& ub) HWY_ATTR {
                                               return m.rails.any ? rail_loaded(m, j, normal_load(m, ub))
                                                                  : normal_load(m, ub);
                                             });
                  });
}

HWY_FLATTEN void TryTableSteps(const LaneConstants& c, LaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_table_step_chunk(c, b, base);
}

}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();
