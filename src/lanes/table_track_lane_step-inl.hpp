// The track model (docs/model.md §17) on the profiles' contact table (§27) in the SIMD lanes:
// one Dormand-Prince trial of TrackWheelsetSystem's right-hand side on a table, the vertical
// half of model/track/system.hpp (track_vertical_rhs_on) and the table's forces of
// model/table_forces.hpp on its Hertz loads, both the scalar path's text instantiated with the
// lanes' types. The scalar path takes the general contact path there (a table), whose sums
// differ from the paper path's only in the spin moments; the lanes run no spin (lanes_apply),
// so rhs_from_forces_on<paper> gives the scalar path's bits.
//
// Included by src/lanes/lane_step.cpp once per Highway target, after the table's kernel, whose
// TableLaneModel and hooks it reuses, and the track model's, whose trial (try_track_batch_chunk)
// it runs.

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {

// try_track_step_chunk (lane_step.cpp) with the table's forces, on the ideal track or an
// irregular one: each wheel at its displacement relative to its own rail, the Hertz
// compression with the rail's height (§28.5).
HWY_INLINE void try_table_track_step_chunk(const LaneConstants& c, TrackLaneBatch& b, std::size_t base) {
  TableLaneModel m;
  static_cast<LaneModel&>(m) = load_model(c, base);
  load_table(m, c, base);
  try_track_batch_chunk(m, c, b, base,
                        [&](const TrackLaneState& x, Lanes t, Lanes s_th, Lanes c_th, const LaneMask* contact,
                            const Lanes* rail_z, TrackLaneState& dxdt) HWY_ATTR {
                          Lanes N[2];
                          track_vertical_rhs_on(m, x, s_th, c_th, contact, rail_z, N, dxdt);
                          // the table's vertical load Q_j is the Hertz load (track_rhs_on's normal_load_of)
                          ForcesOf<Lanes, LaneFlange> f;
                          evaluate_table_forces_on(m, x, t, s_th, c_th, lateral_relative_to_rails(m, x[Y], t), f,
                                                   [&N](int j, const UnbalanceForceOf<Lanes>&) HWY_ATTR { return N[j]; });
                          rhs_from_forces_on<ContactPath::paper>(m, x, f, dxdt);
                        });
}

HWY_FLATTEN void TryTableTrackSteps(const LaneConstants& c, TrackLaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_table_track_step_chunk(c, b, base);
}

}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();
