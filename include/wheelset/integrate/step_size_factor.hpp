#pragma once
// x^(-1/10) for the step-size controller, whose factor is safety * err^(-1/5) with err the
// RMS of the scaled error, that is safety * s^(-1/10) of its mean square s (adaptive.hpp).
//
// Why not std::pow or exp2(-0.1 log2 s): the factor sits on the path from one step to the
// next (the next step's first stage needs h), and two table look-ups and a short polynomial
// wait less than two library calls in a row (docs/performance.md, "The step-to-step path").
// It splits
// s = m 2^e (1 <= m < 2), e = 10 q + r (0 <= r < 10) and m = c_j (1 + d) with c_j the centre
// of m's 32nd of [1, 2) and |d| <= 1/65:
//   s^(-1/10) = 2^(-q) 2^(-r/10) c_j^(-1/10) (1 + d)^(-1/10),
// the last factor by its Taylor polynomial of degree 6 (first omitted term below 4.3e-15).
// Relative error against std::pow below 1e-14 over the normal doubles
// (tests/unit/test_step_size_factor.cpp); outside them, and for inf and NaN, the library's.

#include <bit>
#include <cmath>
#include <cstdint>

namespace wheelset::integrate {

namespace detail {

// 1/c_j = 64/(65 + 2j), the inverse centres of the 32 cells of [1, 2)
inline constexpr double cell_inverse[32] = {
    64.0 / 65, 64.0 / 67, 64.0 / 69, 64.0 / 71, 64.0 / 73, 64.0 / 75, 64.0 / 77, 64.0 / 79,
    64.0 / 81, 64.0 / 83, 64.0 / 85, 64.0 / 87, 64.0 / 89, 64.0 / 91, 64.0 / 93, 64.0 / 95,
    64.0 / 97, 64.0 / 99, 64.0 / 101, 64.0 / 103, 64.0 / 105, 64.0 / 107, 64.0 / 109, 64.0 / 111,
    64.0 / 113, 64.0 / 115, 64.0 / 117, 64.0 / 119, 64.0 / 121, 64.0 / 123, 64.0 / 125, 64.0 / 127};

// c_j^(-1/10), correctly rounded (50-digit decimal arithmetic; the test checks them
// against std::pow)
inline constexpr double cell_tenth_root[32] = {
    0x1.ff34f0e4135c9p-1, 0x1.fda8f03d2ea5fp-1, 0x1.fc29bb0e5d1b4p-1, 0x1.fab68d0e60791p-1,
    0x1.f94eb2d6109b4p-1, 0x1.f7f18801edb0ap-1, 0x1.f69e7593d8376p-1, 0x1.f554f08ae888dp-1,
    0x1.f41478a926dd0p-1, 0x1.f2dc976051f3dp-1, 0x1.f1acdee009771p-1, 0x1.f084e940a086dp-1,
    0x1.ef6457c6a03d2p-1, 0x1.ee4ad23ba2287p-1, 0x1.ed380659aec39p-1, 0x1.ec2ba746b938bp-1,
    0x1.eb256d1e2c98cp-1, 0x1.ea251486ca88ap-1, 0x1.e92a5e535af7cp-1, 0x1.e8350f2ce1edep-1,
    0x1.e744ef453da46p-1, 0x1.e659ca1135647p-1, 0x1.e5736e0922253p-1, 0x1.e491ac6f75a5dp-1,
    0x1.e3b4591c7c75cp-1, 0x1.e2db4a4ecbbcap-1, 0x1.e206587fdd146p-1, 0x1.e1355e3c69e74p-1,
    0x1.e068380024d56p-1, 0x1.df9ec4147afcep-1, 0x1.ded8e27210db0p-1, 0x1.de1674a4b7147p-1};

// 2^(-r/10) for r = 0..9, correctly rounded
inline constexpr double tenth_power_of_half[10] = {
    0x1.0000000000000p+0, 0x1.ddb680117ab12p-1, 0x1.bdb8cdadbe120p-1, 0x1.9fdf8bcce533dp-1,
    0x1.8406003b2ae5cp-1, 0x1.6a09e667f3bcdp-1, 0x1.51cb453b9536cp-1, 0x1.3b2c47bff8329p-1,
    0x1.2611186bae675p-1, 0x1.125fbee250664p-1};

}  // namespace detail

inline double inverse_tenth_root(double s) noexcept {
  if (!(s >= 0x1p-1022 && s < 0x1p1023)) [[unlikely]]
    return std::exp2(-0.1 * std::log2(s));
  const auto bits = std::bit_cast<std::uint64_t>(s);
  const int e = static_cast<int>(bits >> 52) - 1023;  // s = m 2^e; the sign bit is 0
  const int j = static_cast<int>(bits >> 47) & 31;    // m's cell [1 + j/32, 1 + (j + 1)/32)
  const double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  const double d = m * detail::cell_inverse[j] - 1.0;
  // (1 + d)^(-1/10): the binomial series' coefficients, by Estrin's scheme (short latency)
  constexpr double a1 = -1.0 / 10, a2 = 11.0 / 200, a3 = -77.0 / 2000, a4 = 2387.0 / 80000,
                   a5 = -97867.0 / 4000000, a6 = 1663739.0 / 80000000;
  const double d2 = d * d;
  const double series = ((1.0 + a1 * d) + d2 * (a2 + a3 * d)) + (d2 * d2) * ((a4 + a5 * d) + d2 * a6);
  // e = 10 q + r with 0 <= r <= 9 (e + 1030 >= 8, so the division truncates to the floor)
  const int q = (e + 1030) / 10 - 103;
  const int r = e - 10 * q;
  const double half_to_q = std::bit_cast<double>(static_cast<std::uint64_t>(1023 - q) << 52);  // 2^(-q)
  return ((half_to_q * detail::tenth_power_of_half[r]) * detail::cell_tenth_root[j]) * series;
}

}  // namespace wheelset::integrate
