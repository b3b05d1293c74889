// The lanes' trial step of the wheelset with its frictional work (lanes/work_lanes.hpp), per
// Highway target: included from lane_step.cpp inside its target namespace, after the lanes'
// model (LaneModel, its hooks, wheel_angle, batch_trial), whose code this step shares. No
// include guard: lane_step.cpp is compiled once per target.

// The lanes' model on worn wheels: each stage's centred radii (the scalar path's, from the
// batch) instead of the round wheels' rbar +- Delta r0 / 2 (docs/model.md §3), and the speed
// for the frictional power (§8).
struct WornLaneModel : LaneModel {
  Lanes R[2];
  Lanes v;
};

inline std::array<Lanes, 2> centred_radii(const WornLaneModel& m, Lanes) { return {m.R[LEFT], m.R[RIGHT]}; }

using WorkLaneState = LaneVector<n_work_state>;

// DormandPrince54::try_step with FrictionalWorkSystem's right-hand side (the paper's path,
// the ideal track) for the lanes [base, base + Lanes).
HWY_INLINE void try_work_step_chunk(const LaneConstants& c, WorkLaneBatch& b, std::size_t base) {
  WornLaneModel m;
  static_cast<LaneModel&>(m) = load_model(c, base);
  m.v = load(b.speed, base);
  const LaneFlange branch{load(b.flange_on, base) != 0.0, load(b.flange_offset, base)};
  m.rails.any = false;
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th, c_th;
  int stage = 0;  // the stepper calls sys at stages 2..7, in order (k1 is given)
  auto sys = [&](const WorkLaneState& z, WorkLaneState& dzdt, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      wheel_angle(c, b.cells, base, t, s_th, c_th);
      t_last = t;
    }
    for (int j = 0; j < 2; ++j) m.R[j] = load(b.radius[stage][j], base);
    ++stage;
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
