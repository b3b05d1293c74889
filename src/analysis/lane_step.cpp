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

#include "wheelset/analysis/lane_step.hpp"
#include "wheelset/model/wheel_angle.hpp"

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

HWY_INLINE V load(const double* row, std::size_t base) { return hn::LoadU(D(), row + base); }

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
  const V theta = hn::Add(hn::Mul(load(c.Omega, base), t), load(c.phase, base));
  const V q = hn::Mul(theta, hn::Set(d, WheelAngle::inv_cell));
  const V half = hn::IfThenElse(hn::Ge(q, hn::Zero(d)), hn::Set(d, 0.5), hn::Set(d, -0.5));
  // WheelAngle rounds through an integer cast, which never gives -0: + 0 turns Trunc's -0 to +0
  const V k = hn::Add(hn::Trunc(hn::Add(q, half)), hn::Zero(d));
  if (!hn::AllTrue(d, hn::Eq(k, load(cells.k, base)))) {
    alignas(64) double k_lane[max_lanes];
    hn::Store(k, d, k_lane);
    for (std::size_t i = 0; i < hn::Lanes(d); ++i)
      if (k_lane[i] != cells.k[base + i]) cells.refresh(base + i, k_lane[i]);
  }
  const V sa = load(cells.sin_a, base), ca = load(cells.cos_a, base);
  const V dd = hn::Sub(theta, load(cells.a, base));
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

// Creep force of one wheel, creep_force() of contact/creep_force.hpp: (Fx, Fy) [N].
HWY_INLINE void creep_force(const LaneConstants& c, std::size_t base, V xi_x, V xi_y, V N, V& Fx, V& Fy) {
  const D d;
  const V c_u = hn::Div(load(c.Gpiab_over_mu, base), N);
  const V k_linear_c = hn::Mul(load(c.Gpiab_third, base), c_u);
  const V k_quadratic_c = hn::Mul(hn::Mul(load(c.Gpiab_27th, base), c_u), c_u);
  const V qx = hn::Mul(xi_x, load(c.inv_h1, base));
  const V qy = hn::Mul(xi_y, load(c.inv_h2, base));
  const V xi_R2 = hn::Add(hn::Mul(qx, qx), hn::Mul(qy, qy));
  const V xi_R = hn::Sqrt(xi_R2);
  const V u = hn::Mul(c_u, xi_R);
  const V k_linear =
      hn::Sub(hn::Add(load(c.Gpiab, base), hn::Mul(k_quadratic_c, xi_R2)), hn::Mul(k_linear_c, xi_R));
  const V k_saturated = hn::Div(hn::Mul(load(c.mu, base), N), xi_R);
  const V k = hn::IfThenElse(hn::Lt(u, hn::Set(d, 3.0)), k_linear, k_saturated);
  const auto loaded = hn::Gt(N, hn::Zero(d));  // a lifted wheel transmits no creep force
  Fx = hn::IfThenElseZero(loaded, hn::Mul(hn::Neg(k), qx));
  Fy = hn::IfThenElseZero(loaded, hn::Mul(hn::Neg(k), qy));
}

// WheelsetSystem's right-hand side on the paper's path (equations_of_motion.hpp,
// evaluate_forces_on<ContactPath::paper> and accelerations_on) at a stage whose wheel angle
// has sine s_th and cosine c_th.
HWY_INLINE void rhs(const LaneConstants& c, const LaneBatch& b, std::size_t base, V s_th, V c_th, const V x[n_state],
                    V f[n_state]) {
  const V cos_beta = load(c.cos_beta, base), sin_beta = load(c.sin_beta, base);
  const V sin_v[2] = {s_th, hn::Add(hn::Mul(s_th, cos_beta), hn::Mul(c_th, sin_beta))};
  const V cos_v[2] = {c_th, hn::Sub(hn::Mul(c_th, cos_beta), hn::Mul(s_th, sin_beta))};
  const V inv_v = load(c.inv_v, base), b0 = load(c.b0, base);
  const V rbar = load(c.rbar, base), inv_rbar = load(c.inv_rbar, base), N0 = load(c.N0, base);
  const V y = x[Y];
  const V xi_x_common = hn::Mul(x[XDOT], inv_v);
  const V yaw_term = hn::Mul(hn::Mul(b0, x[PSIDOT]), inv_v);
  const V xi_y = hn::Sub(hn::Mul(x[YDOT], inv_v), x[PSI]);
  V Fx[2], Fy[2], Fcx[2];
  for (int j = 0; j < 2; ++j) {
    const V r = hn::Add(rbar, hn::Mul(load(c.lambda_side[j], base), y));
    const V side_yaw = j == 0 ? yaw_term : hn::Neg(yaw_term);  // s_j * yaw_term, exact
    const V xi_x = hn::Add(hn::Sub(xi_x_common, side_yaw), hn::Mul(hn::Sub(rbar, r), inv_rbar));
    Fcx[j] = hn::Mul(load(c.neg_Fc[j], base), sin_v[j]);
    const V N = hn::Add(N0, hn::Mul(load(c.Fc[j], base), cos_v[j]));
    creep_force(c, base, xi_x, xi_y, N, Fx[j], Fy[j]);
  }
  const auto in_flange = hn::Ne(load(b.flange_on, base), hn::Zero(D()));
  const V F_flange =
      hn::IfThenElseZero(in_flange, hn::Mul(load(c.neg_k0, base), hn::Sub(y, load(b.flange_offset, base))));
  const V Fcx_sum = hn::Add(Fcx[LEFT], Fcx[RIGHT]);
  const V inv_m = load(c.inv_m, base);
  const V xddot = hn::Mul(hn::Add(hn::Add(hn::Sub(hn::Mul(load(c.neg_two_s_x, base), x[X]),
                                                  hn::Mul(load(c.two_k_x, base), x[XDOT])),
                                          Fcx_sum),
                                  hn::Add(Fx[LEFT], Fx[RIGHT])),
                          inv_m);
  const V yaw_moment = hn::Add(hn::Add(hn::Sub(hn::Mul(load(c.neg_yaw_stiffness, base), x[PSI]),
                                               hn::Mul(load(c.yaw_damping, base), x[PSIDOT])),
                                       hn::Mul(b0, hn::Sub(Fcx[RIGHT], Fcx[LEFT]))),
                               hn::Mul(b0, hn::Sub(Fx[RIGHT], Fx[LEFT])));
  const V yddot = hn::Mul(
      hn::Add(hn::Add(hn::Add(hn::Sub(hn::Mul(load(c.neg_two_s_y, base), y), hn::Mul(load(c.two_k_y, base), x[YDOT])),
                              F_flange),
                      hn::Mul(sin_yaw(x[PSI]), Fcx_sum)),
              hn::Add(Fy[LEFT], Fy[RIGHT])),
      inv_m);
  f[X] = x[XDOT];
  f[Y] = x[YDOT];
  f[PSI] = x[PSIDOT];
  f[XDOT] = xddot;
  f[YDOT] = yddot;
  f[PSIDOT] = hn::Mul(yaw_moment, load(c.inv_I, base));
}

// try_step's stage sum (x0 + h * sum_{i < n-1} a_i k_i) + (h a_n-1) k_n-1: the sum left to
// right as Eigen evaluates it, the newest slope added last.
template <int n>
HWY_INLINE V combine(V x0, V h, const double (&a)[n], const V (&k)[n]) {
  static_assert(n >= 2);
  V sum = hn::Mul(hn::Set(D(), a[0]), k[0]);
  for (int i = 1; i < n - 1; ++i) sum = hn::Add(sum, hn::Mul(hn::Set(D(), a[i]), k[i]));
  return hn::Add(hn::Add(x0, hn::Mul(h, sum)), hn::Mul(hn::Mul(h, hn::Set(D(), a[n - 1])), k[n - 1]));
}

// The trial step of DormandPrince54::try_step for the lanes [base, base + Lanes).
HWY_INLINE void try_step_chunk(const LaneConstants& c, LaneBatch& b, std::size_t base) {
  const D d;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  const V h = load(b.h, base), t0 = load(b.t0, base);
  // the wheel angle at try_step's stage time t0 + c_i h (stages 6 and 7: t0 + h)
  V s_th, c_th;
  auto angle_at = [&](double c_i) { wheel_angle(c, b.cells, base, hn::Add(t0, hn::Mul(hn::Set(d, c_i), h)), s_th, c_th); };
  // try_step's first stage is x0 + (h * a21) * k1: the product of the scalars comes first
  const V h_a21 = hn::Mul(h, hn::Set(d, 1.0 / 5));
  V x0[n_state], k[8][n_state], tmp[n_state];
  for (int i = 0; i < n_state; ++i) {
    x0[i] = load(b.x0[i], base);
    k[1][i] = load(b.k[1][i], base);
    tmp[i] = hn::Add(x0[i], hn::Mul(h_a21, k[1][i]));
  }
  angle_at(1.0 / 5);
  rhs(c, b, base, s_th, c_th, tmp, k[2]);
  for (int i = 0; i < n_state; ++i) tmp[i] = combine<2>(x0[i], h, {a31, a32}, {k[1][i], k[2][i]});
  angle_at(3.0 / 10);
  rhs(c, b, base, s_th, c_th, tmp, k[3]);
  for (int i = 0; i < n_state; ++i) tmp[i] = combine<3>(x0[i], h, {a41, a42, a43}, {k[1][i], k[2][i], k[3][i]});
  angle_at(4.0 / 5);
  rhs(c, b, base, s_th, c_th, tmp, k[4]);
  for (int i = 0; i < n_state; ++i)
    tmp[i] = combine<4>(x0[i], h, {a51, a52, a53, a54}, {k[1][i], k[2][i], k[3][i], k[4][i]});
  angle_at(8.0 / 9);
  rhs(c, b, base, s_th, c_th, tmp, k[5]);
  for (int i = 0; i < n_state; ++i)
    tmp[i] = combine<5>(x0[i], h, {a61, a62, a63, a64, a65}, {k[1][i], k[2][i], k[3][i], k[4][i], k[5][i]});
  wheel_angle(c, b.cells, base, hn::Add(t0, h), s_th, c_th);
  rhs(c, b, base, s_th, c_th, tmp, k[6]);
  V x1[n_state];
  for (int i = 0; i < n_state; ++i)
    x1[i] = combine<5>(x0[i], h, {b1, b3, b4, b5, b6}, {k[1][i], k[3][i], k[4][i], k[5][i], k[6][i]});
  rhs(c, b, base, s_th, c_th, x1, k[7]);  // at stage 6's time
  const V rtol = hn::Set(d, b.rtol), atol = hn::Set(d, b.atol);
  V q[n_state];  // squares of the scaled error
  for (int i = 0; i < n_state; ++i) {
    const double e[] = {e1, e3, e4, e5, e6, e7};
    const V ks[] = {k[1][i], k[3][i], k[4][i], k[5][i], k[6][i], k[7][i]};
    V sum = hn::Mul(hn::Set(d, e[0]), ks[0]);
    for (int j = 1; j < 5; ++j) sum = hn::Add(sum, hn::Mul(hn::Set(d, e[j]), ks[j]));
    // try_step's h (sum of the first five) + (h e7) k7
    const V err = hn::Add(hn::Mul(h, sum), hn::Mul(hn::Mul(h, hn::Set(d, e[5])), ks[5]));
    hn::StoreU(err, d, b.err[i] + base);
    hn::StoreU(x1[i], d, b.x1[i] + base);
    for (int s = 2; s <= 7; ++s) hn::StoreU(k[s][i], d, b.k[s][i] + base);
    // error_mean_square's scale atol + rtol std::max(|x0|, |x1|), std::max's NaN rule included
    const V a0 = hn::Abs(x0[i]), a1 = hn::Abs(x1[i]);
    const V r = hn::Mul(err, hn::Div(hn::Set(d, 1.0), hn::Add(atol, hn::Mul(rtol, hn::IfThenElse(hn::Lt(a0, a1), a1, a0)))));
    q[i] = hn::Mul(r, r);
  }
  // error_mean_square's order of the sum of squares (integrate/adaptive.hpp)
  const V sum_q = hn::Add(hn::Add(q[0], hn::Add(q[2], q[4])), hn::Add(q[1], hn::Add(q[3], q[5])));
  hn::StoreU(hn::Mul(sum_q, hn::Set(d, 1.0 / 6.0)), d, b.err_mean_square + base);
}

void TrySteps(const LaneConstants& c, LaneBatch& b) {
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
