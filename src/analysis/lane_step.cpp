// SIMD lanes of the Dormand-Prince trial step (analysis/lane_step.hpp). Compiled once per
// Highway target (hwy/foreach_target.h) and with -ffp-contract=off (CMakeLists.txt): every
// multiply and add below rounds on its own, as the scalar path (x86-64 baseline, no FMA)
// does, so each lane reproduces DormandPrince54::try_step and WheelsetSystem bit for bit.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/analysis/lane_step.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include <cpuid.h>

#include <cmath>
#include <iterator>
#include <limits>

#include "wheelset/analysis/lane_step.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/wheel_angle.hpp"

#include "wheelset/analysis/lane_vector-inl.hpp"  // once per target

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = LaneTag;
using V = hn::Vec<D>;

HWY_INLINE V load_v(const double* row, std::size_t base) { return hn::LoadU(D(), row + base); }

// sin(psi) as equations_of_motion.hpp's sin_yaw: the Taylor polynomial below 0.01 rad,
// std::sin lane by lane above (yaw angles are milliradians, so that is rare).
HWY_INLINE V sin_yaw(V psi) {
  const D d;
  const V p2 = hn::Mul(psi, psi);
  const V poly = hn::Mul(psi, hn::Add(hn::Set(d, 1.0), hn::Mul(p2, hn::Add(hn::Set(d, -1.0 / 6.0),
                                                                          hn::Mul(p2, hn::Set(d, 1.0 / 120.0))))));
  const auto small = hn::Lt(hn::Abs(psi), hn::Set(d, 0.01));
  if (hn::AllTrue(d, small)) return poly;
  alignas(64) double p[max_lanes], s[max_lanes];
  hn::Store(psi, d, p);
  hn::Store(poly, d, s);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i)
    if (!(std::abs(p[i]) < 0.01)) s[i] = std::sin(p[i]);
  return hn::Load(d, s);
}

// sin and cos of each lane's wheel angle at times t: WheelAngle::sincos's operations in its
// order (model/wheel_angle.hpp), with the grid point's sin/cos from the lane's cached cell.
HWY_INLINE void wheel_angle(const LaneConstants& c, LaneAngleCells& cells, std::size_t base, V t, V& s, V& co) {
  const D d;
  const V theta = hn::Add(hn::Mul(load_v(c.Omega, base), t), load_v(c.phase, base));
  const V q = hn::Mul(theta, hn::Set(d, WheelAngle::inv_cell));
  const V half = hn::IfThenElse(hn::Ge(q, hn::Zero(d)), hn::Set(d, 0.5), hn::Set(d, -0.5));
  // WheelAngle rounds through an integer cast, which never gives -0: + 0 turns Trunc's -0 to +0
  const V k = hn::Add(hn::Trunc(hn::Add(q, half)), hn::Zero(d));
  if (!hn::AllTrue(d, hn::Eq(k, load_v(cells.k, base)))) {
    alignas(64) double k_lane[max_lanes];
    hn::Store(k, d, k_lane);
    for (std::size_t i = 0; i < hn::Lanes(d); ++i)
      if (k_lane[i] != cells.k[base + i]) cells.refresh(base + i, k_lane[i]);
  }
  const V sa = load_v(cells.sin_a, base), ca = load_v(cells.cos_a, base);
  const V dd = hn::Sub(theta, load_v(cells.a, base));
  // WheelAngle's polynomials in z = d^2, Estrin's scheme: a - z b for a pair of coefficients
  const V z = hn::Mul(dd, dd), z2 = hn::Mul(z, z), z4 = hn::Mul(z2, z2);
  auto pair = [&](double a, double b) { return hn::Sub(hn::Set(d, a), hn::Mul(z, hn::Set(d, b))); };
  const V sd = hn::Mul(dd, hn::Add(hn::Add(pair(1.0, 1.0 / 6), hn::Mul(z2, pair(1.0 / 120, 1.0 / 5040))),
                                   hn::Mul(z4, pair(1.0 / 362880, 1.0 / 39916800))));
  const V cd = hn::Add(hn::Add(pair(1.0, 0.5), hn::Mul(z2, pair(1.0 / 24, 1.0 / 720))),
                       hn::Mul(z4, hn::Add(pair(1.0 / 40320, 1.0 / 3628800), hn::Mul(z2, hn::Set(d, 1.0 / 479001600)))));
  s = hn::Add(hn::Mul(sa, cd), hn::Mul(ca, sd));
  co = hn::Sub(hn::Mul(ca, cd), hn::Mul(sa, sd));
}

// The creep law's constants of the lanes [base, base + Lanes).
HWY_INLINE CreepConstantsOf<Lanes> creep_constants(const LaneConstants& c, std::size_t base) {
  return {load(c.Gpiab, base),         load(c.inv_h1, base),      load(c.inv_h2, base),    load(c.mu, base),
          load(c.Gpiab_over_mu, base), load(c.Gpiab_third, base), load(c.Gpiab_27th, base)};
}

// WheelsetSystem's right-hand side on the paper's path (equations_of_motion.hpp,
// evaluate_forces_on<ContactPath::paper> and accelerations_on) at a stage whose wheel angle
// has sine s_th and cosine c_th.
HWY_INLINE void rhs(const LaneConstants& c, const LaneBatch& b, std::size_t base, V s_th, V c_th, const V x[n_state],
                    V f[n_state]) {
  const V cos_beta = load_v(c.cos_beta, base), sin_beta = load_v(c.sin_beta, base);
  const V sin_v[2] = {s_th, hn::Add(hn::Mul(s_th, cos_beta), hn::Mul(c_th, sin_beta))};
  const V cos_v[2] = {c_th, hn::Sub(hn::Mul(c_th, cos_beta), hn::Mul(s_th, sin_beta))};
  const V inv_v = load_v(c.inv_v, base), b0 = load_v(c.b0, base);
  const V rbar = load_v(c.rbar, base), inv_rbar = load_v(c.inv_rbar, base), N0 = load_v(c.N0, base);
  const V y = x[Y];
  const V xi_x_common = hn::Mul(x[XDOT], inv_v);
  const V yaw_term = hn::Mul(hn::Mul(b0, x[PSIDOT]), inv_v);
  const V xi_y = hn::Sub(hn::Mul(x[YDOT], inv_v), x[PSI]);
  V Fx[2], Fy[2], Fcx[2];
  const CreepConstantsOf<Lanes> creep = creep_constants(c, base);
  for (int j = 0; j < 2; ++j) {
    const V r = hn::Add(rbar, hn::Mul(load_v(c.lambda_side[j], base), y));
    const V side_yaw = j == 0 ? yaw_term : hn::Neg(yaw_term);  // s_j * yaw_term, exact
    const V xi_x = hn::Add(hn::Sub(xi_x_common, side_yaw), hn::Mul(hn::Sub(rbar, r), inv_rbar));
    Fcx[j] = hn::Mul(load_v(c.neg_Fc[j], base), sin_v[j]);
    const V N = hn::Add(N0, hn::Mul(load_v(c.Fc[j], base), cos_v[j]));
    const CreepForceOf<Lanes> cf = creep_force(creep, Lanes(xi_x), Lanes(xi_y), Lanes(N));
    Fx[j] = cf.Fx.v;
    Fy[j] = cf.Fy.v;
  }
  const auto in_flange = hn::Ne(load_v(b.flange_on, base), hn::Zero(D()));
  const V F_flange =
      hn::IfThenElseZero(in_flange, hn::Mul(load_v(c.neg_k0, base), hn::Sub(y, load_v(b.flange_offset, base))));
  const V Fcx_sum = hn::Add(Fcx[LEFT], Fcx[RIGHT]);
  const V inv_m = load_v(c.inv_m, base);
  const V xddot = hn::Mul(hn::Add(hn::Add(hn::Sub(hn::Mul(load_v(c.neg_two_s_x, base), x[X]),
                                                  hn::Mul(load_v(c.two_k_x, base), x[XDOT])),
                                          Fcx_sum),
                                  hn::Add(Fx[LEFT], Fx[RIGHT])),
                          inv_m);
  const V yaw_moment = hn::Add(hn::Add(hn::Sub(hn::Mul(load_v(c.neg_yaw_stiffness, base), x[PSI]),
                                               hn::Mul(load_v(c.yaw_damping, base), x[PSIDOT])),
                                       hn::Mul(b0, hn::Sub(Fcx[RIGHT], Fcx[LEFT]))),
                               hn::Mul(b0, hn::Sub(Fx[RIGHT], Fx[LEFT])));
  const V yddot = hn::Mul(
      hn::Add(hn::Add(hn::Add(hn::Sub(hn::Mul(load_v(c.neg_two_s_y, base), y), hn::Mul(load_v(c.two_k_y, base), x[YDOT])),
                              F_flange),
                      hn::Mul(sin_yaw(x[PSI]), Fcx_sum)),
              hn::Add(Fy[LEFT], Fy[RIGHT])),
      inv_m);
  f[X] = x[XDOT];
  f[Y] = x[YDOT];
  f[PSI] = x[PSIDOT];
  f[XDOT] = xddot;
  f[YDOT] = yddot;
  f[PSIDOT] = hn::Mul(yaw_moment, load_v(c.inv_I, base));
}

using LaneState = LaneVector<n_state>;

// DormandPrince54::try_step for the lanes [base, base + Lanes): integrate's trial step and
// error norm instantiated with the lanes' types.
HWY_INLINE void try_step_chunk(const LaneConstants& c, LaneBatch& b, std::size_t base) {
  // the right-hand side at a stage; the last two stages are at one time (t0 + h), whose
  // wheel angle is reused, as WheelAngle::sincos reuses it
  Lanes t_last(std::numeric_limits<double>::quiet_NaN()), s_th, c_th;
  auto sys = [&](const LaneState& x, LaneState& f, Lanes t) HWY_ATTR {
    if (!all_lanes(t == t_last)) {
      wheel_angle(c, b.cells, base, t.v, s_th.v, c_th.v);
      t_last = t;
    }
    V xv[n_state], fv[n_state];
    for (int i = 0; i < n_state; ++i) xv[i] = x[i].v;
    rhs(c, b, base, s_th.v, c_th.v, xv, fv);
    for (int i = 0; i < n_state; ++i) f[i] = Lanes(fv[i]);
  };
  LaneState x0, k1;
  for (int i = 0; i < n_state; ++i) {
    x0[i] = load(b.x0[i], base);
    k1[i] = load(b.k[1][i], base);
  }
  const integrate::DormandPrinceTrial<LaneState> r =
      integrate::dormand_prince_trial(sys, x0, load(b.t0, base), load(b.h, base), k1);
  const LaneState* const k[] = {&r.k2, &r.k3, &r.k4, &r.k5, &r.k6, &r.k7};
  for (int i = 0; i < n_state; ++i) {
    store(r.err[i], b.err[i], base);
    store(r.x1[i], b.x1[i], base);
    for (int s = 2; s <= 7; ++s) store((*k[s - 2])[i], b.k[s][i], base);
  }
  store(integrate::detail::error_mean_square_6(r.err, x0, r.x1, Lanes(b.rtol), Lanes(b.atol)), b.err_mean_square, base);
}

// Flattened: the right-hand side, a lambda of the target's code, is called by the stepper's
// template (integrate/dormand_prince.hpp) at seven stages; left to the inliner it stays a
// call, and the stages then pass through memory.
HWY_FLATTEN void TrySteps(const LaneConstants& c, LaneBatch& b) {
  const std::size_t n = hn::Lanes(D());
  for (std::size_t base = 0; base < static_cast<std::size_t>(b.lanes); base += n) try_step_chunk(c, b, base);
}

int VectorLanes() { return static_cast<int>(hn::Lanes(D())); }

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
  int (*vector_lanes)();
};

// The CPU features of Highway's target strings (hwy/ops/set_macros-inl.h); GCC's
// __builtin_cpu_supports also checks that the OS saves the AVX and AVX-512 registers.
// clang 14's __builtin_cpu_supports does not know "f16c": CPUID leaf 1, ECX bit 29.
[[maybe_unused]] bool has_f16c() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(1, &a, &b, &c, &d) != 0 && (c & bit_F16C) != 0;
}
[[maybe_unused]] bool has_ssse3() { return __builtin_cpu_supports("ssse3"); }
[[maybe_unused]] bool has_sse4() {
  return has_ssse3() && __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2") &&
         __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("aes");
}
[[maybe_unused]] bool has_avx2() {
  return has_sse4() && __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("fma") &&
         has_f16c();
}
[[maybe_unused]] bool has_avx3() {
  return has_avx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
}
[[maybe_unused]] bool always() { return true; }

constexpr TargetCode target_code[] = {
#if HWY_TARGETS & HWY_AVX3
    {HWY_AVX3, has_avx3, N_AVX3::TrySteps, N_AVX3::VectorLanes},
#endif
#if HWY_TARGETS & HWY_AVX2
    {HWY_AVX2, has_avx2, N_AVX2::TrySteps, N_AVX2::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SSE4
    {HWY_SSE4, has_sse4, N_SSE4::TrySteps, N_SSE4::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SSSE3
    {HWY_SSSE3, has_ssse3, N_SSSE3::TrySteps, N_SSSE3::VectorLanes},
#endif
#if HWY_TARGETS & HWY_EMU128
    {HWY_EMU128, always, N_EMU128::TrySteps, N_EMU128::VectorLanes},
#endif
#if HWY_TARGETS & HWY_SCALAR
    {HWY_SCALAR, always, N_SCALAR::TrySteps, N_SCALAR::VectorLanes},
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

void try_steps(const LaneConstants& c, LaneBatch& b) { chosen().try_steps(c, b); }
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

void set_lane_model(LaneConstants& c, int lane, const Model& m) {
  const Parameters& p = m.p;
  c.inv_v[lane] = m.inv_v;
  c.b0[lane] = p.b0;
  for (int j = 0; j < 2; ++j) {
    c.lambda_side[j][lane] = wheel_sign[j] * p.lambda;
    c.neg_Fc[j][lane] = -m.F_c[j];
    c.Fc[j][lane] = m.F_c[j];
  }
  c.rbar[lane] = m.rbar;
  c.inv_rbar[lane] = m.inv_rbar;
  c.N0[lane] = p.N0;
  c.cos_beta[lane] = m.cos_beta;
  c.sin_beta[lane] = m.sin_beta;
  c.inv_h1[lane] = m.creep.inv_h1;
  c.inv_h2[lane] = m.creep.inv_h2;
  c.Gpiab[lane] = m.creep.Gpiab;
  c.mu[lane] = m.creep.mu;
  c.Gpiab_over_mu[lane] = m.creep.Gpiab_over_mu;
  c.Gpiab_third[lane] = m.creep.Gpiab_third;
  c.Gpiab_27th[lane] = m.creep.Gpiab_27th;
  c.neg_k0[lane] = -p.k0;
  c.neg_two_s_x[lane] = -m.two_s_x;
  c.two_k_x[lane] = m.two_k_x;
  c.neg_two_s_y[lane] = -m.two_s_y;
  c.two_k_y[lane] = m.two_k_y;
  c.neg_yaw_stiffness[lane] = -m.yaw_stiffness;
  c.yaw_damping[lane] = m.yaw_damping;
  c.inv_m[lane] = m.inv_m;
  c.inv_I[lane] = m.inv_I;
  c.Omega[lane] = m.Omega;
  c.phase[lane] = m.p.sigma_L;
}

}  // namespace wheelset::lanes
#endif  // HWY_ONCE
