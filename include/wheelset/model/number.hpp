#pragma once
// The operations the physics is written with, beyond + - * / and the comparisons, for
// double. The SIMD lanes define the same free functions for their vector type
// (lanes/lane_vector-inl.hpp), so a function template written with them is the scalar
// path when instantiated with double and several runs at once when instantiated with the
// lanes (docs/architecture.md, "Physics for the scalar path and the lanes"). For double,
// each of these is the plain C++ it replaces, so the scalar path's operations, and its bits,
// are those of the expression written out.
//
// A generic function takes sqrt, abs and sin as `using std::sqrt;` then sqrt(x): the lanes'
// overloads are found by argument-dependent lookup.

#include <cmath>

namespace wheelset {

// c ? a : b with both already computed (the lanes blend).
inline double select(bool c, double a, double b) noexcept { return c ? a : b; }

// c ? first() : second(): the scalar path computes one of them, the lanes both (and blend),
// so both must be cheap and free of side effects.
template <class First, class Second>
[[gnu::always_inline]] inline double choose(bool c, First&& first, Second&& second) noexcept {
  return c ? first() : second();
}

// c ? a : rare(), for a condition that holds nearly always and a costly rare case (a
// library function): the lanes call rare() only when some lane needs it.
template <class Rare>
[[gnu::always_inline]] inline double select_else_rare(bool c, double a, Rare&& rare) noexcept {
  return c ? a : rare();
}

// Whether c holds in every lane / in no lane (for the scalar path: c / !c).
inline bool all_lanes(bool c) noexcept { return c; }
inline bool no_lane(bool c) noexcept { return !c; }

// x rounded toward zero to an integer, never -0: the integer cast WheelAngle rounds with
// (|x| < 2^62).
inline double integer_part(double x) noexcept { return static_cast<double>(static_cast<long long>(x)); }

}  // namespace wheelset
