#pragma once
// The dynamic state of the wheelset centre (docs/model.md §1).
// Layout [x, y, psi, xdot, ydot, psidot] in m, m, rad, m/s, m/s, rad/s; time t is kept
// by the integrator (the paper's 7th state x7 = t). Mapping to the paper's
// [x1..x6] = [xdot, psidot, ydot, x, psi, y]: see docs/model.md.

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace wheelset {

inline constexpr int state_size = 6;
using State = Eigen::Matrix<double, state_size, 1>;

enum StateIndex : int { X = 0, Y = 1, PSI = 2, XDOT = 3, YDOT = 4, PSIDOT = 5 };

// Column / scenario key of each state component, in layout order.
inline constexpr std::array<std::string_view, state_size> state_names = {
    "x", "y", "psi", "xdot", "ydot", "psidot"};

}  // namespace wheelset
