// SIMD lanes of the Dormand-Prince trial step (lanes/lane_step.hpp). The stepper and the
// paper's right-hand side are integrate/'s and model/'s templates instantiated with the lanes'
// number type (lanes/lane_vector-inl.hpp); this file loads each lane's constants, gives the
// templates the lanes' hooks (round wheels, a flange branch per lane, the wheel angle's grid
// cell per lane) and chooses the Highway target at run time. Compiled once per target
// (hwy/foreach_target.h) and with -ffp-contract=off (CMakeLists.txt): every multiply and add
// rounds on its own, as the scalar path (x86-64 baseline, no FMA) does, so each lane
// reproduces DormandPrince54::try_step and WheelsetSystem bit for bit.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/lanes/lane_step.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <type_traits>

#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/variational_lanes.hpp"
#include "wheelset/lanes/vehicle_lane_step.hpp"
#include "wheelset/lanes/work_lanes.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/model/cpu_features.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/track/system.hpp"
#include "wheelset/model/wheel_angle.hpp"

#include "wheelset/lanes/lane_vector-inl.hpp"  // once per target

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The track model's constants (docs/model.md §17) under TrackConstants' names
// (model/track/constants.hpp), so that the templates of model/track/system.hpp read them.
struct LaneTrackConstants {
  struct {
    Lanes C_H, k_pz, c_pz, k_p, c_p, k_b, c_b, k_f, c_f;
  } v;
  Lanes N0, b0, d, delta0, inv_mass, inv_I_x, inv_m_r, inv_m_s, inv_m_b;
};

// The constants of Model that the paper's right-hand side reads, one lane per run, under
// Model's names (model/wheelset_model.hpp), so that the templates of
// model/equations_of_motion.hpp read them from either.
struct LaneModel {
  struct {
    Lanes b0, lambda, N0, k0, delta;
  } p;
  Lanes inv_v, rbar, inv_rbar, half_radius_difference, F_c[2], cos_beta, sin_beta;
  Lanes two_s_x, two_k_x, two_s_y, two_k_y, yaw_stiffness, yaw_damping, inv_m, inv_I;
  CreepConstantsOf<Lanes> creep;
  // the rails at the stage being evaluated (docs/model.md §28.5); any: a lane of the chunk is
  // on an irregular track (else the hooks below are the ideal track's, as without them)
  struct {
    bool any = false;
    LaneMask on;
    Lanes y[2], dN[2];
  } rails;
  LaneTrackConstants track;  // loaded for the track model's runs only (load_track)
};

HWY_INLINE LaneModel load_model(const LaneConstants& c, std::size_t base) {
  auto l = [base](const double* row) HWY_ATTR { return load(row, base); };
  LaneModel m;
  m.p = {l(c.b0), l(c.lambda), l(c.N0), l(c.k0), l(c.delta)};
  m.inv_v = l(c.inv_v);
  m.rbar = l(c.rbar);
  m.inv_rbar = l(c.inv_rbar);
  m.half_radius_difference = l(c.half_radius_difference);
  m.F_c[LEFT] = l(c.F_c[LEFT]);
  m.F_c[RIGHT] = l(c.F_c[RIGHT]);
  m.cos_beta = l(c.cos_beta);
  m.sin_beta = l(c.sin_beta);
  m.two_s_x = l(c.two_s_x);
  m.two_k_x = l(c.two_k_x);
  m.two_s_y = l(c.two_s_y);
  m.two_k_y = l(c.two_k_y);
  m.yaw_stiffness = l(c.yaw_stiffness);
  m.yaw_damping = l(c.yaw_damping);
  m.inv_m = l(c.inv_m);
  m.inv_I = l(c.inv_I);
  m.creep = {l(c.Gpiab), l(c.inv_h1), l(c.inv_h2), l(c.mu), l(c.Gpiab_over_mu), l(c.Gpiab_third), l(c.Gpiab_27th)};
  return m;
}

HWY_INLINE LaneTrackConstants load_track(const LaneConstants& c, std::size_t base) {
  auto l = [base](const double* row) HWY_ATTR { return load(row, base); };
  LaneTrackConstants t;
  t.v = {l(c.C_H), l(c.k_pz), l(c.c_pz), l(c.k_p), l(c.c_p), l(c.k_b), l(c.c_b), l(c.k_f), l(c.c_f)};
  t.N0 = l(c.track_N0);
  t.b0 = l(c.track_b0);
  t.d = l(c.track_d);
  t.delta0 = l(c.delta0);
  t.inv_mass = l(c.inv_mass);
  t.inv_I_x = l(c.inv_I_x);
  t.inv_m_r = l(c.inv_m_r);
  t.inv_m_s = l(c.inv_m_s);
  t.inv_m_b = l(c.inv_m_b);
  return t;
}

// The paper's and the table's lanes hold round wheels (lanes_apply, lanes/attractor_lanes.hpp;
// the work lanes' worn wheels have their own overload, work_step-inl.hpp), with the measured
// wheels' radius difference as the scalar path's centred_radii (docs/model.md §1.1).
inline std::array<Lanes, 2> centred_radii(const LaneModel& m, Lanes) {
  return {m.rbar + m.half_radius_difference, m.rbar - m.half_radius_difference};
}

// The rail hooks of model/irregularity/rail_hook.hpp for the lanes: the wheelset relative to
// each rail, y - y_rail,j (y itself on the ideal track: a lane there has y_rail = 0, and
// y - 0 is y), and the rigid contact's load N + m_w v^2 z_rail,j'' where a lane has a track.
inline std::array<Lanes, 2> lateral_relative_to_rails(const LaneModel& m, Lanes y, Lanes) {
  if (!m.rails.any) return {y, y};
  return {y - m.rails.y[LEFT], y - m.rails.y[RIGHT]};
}
inline Lanes rail_loaded(const LaneModel& m, int j, Lanes N) { return select(m.rails.on, N + m.rails.dN[j], N); }

// The flange branch of each lane: whether a flange is in contact, and where (delta on the
// left branch, -delta on the right, model/contact/flange_force.hpp).
struct LaneFlange {
  LaneMask on;
  Lanes contact;
};
inline Lanes flange_force(Lanes y, Lanes k0, Lanes, const LaneFlange& branch) {
  return select(branch.on, flange_spring_force(y, k0, branch.contact), 0.0);
}
// The displacement the flange spring acts on: relative to the right rail on the right branch
// (offset -delta), to the left rail otherwise, as rail_hook.hpp's flange_displacement.
inline Lanes flange_displacement(const std::array<Lanes, 2>& y_rail, const LaneFlange& branch) {
  return select(branch.contact < 0.0, y_rail[RIGHT], y_rail[LEFT]);
}

// sin and cos of each lane's wheel angle at times t: WheelAngle::sincos's steps
// (model/wheel_angle.hpp), with the grid point's sin/cos from the lane's cached cell.
HWY_INLINE void wheel_angle(const LaneConstants& c, LaneAngleCells& cells, std::size_t base, Lanes t, Lanes& s,
                            Lanes& co) {
  const Lanes theta = load(c.Omega, base) * t + load(c.phase, base);
  const Lanes k = WheelAngle::nearest_grid_index(theta);
  if (!all_lanes(k == load(cells.k, base))) {
    alignas(64) double k_lane[max_lanes];
    store(k, k_lane, 0);
    for (std::size_t i = 0; i < hn::Lanes(LaneTag()); ++i)
      if (k_lane[i] != cells.k[base + i]) cells.refresh(base + i, k_lane[i]);
  }
  WheelAngle::sincos_near(theta - load(cells.a, base), load(cells.sin_a, base), load(cells.cos_a, base), s, co);
}

using LaneState = LaneVector<n_state>;

// One Dormand-Prince trial of the lanes [base, base + Lanes) of a batch (LaneBatch,
// TrackLaneBatch: their x0, t0, h, k[1] in, k[2..7], x1, err out) with right-hand side sys;
// x0 is the loaded start, for the caller's error norm.
template <class StateV, class Batch, class Sys>
HWY_INLINE integrate::DormandPrinceTrial<StateV> batch_trial(Sys& sys, Batch& b, std::size_t base, StateV& x0) {
  constexpr int n = static_cast<int>(std::extent_v<decltype(Batch::x0)>);
  StateV k1;
  for (int i = 0; i < n; ++i) {
    x0[i] = load(b.x0[i], base);
    k1[i] = load(b.k[1][i], base);
  }
  const integrate::DormandPrinceTrial<StateV> r =
      integrate::dormand_prince_trial(sys, x0, load(b.t0, base), load(b.h, base), k1);
  const StateV* const k[] = {&r.k2, &r.k3, &r.k4, &r.k5, &r.k6, &r.k7};
  for (int i = 0; i < n; ++i) {
    store(r.err[i], b.err[i], base);
    store(r.x1[i], b.x1[i], base);
    for (int s = 2; s <= 7; ++s) store((*k[s - 2])[i], b.k[s][i], base);
  }
  return r;
}

// DormandPrince54::try_step on a LaneBatch for the lanes [base, base + Lanes) with
// WheelsetSystem's right-hand side from the forces forces(x, t, s_th, c_th, f) on the model's
// constants m (LaneModel, or the table's model of table_lane_step-inl.hpp): the templates of
// integrate/ and model/ instantiated with the lanes' types.
template <class M, class EvaluateForces>
HWY_INLINE void try_batch_chunk(M& m, const LaneConstants& c, LaneBatch& b, std::size_t base,
                                EvaluateForces&& forces) {
  m.rails.on = load(b.rail_on, base) != 0.0;
  m.rails.any = !no_lane(m.rails.on);
  // WheelsetSystem::rhs_on; the last two stages are at one time (t0 + h), whose wheel angle
  // is reused, as WheelAngle::sincos reuses it. s_th, c_th are set at the first stage (t_last
  // NaN equals no t); zeroed only because GCC cannot see that through the lanes' test
  // (-Wmaybe-uninitialized where the table's kernel inlines this trial; hn::Undefined keeps it)
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th(0.0), c_th(0.0);
  int stage = 0;  // the stepper calls sys at stages 2..7, in order (k1 is given)
  auto sys = [&](const LaneState& x, LaneState& dxdt, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      wheel_angle(c, b.cells, base, t, s_th, c_th);
      t_last = t;
    }
    if (m.rails.any) {
      for (int j = 0; j < 2; ++j) {
        m.rails.y[j] = load(b.rail_y[stage][j], base);
        m.rails.dN[j] = load(b.rail_dN[stage][j], base);
      }
    }
    ++stage;
    ForcesOf<Lanes, LaneFlange> f;
    forces(x, t, s_th, c_th, f);
    rhs_from_forces_on<ContactPath::paper>(m, x, f, dxdt);
  };
  LaneState x0;
  const integrate::DormandPrinceTrial<LaneState> r = batch_trial(sys, b, base, x0);
  store(integrate::detail::error_mean_square_6(r.err, x0, r.x1, Lanes(b.rtol), Lanes(b.atol)), b.err_mean_square, base);
}

// The paper's path (docs/model.md §3-7), each lane on its flange branch.
HWY_INLINE void try_step_chunk(const LaneConstants& c, LaneBatch& b, std::size_t base) {
  LaneModel m = load_model(c, base);
  const LaneFlange branch{load(b.flange_on, base) != 0.0, load(b.flange_offset, base)};
  try_batch_chunk(m, c, b, base,
                  [&](const LaneState& x, Lanes t, Lanes s_th, Lanes c_th, ForcesOf<Lanes, LaneFlange>& f) HWY_ATTR {
                    evaluate_forces_on<ContactPath::paper>(m, x, t, s_th, c_th, branch, f);
                  });
}

using TrackLaneState = LaneVector<n_track_state>;

// DormandPrince54::try_step with TrackWheelsetSystem's right-hand side (locked, the paper's
// contact path) for the lanes [base, base + Lanes), on the ideal track or an irregular one.
HWY_INLINE void try_track_step_chunk(const LaneConstants& c, TrackLaneBatch& b, std::size_t base) {
  LaneModel m = load_model(c, base);
  m.track = load_track(c, base);
  const LaneFlange branch{load(b.flange_on, base) != 0.0, load(b.flange_offset, base)};
  m.rails.on = load(b.rail_on, base) != 0.0;
  m.rails.any = !no_lane(m.rails.on);
  const LaneMask contact[2] = {load(b.in_contact[LEFT], base) != 0.0, load(b.in_contact[RIGHT], base) != 0.0};
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th, c_th;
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
    ForcesOf<Lanes, LaneFlange> f;
    Lanes N[2];
    track_rhs_on<ContactPath::paper>(m, x, t, s_th, c_th, branch, contact, lateral_relative_to_rails(m, x[Y], t),
                                     m.rails.any ? static_cast<const Lanes*>(rail_z) : nullptr, f, N, dxdt);
  };
  TrackLaneState x0;
  batch_trial(sys, b, base, x0);
}

HWY_FLATTEN void TryTrackSteps(const LaneConstants& c, TrackLaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_track_step_chunk(c, b, base);
}

// Flattened: the right-hand side, a lambda of the target's code, is called by the stepper's
// template (integrate/dormand_prince.hpp) at seven stages; left to the inliner it stays a
// call, and the stages then pass through memory.
HWY_FLATTEN void TrySteps(const LaneConstants& c, LaneBatch& b) {
  const std::size_t n = hn::Lanes(LaneTag());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_step_chunk(c, b, base);
}

#include "src/lanes/work_step-inl.hpp"  // the wheelset with its frictional work, on worn wheels
#include "src/lanes/variational_step-inl.hpp"  // the variational equations of shooting and continuation
}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();

#include "src/lanes/table_lane_step-inl.hpp"  // once per target: the contact table's trial
#include "src/lanes/table_track_lane_step-inl.hpp"  // once per target: the track model on the table
#include "src/lanes/vehicle_lane_step-inl.hpp"  // once per target: the bogie's and the car's trial

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {

int VectorLanes() { return static_cast<int>(hn::Lanes(LaneTag())); }

}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wheelset::lanes {

namespace {

// The code of each target Highway compiled this file for, best first. The choice among them
// is made here rather than by HWY_DYNAMIC_DISPATCH, so the library needs no libhwy.so:
// its load-time initialiser runs an instruction (rdtscp) that valgrind cannot execute, and
// callgrind must keep working on the binaries (scripts/callgrind-counts.sh).
struct TargetCode {
  std::int64_t target;
  bool (*supported)();
  void (*try_steps)(const LaneConstants&, LaneBatch&);
  void (*try_track_steps)(const LaneConstants&, TrackLaneBatch&);
  void (*try_work_steps)(const LaneConstants&, WorkLaneBatch&);
  void (*try_table_steps)(const LaneConstants&, LaneBatch&);
  void (*try_table_track_steps)(const LaneConstants&, TrackLaneBatch&);
  int (*vector_lanes)();
};

using cpu::always, cpu::has_avx2, cpu::has_avx3, cpu::has_sse4, cpu::has_ssse3;  // model/cpu_features.hpp

constexpr TargetCode target_code[] = {
#if HWY_TARGETS & HWY_AVX3
    {HWY_AVX3, has_avx3, N_AVX3::TrySteps, N_AVX3::TryTrackSteps, N_AVX3::TryWorkSteps, N_AVX3::TryTableSteps, N_AVX3::TryTableTrackSteps,
     N_AVX3::VectorLanes},
#endif
#if HWY_TARGETS & HWY_AVX2
    {HWY_AVX2, has_avx2, N_AVX2::TrySteps, N_AVX2::TryTrackSteps, N_AVX2::TryWorkSteps, N_AVX2::TryTableSteps, N_AVX2::TryTableTrackSteps,
     N_AVX2::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SSE4
    {HWY_SSE4, has_sse4, N_SSE4::TrySteps, N_SSE4::TryTrackSteps, N_SSE4::TryWorkSteps, N_SSE4::TryTableSteps, N_SSE4::TryTableTrackSteps,
     N_SSE4::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SSSE3
    {HWY_SSSE3, has_ssse3, N_SSSE3::TrySteps, N_SSSE3::TryTrackSteps, N_SSSE3::TryWorkSteps, N_SSSE3::TryTableSteps, N_SSSE3::TryTableTrackSteps,
     N_SSSE3::VectorLanes},
#endif
#if HWY_TARGETS & HWY_EMU128
    {HWY_EMU128, always, N_EMU128::TrySteps, N_EMU128::TryTrackSteps, N_EMU128::TryWorkSteps, N_EMU128::TryTableSteps, N_EMU128::TryTableTrackSteps,
     N_EMU128::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SCALAR
    {HWY_SCALAR, always, N_SCALAR::TrySteps, N_SCALAR::TryTrackSteps, N_SCALAR::TryWorkSteps, N_SCALAR::TryTableSteps, N_SCALAR::TryTableTrackSteps,
     N_SCALAR::VectorLanes},
#endif
};

std::int64_t forced = 0;  // force_target's choice (0: none)

// The best supported target (or the forced one).
const TargetCode& chosen() {
  static const TargetCode* best = [] {
    for (const TargetCode& c : target_code)
      if (c.supported()) return &c;
    return &target_code[std::size(target_code) - 1];
  }();
  if (forced != 0)
    for (const TargetCode& c : target_code)
      if (c.target == forced) return c;
  return *best;
}

}  // namespace
}  // namespace wheelset::lanes

#include "src/lanes/variational_dispatch-inl.hpp"  // its own table of targets

namespace wheelset::lanes {

void try_steps(const LaneConstants& c, LaneBatch& b) { chosen().try_steps(c, b); }
void try_track_steps(const LaneConstants& c, TrackLaneBatch& b) { chosen().try_track_steps(c, b); }
void try_work_steps(const LaneConstants& c, WorkLaneBatch& b) { chosen().try_work_steps(c, b); }
void try_table_steps(const LaneConstants& c, LaneBatch& b) { chosen().try_table_steps(c, b); }
void try_table_track_steps(const LaneConstants& c, TrackLaneBatch& b) { chosen().try_table_track_steps(c, b); }
int vector_lanes() { return chosen().vector_lanes(); }

std::int64_t supported_targets() {
  std::int64_t mask = 0;
  for (const TargetCode& c : target_code)
    if (c.supported()) mask |= c.target;
  return mask;
}

void force_target(std::int64_t target) { forced = (supported_targets() & target) == target ? target : 0; }

const char* target_name(std::int64_t target) { return hwy::TargetName(target); }

void LaneAngleCells::refresh(std::size_t lane, double cell_k) noexcept {
  k[lane] = cell_k;
  WheelAngle::grid_point(cell_k, a[lane], sin_a[lane], cos_a[lane]);
}

void set_lane_step(LaneBatch& b, int lane, const State& x0, const State& k1, double t0, double h,
                   FlangeBranch branch, double delta) {
  b.t0[lane] = t0;
  b.h[lane] = h;
  for (int r = 0; r < n_state; ++r) {
    b.x0[r][lane] = x0[r];
    b.k[1][r][lane] = k1[r];
  }
  b.flange_on[lane] = branch == FlangeBranch::Free ? 0.0 : 1.0;
  b.flange_offset[lane] = branch == FlangeBranch::Left ? delta : (branch == FlangeBranch::Right ? -delta : 0.0);
}

void set_track_lane_step(TrackLaneBatch& b, int lane, const TrackState& x0, const TrackState& k1, double t0, double h,
                         FlangeBranch branch, double delta, bool in_contact_left, bool in_contact_right) {
  b.t0[lane] = t0;
  b.h[lane] = h;
  for (int r = 0; r < n_track_state; ++r) {
    b.x0[r][lane] = x0[r];
    b.k[1][r][lane] = k1[r];
  }
  b.flange_on[lane] = branch == FlangeBranch::Free ? 0.0 : 1.0;
  b.flange_offset[lane] = branch == FlangeBranch::Left ? delta : (branch == FlangeBranch::Right ? -delta : 0.0);
  b.in_contact[LEFT][lane] = in_contact_left ? 1.0 : 0.0;
  b.in_contact[RIGHT][lane] = in_contact_right ? 1.0 : 0.0;
}

namespace {

// The rails of lane `lane` at the stage times of its trial (t0, h): read(t) is the scalar
// right-hand side's own reading at t (model/irregularity/rail_hook.hpp), the lateral positions
// into rail_y and the vertical quantity the right-hand side adds into `vertical`. Without an
// irregularity the lane is on the ideal track.
template <class Read>
void set_stage_rails(double (&rail_y)[6][2][max_lanes], double (&vertical)[6][2][max_lanes],
                     double (&rail_on)[max_lanes], int lane, bool irregular, double t0, double h, Read&& read) {
  if (!irregular) {
    // a lane on the ideal track beside irregular ones reads y - 0 (= y): clear what a run on
    // a track left in this column
    if (rail_on[lane] != 0.0)
      for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 2; ++j) rail_y[k][j][lane] = vertical[k][j][lane] = 0.0;
    rail_on[lane] = 0.0;
    return;
  }
  rail_on[lane] = 1.0;
  // the stage times of integrate::dormand_prince_trial, computed as it computes them
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  const double t[6] = {t0 + c2 * h, t0 + c3 * h, t0 + c4 * h, t0 + c5 * h, t0 + h, t0 + h};
  for (int k = 0; k < 6; ++k) {
    const RailReading r = read(t[k]);
    for (int j = 0; j < 2; ++j) {
      rail_y[k][j][lane] = r.lateral[j];
      vertical[k][j][lane] = r.vertical[j];
    }
  }
}

}  // namespace

void set_lane_rails(LaneBatch& b, int lane, const Model& m, double t0, double h) {
  set_rigid_lane_rails(b.rail_y, b.rail_dN, b.rail_on, lane, m, t0, h);
}

void set_rigid_lane_rails(double (&rail_y)[6][2][max_lanes], double (&rail_dN)[6][2][max_lanes],
                          double (&rail_on)[max_lanes], int lane, const Model& m, double t0, double h) {
  // the rigid contact's loads from the rails' curvatures
  set_stage_rails(rail_y, rail_dN, rail_on, lane, m.irregularity != nullptr, t0, h, [&m](double t) {
    const RailReading r = rigid_model_rails(m, t);
    return RailReading{r.lateral, rail_curvature_loads(m, r.vertical)};
  });
}

void set_track_lane_rails(TrackLaneBatch& b, int lane, const Model& m, double t0, double h) {
  // the rails' heights under the Hertz contacts
  set_stage_rails(b.rail_y, b.rail_z, b.rail_on, lane, m.irregularity != nullptr, t0, h,
                  [&m](double t) { return track_model_rails(m, t); });
}

void set_lane_model(LaneConstants& c, int lane, const Model& m) {
  const Parameters& p = m.p;
  c.b0[lane] = p.b0;
  c.lambda[lane] = p.lambda;
  c.N0[lane] = p.N0;
  c.k0[lane] = p.k0;
  c.delta[lane] = p.delta;
  c.inv_v[lane] = m.inv_v;
  c.rbar[lane] = m.rbar;
  c.inv_rbar[lane] = m.inv_rbar;
  c.half_radius_difference[lane] = m.half_radius_difference;
  for (int j = 0; j < 2; ++j) c.F_c[j][lane] = m.F_c[j];
  c.cos_beta[lane] = m.cos_beta;
  c.sin_beta[lane] = m.sin_beta;
  c.two_s_x[lane] = m.two_s_x;
  c.two_k_x[lane] = m.two_k_x;
  c.two_s_y[lane] = m.two_s_y;
  c.two_k_y[lane] = m.two_k_y;
  c.yaw_stiffness[lane] = m.yaw_stiffness;
  c.yaw_damping[lane] = m.yaw_damping;
  c.inv_m[lane] = m.inv_m;
  c.inv_I[lane] = m.inv_I;
  c.Gpiab[lane] = m.creep.Gpiab;
  c.inv_h1[lane] = m.creep.inv_h1;
  c.inv_h2[lane] = m.creep.inv_h2;
  c.mu[lane] = m.creep.mu;
  c.Gpiab_over_mu[lane] = m.creep.Gpiab_over_mu;
  c.Gpiab_third[lane] = m.creep.Gpiab_third;
  c.Gpiab_27th[lane] = m.creep.Gpiab_27th;
  c.Omega[lane] = m.Omega;
  c.phase[lane] = p.sigma_L;
  const TrackConstants& t = m.track;
  c.C_H[lane] = t.v.C_H;
  c.k_pz[lane] = t.v.k_pz;
  c.c_pz[lane] = t.v.c_pz;
  c.k_p[lane] = t.v.k_p;
  c.c_p[lane] = t.v.c_p;
  c.k_b[lane] = t.v.k_b;
  c.c_b[lane] = t.v.c_b;
  c.k_f[lane] = t.v.k_f;
  c.c_f[lane] = t.v.c_f;
  c.track_N0[lane] = t.N0;
  c.track_b0[lane] = t.b0;
  c.track_d[lane] = t.d;
  c.delta0[lane] = t.delta0;
  c.inv_mass[lane] = t.inv_mass;
  c.inv_I_x[lane] = t.inv_I_x;
  c.inv_m_r[lane] = t.inv_m_r;
  c.inv_m_s[lane] = t.inv_m_s;
  c.inv_m_b[lane] = t.inv_m_b;
  c.table[lane] = m.p.contact_table.get();
  const TableLaw law = table_law(m);
  c.table_G_pi[lane] = law.G_pi;
  c.table_mu[lane] = law.mu;
  c.table_hertz[lane] = law.hertz ? 1.0 : 0.0;
}

}  // namespace wheelset::lanes

#define WHEELSET_VEHICLE_LANES_DISPATCH
#include "src/lanes/vehicle_lane_step-inl.hpp"  // the bogie's and the car's dispatch
#endif  // HWY_ONCE
