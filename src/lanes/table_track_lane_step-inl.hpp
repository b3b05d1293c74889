// The track model (docs/model.md §17) on the profiles' contact table (§27) in the SIMD lanes:
// one Dormand-Prince trial of TrackWheelsetSystem's right-hand side on a table, the vertical
// half of model/track/system.hpp (track_vertical_rhs_on) and the table's forces of
// model/table_forces.hpp on its Hertz loads, both the scalar path's text instantiated with the
// lanes' types. The scalar path takes the general contact path there (a table), whose sums
// differ from the paper path's only in the spin moments; the lanes run no spin (lanes_apply),
// so rhs_from_forces_on<paper> gives the scalar path's bits.
//
// Included by src/lanes/lane_step.cpp once per Highway target, after the table's kernel, whose
// TableLaneModel and hooks it reuses, and the track model's, whose batch it fills.

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {

// DormandPrince54::try_step on a TrackLaneBatch for the lanes [base, base + Lanes) with the
// track model's right-hand side rhs(x, t, s_th, c_th, contact, rail_z, dxdt) on the model's
// constants m, each lane locked to its contact branches, on the ideal track or an irregular
// one; rail_z: the rails' heights at the stage, nullptr where no lane of the chunk has a track.
// try_track_step_chunk's trial (lane_step.cpp); the cone's kernel keeps its own text, because
// through this template it cost more, for a reason not yet found (bench/results/performance-log.md,
// 2026-12-25 (session 22), h-tabletrack-22).
template <class M, class TrackRhs>
HWY_INLINE void try_track_batch_chunk(M& m, const LaneConstants& c, TrackLaneBatch& b, std::size_t base,
                                      TrackRhs&& rhs) {
  m.track = load_track(c, base);
  m.rails.on = load(b.rail_on, base) != 0.0;
  m.rails.any = !no_lane(m.rails.on);
  const LaneMask contact[2] = {load(b.in_contact[LEFT], base) != 0.0, load(b.in_contact[RIGHT], base) != 0.0};
  // s_th, c_th set at the first stage; zeroed only for GCC's -Wmaybe-uninitialized (try_batch_chunk)
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th(0.0), c_th(0.0);
  // the rails' heights at the stage (docs/model.md §28.5): a lane on the ideal track beside
  // irregular ones holds 0, and its Hertz compression + 0 is the compression itself (never
  // -0: delta0 > 0), the scalar path's without heights
  Lanes rail_z[2];
  int stage = 0;  // the stepper calls sys at stages 2..7, in order (k1 is given)
  auto sys = [&](const TrackLaneState& x, TrackLaneState& dxdt, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      wheel_angle(c, b.cells, base, t, s_th, c_th);
      t_last = t;
    }
    if (m.rails.any) {
      for (int j = 0; j < 2; ++j) {
        m.rails.y[j] = load(b.rail_y[stage][j], base);
        rail_z[j] = load(b.rail_z[stage][j], base);
      }
    }
    ++stage;
    rhs(x, t, s_th, c_th, contact, m.rails.any ? static_cast<const Lanes*>(rail_z) : nullptr, dxdt);
  };
  TrackLaneState x0;
  batch_trial(sys, b, base, x0);
}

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
