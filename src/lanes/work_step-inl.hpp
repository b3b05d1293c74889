// The lanes' trial step of the wheelset with its frictional work (lanes/work_lanes.hpp), per
// Highway target: included from lane_step.cpp inside its target namespace, after the lanes'
// model (LaneModel, its hooks, wheel_angle, batch_trial), whose code this step shares. No
// include guard: lane_step.cpp is compiled once per target.

// The lanes' model on worn wheels: each stage's centred radii (worn_centred_radii) instead
// of the round wheels' rbar +- Delta r0 / 2 (docs/model.md §3), and the speed for the
// frictional power (§8).
struct WornLaneModel : LaneModel {
  Lanes R[2];
  Lanes v;
};

inline std::array<Lanes, 2> centred_radii(const WornLaneModel& m, Lanes) { return {m.R[LEFT], m.R[RIGHT]}; }

using WorkLaneState = LaneVector<n_work_state>;

// The centred radii of each lane's wheels at times t (centred_radii, model/equations_of_motion.hpp):
// the contact angle (contact_angle's operations) and WheelProfile::radius_at's periodic spline
// in the vectors, each lane's two radii and two curvatures of its segment gathered lane by
// lane (docs/model.md §3). A lane on a round wheel takes the batch's round_radius.
HWY_INLINE std::array<Lanes, 2> worn_centred_radii(const LaneConstants& c, const WorkLaneBatch& b, std::size_t base,
                                                   Lanes t) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const auto floor_of = [](Lanes x) HWY_ATTR { return Lanes(hn::Floor(x.v)); };
  const Lanes s0 = -load(c.Omega, base) * t;
  const Lanes sigma = s0 - Lanes(two_pi) * floor_of(s0 / Lanes(two_pi));
  const Lanes h = load(b.half_radius_difference, base);
  const std::size_t n_lanes = hn::Lanes(LaneTag());
  std::array<Lanes, 2> R;
  for (int j = 0; j < 2; ++j) {
    const Lanes n = load(b.segments[j], base);
    Lanes s = sigma * load(b.inv_alpha[j], base) - Lanes(0.5);
    s = s - n * floor_of(s / n);
    Lanes k = integer_part(s);
    k = select(k >= n, n - Lanes(1.0), k);  // s == n after round-off
    const Lanes tt = s - k;
    alignas(64) double k_lane[max_lanes], r0[max_lanes], r1[max_lanes], m0[max_lanes], m1[max_lanes];
    store(k, k_lane, 0);
    for (std::size_t i = 0; i < n_lanes; ++i) {
      const double* rad = b.segment_radius[j][base + i];
      const double* cur = b.segment_curvature[j][base + i];
      if (rad == nullptr) {
        r0[i] = r1[i] = m0[i] = m1[i] = 0.0;
        continue;
      }
      const int n_i = static_cast<int>(b.segments[j][base + i]);
      const int k0 = static_cast<int>(k_lane[i]);
      const int k1 = (k0 + 1 == n_i) ? 0 : k0 + 1;
      r0[i] = rad[k0];
      r1[i] = rad[k1];
      m0[i] = cur[k0];
      m1[i] = cur[k1];
    }
    const Lanes u = Lanes(1.0) - tt;
    const Lanes spline = u * load(r0, 0) + tt * load(r1, 0) +
                         ((u * u * u - u) * load(m0, 0) + (tt * tt * tt - tt) * load(m1, 0)) * Lanes(1.0 / 6.0);
    alignas(64) double on[max_lanes];
    for (std::size_t i = 0; i < n_lanes; ++i) on[i] = b.segment_radius[j][base + i] != nullptr ? 1.0 : 0.0;
    const Lanes r = select(load(on, 0) != Lanes(0.0), spline, load(b.round_radius[j], base));
    R[j] = j == LEFT ? r + h : r - h;
  }
  return R;
}

// DormandPrince54::try_step with FrictionalWorkSystem's right-hand side (the paper's path,
// the ideal track) for the lanes [base, base + Lanes).
HWY_INLINE void try_work_step_chunk(const LaneConstants& c, WorkLaneBatch& b, std::size_t base) {
  WornLaneModel m;
  static_cast<LaneModel&>(m) = load_model(c, base);
  m.v = load(b.speed, base);
  const LaneFlange branch{load(b.flange_on, base) != 0.0, load(b.flange_offset, base)};
  m.rails.any = false;
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th, c_th;
  auto sys = [&](const WorkLaneState& z, WorkLaneState& dzdt, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {  // stages 6 and 7 are both at t0 + h
      wheel_angle(c, b.cells, base, t, s_th, c_th);
      const std::array<Lanes, 2> R = worn_centred_radii(c, b, base, t);
      m.R[LEFT] = R[LEFT];
      m.R[RIGHT] = R[RIGHT];
      t_last = t;
    }
    ForcesOf<Lanes, LaneFlange> f;
    evaluate_forces_on<ContactPath::paper>(m, z, t, s_th, c_th, branch, f);
    rhs_from_forces_on<ContactPath::paper>(m, z, f, dzdt);
    // frictional_power (model/equations_of_motion.hpp) without the spin term (no spin here)
    for (int j = 0; j < 2; ++j) dzdt[state_size + j] = -m.v * creep_work_rate(f.wheel[j]);
  };
  WorkLaneState z0;
  batch_trial(sys, b, base, z0);
}

HWY_FLATTEN void TryWorkSteps(const LaneConstants& c, WorkLaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_work_step_chunk(c, b, base);
}
