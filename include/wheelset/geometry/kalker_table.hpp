#pragma once
// Kalker's creepage coefficients C11, C22, C23, C33 of the linear theory of rolling
// contact for elliptical patches (Kalker 1990, Table E.3), interpolated in the semi-axis
// ratio a/b and Poisson's ratio (docs/model.md §13.1).

namespace wheelset::geometry {

struct KalkerCoefficients {
  double C11;  // longitudinal creepage coefficient [-]
  double C22;  // lateral creepage coefficient [-]
  double C23;  // lateral-spin coupling coefficient [-]
  double C33;  // spin coefficient [-]
};

// Range of the table: a/b in [0.1, 10], poisson in [0, 0.5] (docs/model.md §13.1).
inline constexpr double kalker_min_a_over_b = 0.1;
inline constexpr double kalker_max_a_over_b = 10.0;
inline constexpr double kalker_min_poisson = 0.0;
inline constexpr double kalker_max_poisson = 0.5;

// True if (a_over_b, poisson) lies inside the table (NaN is outside).
bool kalker_table_covers(double a_over_b, double poisson) noexcept;

// The coefficients at (a_over_b, poisson): piecewise linear in g = a/b on the branch
// a <= b and in g = b/a on the branch a > b (the table's own abscissae, so its nodes are
// reproduced and the two branches meet at a/b = 1), and linear in poisson between
// 0, 0.25 and 0.5. Throws std::out_of_range, naming the value and the range, outside the
// table.
KalkerCoefficients kalker_coefficients(double a_over_b, double poisson);

}  // namespace wheelset::geometry
