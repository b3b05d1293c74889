#pragma once
// The wheelset augmented by the frictional work of both wheels (MODEL.md section 8):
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

// A SwitchedSystem (integrate/system.hpp) with the same flange switching functions as
// WheelsetSystem, so that the event-locating integrator treats both alike.
class FrictionalWorkSystem {
 public:
  using state_type = WorkState;
  static constexpr int n_switching = 2;

  explicit FrictionalWorkSystem(const Model& model) noexcept : m_(&model) {}

  void operator()(const WorkState& z, WorkState& dzdt, double t) const noexcept {
    const State x = z.template head<state_size>();
    const FlangeBranch br = locked_ ? branch_ : flange_branch(x[Y], m_->p.delta);
    Forces f;
    evaluate_forces(*m_, x, t, br, f);
    State dxdt;
    rhs_from_forces(*m_, x, f, dxdt);
    dzdt.template head<state_size>() = dxdt;
    for (int j = 0; j < 2; ++j) dzdt[state_size + j] = frictional_power(*m_, f.wheel[j]);  // P_j [W]
  }

  std::array<double, n_switching> switching_functions(const WorkState& z, double /*t*/) const noexcept {
    return {z[Y] - m_->p.delta, z[Y] + m_->p.delta};
  }
  void set_region(const std::array<int, n_switching>& signs) noexcept {
    locked_ = true;
    branch_ = signs[0] > 0 ? FlangeBranch::Left
                           : (signs[1] < 0 ? FlangeBranch::Right : FlangeBranch::Free);
  }
  void unlock() noexcept { locked_ = false; }
  const Model& model() const noexcept { return *m_; }

 private:
  const Model* m_;
  bool locked_ = false;
  FlangeBranch branch_ = FlangeBranch::Free;
};

}  // namespace wheelset::wear
