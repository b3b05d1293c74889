// The bogie and the car in the SIMD lanes (docs/model.md §29, lanes/vehicle_lane_step.hpp):
// one Dormand-Prince trial of up to max_lanes vehicle runs with VehicleSystem's right-hand
// side, the same text as the scalar path's: the suspensions' templates of
// model/vehicle/system.hpp and each wheelset's forces and accelerations of
// model/equations_of_motion.hpp, instantiated with the lanes' types, so each lane equals
// the scalar path bit for bit (-ffp-contract=off, CMakeLists.txt).
//
// Included by src/lanes/lane_step.cpp once per Highway target, after the paper's kernel, whose
// LaneModel, hooks, wheel angle and trial (batch_trial) it reuses, and after the table's
// (table_lane_step-inl.hpp: TableLaneModel, load_table, the lookup's hooks); and once more in its
// HWY_ONCE part with WHEELSET_VEHICLE_LANES_DISPATCH defined, for the dispatch below.

#ifndef WHEELSET_VEHICLE_LANES_DISPATCH

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {

// The vehicle's constants under VehicleModel's names (model/vehicle/vehicle_model.hpp), each
// wheelset's under Model's (LaneModel), so that model/vehicle/system.hpp's templates read them.
template <int N>
struct LaneVehicle {
  std::array<LaneModel, N> wheelset;
  struct {
    Lanes a_b, h_p, h_fs, k_spsi, c_spsi;
  } bogie;
  struct {
    Lanes h_cs, l_c;
  } car;
  Lanes inv_m_f, inv_I_fz, inv_I_fx, inv_m_c, inv_I_cz, inv_I_cx;
  Lanes primary_roll_stiffness, primary_roll_damping, two_k_sy, two_c_sy;
  Lanes secondary_roll_stiffness, secondary_roll_damping;
};

// axle_position and pivot_position of model/vehicle/vehicle_model.hpp on the lanes' constants:
// the same signs (the leading wheelset and the leading bogie at +), the pivot 0 on a bogie.
template <int N>
inline Lanes axle_position(const LaneVehicle<N>& vm, int i) {
  return i % 2 == 0 ? vm.bogie.a_b : -vm.bogie.a_b;
}
template <int N>
inline Lanes pivot_position(const LaneVehicle<N>& vm, int k) {
  if constexpr (N != 4) return Lanes(0.0);
  return k == 0 ? vm.car.l_c : -vm.car.l_c;
}

template <int N>
HWY_INLINE LaneVehicle<N> load_vehicle(const VehicleLaneConstants<N>& c, std::size_t base) {
  auto l = [base](const double* row) HWY_ATTR { return load(row, base); };
  LaneVehicle<N> m;
  for (int i = 0; i < N; ++i) m.wheelset[std::size_t(i)] = load_model(c.wheelset[i], base);
  m.bogie = {l(c.a_b), l(c.h_p), l(c.h_fs), l(c.k_spsi), l(c.c_spsi)};
  m.car = {l(c.h_cs), l(c.l_c)};
  m.inv_m_f = l(c.inv_m_f), m.inv_I_fz = l(c.inv_I_fz), m.inv_I_fx = l(c.inv_I_fx);
  m.inv_m_c = l(c.inv_m_c), m.inv_I_cz = l(c.inv_I_cz), m.inv_I_cx = l(c.inv_I_cx);
  m.primary_roll_stiffness = l(c.primary_roll_stiffness), m.primary_roll_damping = l(c.primary_roll_damping);
  m.two_k_sy = l(c.two_k_sy), m.two_c_sy = l(c.two_c_sy);
  m.secondary_roll_stiffness = l(c.secondary_roll_stiffness);
  m.secondary_roll_damping = l(c.secondary_roll_damping);
  return m;
}

// DormandPrince54::try_step with VehicleSystem<N>'s right-hand side (locked: VehicleSystem::rhs
// with each wheelset's branch_) for the lanes [base, base + Lanes). Table: every wheelset on
// its profiles' contact table under Vermeulen-Johnson's law (model/table_forces.hpp, the
// scalar path's evaluate_forces on such a model, docs/model.md §27.3, §29.17), each lane's
// wheelset looking its own y up in its own table (table_lane_step-inl.hpp's lookup); the
// table's flange has no dead band, so the branches are not read there. On an irregular track
// each wheelset reads its rails at its own distance along it (docs/model.md §29.12), taken at
// the stage times by set_vehicle_lane_step as the single wheelset's (§28.5, try_batch_chunk).
template <int N, bool Table>
HWY_INLINE void try_vehicle_step_chunk(const VehicleLaneConstants<N>& c, VehicleLaneBatch<N>& b, std::size_t base) {
  using L = VehicleLayout<N>;
  using State = LaneVector<L::size>;
  LaneVehicle<N> m = load_vehicle(c, base);
  bool any_rails = false;
  for (int i = 0; i < N; ++i) {
    auto& rails = m.wheelset[std::size_t(i)].rails;
    rails.on = load(b.rail_on[i], base) != 0.0;
    rails.any = !no_lane(rails.on);
    any_rails = any_rails || rails.any;
  }
  std::array<TableLaneModel, Table ? N : 0> table;
  if constexpr (Table)
    for (int i = 0; i < N; ++i) {
      static_cast<LaneModel&>(table[std::size_t(i)]) = m.wheelset[std::size_t(i)];
      load_table(table[std::size_t(i)], c.wheelset[i], base);
    }
  LaneFlange branch[N];
  for (int i = 0; i < N; ++i) branch[i] = {load(b.flange_on[i], base) != 0.0, load(b.flange_offset[i], base)};
  // each wheelset's wheel angle at the stage's time, reused at the last two stages (one time)
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th[N], c_th[N];
  int stage = 0;  // the stepper calls sys at stages 2..7, in order (k1 is given)
  auto sys = [&](const State& x, State& dxdt, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      for (int i = 0; i < N; ++i) wheel_angle(c.wheelset[i], b.cells[i], base, t, s_th[i], c_th[i]);
      t_last = t;
    }
    if (any_rails) {
      for (int i = 0; i < N; ++i) {
        // the model the forces read: the table's copy of the wheelset's, or the wheelset's
        auto& rails = [&]() -> auto& {
          if constexpr (Table) return table[std::size_t(i)].rails;
          else return m.wheelset[std::size_t(i)].rails;
        }();
        if (!rails.any) continue;
        for (int j = 0; j < 2; ++j) {
          rails.y[j] = load(b.rail_y[i][stage][j], base);
          rails.dN[j] = load(b.rail_dN[i][stage][j], base);
        }
      }
    }
    ++stage;
    const auto s = vehicle_suspension<L>(m, x);
    for (int i = 0; i < N; ++i) {
      const LaneModel& mi = m.wheelset[std::size_t(i)];
      LaneState xi;
      for (int q = 0; q < n_state; ++q) xi[q] = x[L::wheelset_offset(i) + q];
      ForcesOf<Lanes, LaneFlange> f;
      if constexpr (Table) {
        const TableLaneModel& ti = table[std::size_t(i)];
        // the rigid contact's load: N0 + dN, plus m_w v^2 z_rail'' on a track (§28.5), as the
        // single wheelset's table lanes (try_table_step_chunk)
        evaluate_table_forces_on(ti, xi, t, s_th[i], c_th[i], lateral_relative_to_rails(ti, xi[Y], t), f,
                                 [&ti](int j, const UnbalanceForceOf<Lanes>& ub) HWY_ATTR {
                                   return ti.rails.any ? rail_loaded(ti, j, normal_load(ti, ub)) : normal_load(ti, ub);
                                 });
      } else {
        evaluate_forces_on<ContactPath::paper>(mi, xi, t, s_th[i], c_th[i], branch[i], f);
      }
      wheelset_slopes<L>(m, x, s, i, accelerations_on<ContactPath::paper>(mi, xi, f), dxdt);
    }
    frames_and_body_rhs<L>(m, x, s, dxdt);
  };
  State x0;
  batch_trial(sys, b, base, x0);
}

template <int N>
HWY_FLATTEN void TryVehicleSteps(const VehicleLaneConstants<N>& c, VehicleLaneBatch<N>& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) {
    if (b.table) try_vehicle_step_chunk<N, true>(c, b, base);
    else try_vehicle_step_chunk<N, false>(c, b, base);
  }
}
void TryBogieSteps(const VehicleLaneConstants<2>& c, VehicleLaneBatch<2>& b) { TryVehicleSteps(c, b); }
void TryCarSteps(const VehicleLaneConstants<4>& c, VehicleLaneBatch<4>& b) { TryVehicleSteps(c, b); }

}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();

#else  // the dispatch, once: each target's code beside the one lane_step.cpp chose

namespace wheelset::lanes {
namespace {

struct VehicleTargetCode {
  std::int64_t target;
  void (*bogie)(const VehicleLaneConstants<2>&, VehicleLaneBatch<2>&);
  void (*car)(const VehicleLaneConstants<4>&, VehicleLaneBatch<4>&);
};

constexpr VehicleTargetCode vehicle_target_code[] = {
#if HWY_TARGETS & HWY_AVX3
    {HWY_AVX3, N_AVX3::TryBogieSteps, N_AVX3::TryCarSteps},
#endif
#if HWY_TARGETS & HWY_AVX2
    {HWY_AVX2, N_AVX2::TryBogieSteps, N_AVX2::TryCarSteps},
#endif
#if HWY_TARGETS & HWY_SSE4
    {HWY_SSE4, N_SSE4::TryBogieSteps, N_SSE4::TryCarSteps},
#endif
#if HWY_TARGETS & HWY_SSSE3
    {HWY_SSSE3, N_SSSE3::TryBogieSteps, N_SSSE3::TryCarSteps},
#endif
#if HWY_TARGETS & HWY_EMU128
    {HWY_EMU128, N_EMU128::TryBogieSteps, N_EMU128::TryCarSteps},
#endif
#if HWY_TARGETS & HWY_SCALAR
    {HWY_SCALAR, N_SCALAR::TryBogieSteps, N_SCALAR::TryCarSteps},
#endif
};

// The code of the target lane_step.cpp's dispatcher chose (chosen()).
const VehicleTargetCode& chosen_vehicle_code() {
  const std::int64_t target = chosen().target;
  for (const VehicleTargetCode& v : vehicle_target_code)
    if (v.target == target) return v;
  return vehicle_target_code[std::size(vehicle_target_code) - 1];
}

}  // namespace

void try_vehicle_steps(const VehicleLaneConstants<2>& c, VehicleLaneBatch<2>& b) { chosen_vehicle_code().bogie(c, b); }
void try_vehicle_steps(const VehicleLaneConstants<4>& c, VehicleLaneBatch<4>& b) { chosen_vehicle_code().car(c, b); }

}  // namespace wheelset::lanes

#endif
