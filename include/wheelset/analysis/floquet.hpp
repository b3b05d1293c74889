#pragma once
// Floquet multipliers of a periodic orbit from its monodromy matrix (docs/model.md §10),
// and the bifurcations they signal along a branch: a real multiplier through +1 (fold or
// branch point), through -1 (period doubling), a complex pair through the unit circle
// (torus / Neimark-Sacker).

#include <array>
#include <complex>
#include <string>

#include "wheelset/model/enum_names.hpp"
#include "wheelset/model/jacobian.hpp"

namespace wheelset {

struct FloquetMultipliers {
  std::array<std::complex<double>, state_size> mu{};  // sorted by decreasing modulus
  int trivial = -1;            // index in mu of the trivial multiplier 1 of an autonomous orbit, else -1
  double max_modulus = 0.0;    // largest modulus, the trivial multiplier excluded [-]
  std::complex<double> critical{0.0, 0.0};  // that multiplier
  // multipliers outside the unit circle (trivial excluded), by kind
  int n_out_real_positive = 0, n_out_real_negative = 0, n_out_complex = 0;
  bool stable() const noexcept { return max_modulus < 1.0; }
};

// Multipliers of the monodromy matrix M [-]. For an autonomous orbit pass the vector field
// f(x0) at its start: M f = f, and the multiplier whose eigenvector is most nearly parallel
// to f is the trivial one. `imag_tol` decides when a multiplier counts as real.
FloquetMultipliers floquet_multipliers(const StateMatrix& M, const State* flow_direction = nullptr,
                                       double imag_tol = 1e-7);

// A bifurcation of a periodic orbit: fold (real multiplier through +1), period_doubling
// (through -1), torus (complex pair); none between orbits with the same multipliers outside
// the unit circle.
enum class CycleBifurcation { none, fold, period_doubling, torus };

inline constexpr EnumName<CycleBifurcation> cycle_bifurcation_names[] = {
    {CycleBifurcation::none, "none"},
    {CycleBifurcation::fold, "fold"},
    {CycleBifurcation::period_doubling, "period_doubling"},
    {CycleBifurcation::torus, "torus"}};
constexpr std::span<const EnumName<CycleBifurcation>> enum_names(CycleBifurcation) noexcept {
  return cycle_bifurcation_names;
}

// The bifurcation signalled between two consecutive orbits of a branch.
CycleBifurcation multiplier_crossing(const FloquetMultipliers& a, const FloquetMultipliers& b);

}  // namespace wheelset
