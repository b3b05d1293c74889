#pragma once
// The wheelset augmented by the frictional work of both wheels (docs/model.md §8):
// two quadrature components W_L, W_R [J] with dW_j/dt = P_j = -v (F_x,j xi_x,j + F_y,j xi_y,j).
// Integrating them as part of the state puts them under the same error control as the
// motion (an adaptive step is accepted only if the work is accurate too) and gives the
// work over accepted steps only. Hot path: inline, fixed-size, allocation-free.

#include <Eigen/Core>
#include <array>

#include "wheelset/model/equations_of_motion.hpp"

namespace wheelset::wear {

inline constexpr int work_state_size = state_size + 2;
// Layout [x, y, psi, xdot, ydot, psidot, W_L, W_R] (SI units, work in J).
using WorkState = Eigen::Matrix<double, work_state_size, 1>;
inline constexpr int W_L = state_size;
inline constexpr int W_R = state_size + 1;

// The wheelset system with the work appended: its right-hand side is WheelsetSystem's,
// whose forces also give the frictional powers, and it delegates the switching functions,
// the branch locking and the time breakpoints to it, so the integrator treats both alike.
class FrictionalWorkSystem {
 public:
  using state_type = WorkState;
  static constexpr int n_switching = WheelsetSystem::n_switching;

  explicit FrictionalWorkSystem(const Model& model) noexcept : sys_(model) {}

  void operator()(const WorkState& z, WorkState& dzdt, double t) const noexcept {
    const State x = z.template head<state_size>();
    State dxdt;
    Forces f;
    sys_.rhs(x, dxdt, t, f);
    dzdt.template head<state_size>() = dxdt;
    for (int j = 0; j < 2; ++j) dzdt[state_size + j] = frictional_power(sys_.model(), f.wheel[j]);  // P_j [W]
  }

  std::array<double, n_switching> switching_functions(const WorkState& z, double t) const noexcept {
    return sys_.switching_functions(z.template head<state_size>(), t);
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept { sys_.set_region(signs); }
  void unlock() noexcept { sys_.unlock(); }
  FlangeBranch branch() const noexcept { return sys_.branch(); }  // the locked flange branch
  // the lift times (docs/model.md §25): the powers P_j kink there with the creep forces
  double next_breakpoint(double t) const noexcept { return sys_.next_breakpoint(t); }
  const Model& model() const noexcept { return sys_.model(); }

 private:
  WheelsetSystem sys_;
};

}  // namespace wheelset::wear
