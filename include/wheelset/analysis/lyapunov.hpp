#pragma once
// Lyapunov exponents of a trajectory by Benettin's method with the variational equations
// (analysis/variational.hpp): the tangent matrix is integrated with the motion and
// re-orthonormalised (QR) every renormalisation interval; the exponents are the time
// averages of log |R_ii|. Used to tell periodic, quasi-periodic and chaotic motion apart
// (docs/model.md §10).

#include <array>
#include <string>
#include <vector>

#include "wheelset/analysis/variational.hpp"
#include "wheelset/model/enum_names.hpp"

namespace wheelset {

struct LyapunovOptions {
  IntegratorSettings flow = dopri5_settings(1e-9, 1e-13, 2e-3);
  double transient = 2.0;          // time skipped before averaging [s]
  // Averaging time [s]. A neutral (zero) exponent converges like ln(max|f|/min|f|)/t, a few
  // units over t: 50 s keeps it below zero_tol for the hunting cycles of this model.
  double duration = 50.0;
  // QR interval [s]: short enough that the fastest contraction (the longitudinal creep
  // damping, ~ -1000 /s at low speed) stays above round-off over one interval (e^-5).
  double renorm_interval = 0.005;
  double zero_tol = 0.1;           // |exponent| below this counts as zero [1/s]
};

// The motion that the Lyapunov spectrum indicates: equilibrium (every exponent below zero,
// autonomous), periodic (one zero exponent), quasi-periodic (two or more), chaotic (one
// above zero). unknown: not computed.
enum class MotionType { unknown, equilibrium, periodic, quasi_periodic, chaotic };

inline constexpr EnumName<MotionType> motion_type_names[] = {{MotionType::unknown, ""},
                                                             {MotionType::equilibrium, "equilibrium"},
                                                             {MotionType::periodic, "periodic"},
                                                             {MotionType::quasi_periodic, "quasi_periodic"},
                                                             {MotionType::chaotic, "chaotic"}};
constexpr std::span<const EnumName<MotionType>> enum_names(MotionType) noexcept { return motion_type_names; }

struct LyapunovResult {
  bool ok = false;
  std::array<double, state_size> spectrum{};  // decreasing [1/s]
  double largest = 0.0;                       // [1/s]
  MotionType motion = MotionType::unknown;
  std::vector<std::pair<double, double>> history;  // (t [s], running largest exponent [1/s])
};

// Exponents of the motion from x0 at t = 0 under model m. `forced` says whether the model is
// forced (e != 0): then the forcing phase is an extra, neutral direction outside the six
// states, which shifts the interpretation of a zero exponent by one.
LyapunovResult lyapunov_exponents(const Model& m, const State& x0, const LyapunovOptions& o, bool forced);

}  // namespace wheelset
