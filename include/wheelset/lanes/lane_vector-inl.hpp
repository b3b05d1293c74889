// The SIMD lanes as a number type: Lanes holds one double per run and has the operators and
// the free functions of model/number.hpp, so the physics templates of model/ and the stepper
// of integrate/ run in the lanes by instantiation (docs/architecture.md, "Physics for the
// scalar path and the lanes"). Every operation is the one IEEE operation of the scalar
// expression, lane by lane; with -ffp-contract=off (CMakeLists.txt) none is fused, so a
// lane's bits are the scalar path's.
//
// Highway's per-target header: included once per target from inside a file that
// hwy/foreach_target.h re-includes (lanes/lane_step.cpp), hence the toggled guard.
//
// The operators are inline but not always_inline: the generic templates are compiled
// without the target's instruction set (they are defined outside its pragma), and GCC
// refuses to force a target's function into them; once a template is inlined into the
// target's code, the operators inline there.

#if defined(WHEELSET_ANALYSIS_LANE_VECTOR_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef WHEELSET_ANALYSIS_LANE_VECTOR_INL_HPP_
#undef WHEELSET_ANALYSIS_LANE_VECTOR_INL_HPP_
#else
#define WHEELSET_ANALYSIS_LANE_VECTOR_INL_HPP_
#endif

#include <hwy/highway.h>

#include <cmath>
#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace wheelset::lanes {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using LaneTag = hn::ScalableTag<double>;
inline constexpr std::size_t lane_capacity = 8;  // the widest vector (AVX-512) in doubles

// One double per lane.
struct Lanes {
  hn::Vec<LaneTag> v;
  Lanes() = default;
  Lanes(double x) : v(hn::Set(LaneTag(), x)) {}  // every lane x (implicit: literals in the physics)
  explicit Lanes(hn::Vec<LaneTag> x) : v(x) {}
};

// One bool per lane (a comparison's result).
struct LaneMask {
  hn::Mask<LaneTag> m;
};

inline Lanes load(const double* row, std::size_t base) { return Lanes(hn::LoadU(LaneTag(), row + base)); }
inline void store(Lanes x, double* row, std::size_t base) { hn::StoreU(x.v, LaneTag(), row + base); }

inline Lanes operator+(Lanes a, Lanes b) { return Lanes(hn::Add(a.v, b.v)); }
inline Lanes operator-(Lanes a, Lanes b) { return Lanes(hn::Sub(a.v, b.v)); }
inline Lanes operator*(Lanes a, Lanes b) { return Lanes(hn::Mul(a.v, b.v)); }
inline Lanes operator/(Lanes a, Lanes b) { return Lanes(hn::Div(a.v, b.v)); }
inline Lanes operator-(Lanes a) { return Lanes(hn::Neg(a.v)); }
inline Lanes& operator+=(Lanes& a, Lanes b) { return a = a + b; }

inline LaneMask operator<(Lanes a, Lanes b) { return {hn::Lt(a.v, b.v)}; }
inline LaneMask operator>(Lanes a, Lanes b) { return {hn::Gt(a.v, b.v)}; }
inline LaneMask operator>=(Lanes a, Lanes b) { return {hn::Ge(a.v, b.v)}; }
inline LaneMask operator==(Lanes a, Lanes b) { return {hn::Eq(a.v, b.v)}; }
inline LaneMask operator!=(Lanes a, Lanes b) { return {hn::Ne(a.v, b.v)}; }

inline bool all_lanes(LaneMask c) { return hn::AllTrue(LaneTag(), c.m); }
inline bool no_lane(LaneMask c) { return hn::AllFalse(LaneTag(), c.m); }

inline Lanes select(LaneMask c, Lanes a, Lanes b) { return Lanes(hn::IfThenElse(c.m, a.v, b.v)); }

template <class First, class Second>
inline Lanes choose(LaneMask c, First&& first, Second&& second) {
  return select(c, first(), second());
}

template <class Rare>
inline Lanes select_else_rare(LaneMask c, Lanes a, Rare&& rare) {
  if (all_lanes(c)) return a;
  return select(c, a, rare());
}

inline Lanes abs(Lanes x) { return Lanes(hn::Abs(x.v)); }
inline Lanes sqrt(Lanes x) { return Lanes(hn::Sqrt(x.v)); }
// Trunc gives -0 for -1 < x < 0, the integer cast +0: adding +0 turns -0 into +0.
inline Lanes integer_part(Lanes x) { return Lanes(hn::Add(hn::Trunc(x.v), hn::Zero(LaneTag()))); }

// f applied lane by lane (a library function the vectors lack).
template <class F>
inline Lanes per_lane(Lanes x, F&& f) {
  alignas(64) double a[lane_capacity];
  hn::Store(x.v, LaneTag(), a);
  for (std::size_t i = 0; i < hn::Lanes(LaneTag()); ++i) a[i] = f(a[i]);
  return Lanes(hn::Load(LaneTag(), a));
}
inline Lanes sin(Lanes x) {
  return per_lane(x, [](double a) { return std::sin(a); });
}
inline Lanes cos(Lanes x) {
  return per_lane(x, [](double a) { return std::cos(a); });
}

// A fixed-size vector of lanes with the arithmetic the Runge-Kutta stage sums use
// (integrate/dormand_prince.hpp), element by element.
//
// Copied element by element: a vector of many elements (the track model's 22, 1408 bytes on
// AVX-512) copied as a whole is a block copy (rep movsq) that the compiler keeps even where the
// copy is a dead temporary, whereas the elements' copies are values it keeps in registers or
// drops (the stepper's stage sums assign and return such vectors, integrate/dormand_prince.hpp).
template <int n>
struct LaneVector {
  Lanes x[n];
  LaneVector() = default;
  LaneVector(const LaneVector& o) {
    for (int i = 0; i < n; ++i) x[i] = o.x[i];
  }
  LaneVector& operator=(const LaneVector& o) {
    for (int i = 0; i < n; ++i) x[i] = o.x[i];
    return *this;
  }
  Lanes& operator[](int i) { return x[i]; }
  const Lanes& operator[](int i) const { return x[i]; }
};

template <int n>
inline LaneVector<n> operator+(const LaneVector<n>& a, const LaneVector<n>& b) {
  LaneVector<n> r;
  for (int i = 0; i < n; ++i) r[i] = a[i] + b[i];
  return r;
}
template <int n>
inline LaneVector<n> operator*(Lanes s, const LaneVector<n>& a) {
  LaneVector<n> r;
  for (int i = 0; i < n; ++i) r[i] = s * a[i];
  return r;
}
template <int n>
inline LaneVector<n> operator*(double s, const LaneVector<n>& a) {
  return Lanes(s) * a;
}

}  // namespace HWY_NAMESPACE
}  // namespace wheelset::lanes
HWY_AFTER_NAMESPACE();

#endif  // the toggled guard
