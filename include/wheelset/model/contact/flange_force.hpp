#pragma once
// Flange contact (docs/model.md §6, paper eq. 8): a linear spring of stiffness k0
// [N/m] beyond the clearance delta [m], acting laterally on the wheelset [N].

namespace wheelset {

// Which branch of the piecewise-linear flange law applies.
enum class FlangeBranch : int {
  Right = -1,  // y < -delta: the right wheel's flange touches
  Free = 0,    // |y| <= delta
  Left = +1,   // y > delta: the left wheel's flange touches
};

inline FlangeBranch flange_branch(double y, double delta) noexcept {
  if (y > delta) return FlangeBranch::Left;
  if (y < -delta) return FlangeBranch::Right;
  return FlangeBranch::Free;
}

// The spring of the flange in contact at the lateral position `contact` [m] (delta for the
// left flange, -delta for the right): -k0 (y - contact) [N]. Generic over the number type
// (model/number.hpp); the SIMD lanes hold each lane's contact position (lanes/lane_step.cpp).
template <class Real>
inline Real flange_spring_force(Real y, Real k0, Real contact) noexcept {
  return -k0 * (y - contact);
}

// Flange force on a given branch. Evaluated off its own region it is the smooth
// extension of that branch, which is what an event-locating integrator needs.
inline double flange_force(double y, double k0, double delta, FlangeBranch branch) noexcept {
  switch (branch) {
    case FlangeBranch::Left: return flange_spring_force(y, k0, delta);
    case FlangeBranch::Right: return flange_spring_force(y, k0, -delta);  // y - (-delta) = y + delta exactly
    case FlangeBranch::Free: break;
  }
  return 0.0;
}

// The flange force of docs/model.md §6 (branch chosen by y).
inline double flange_force(double y, double k0, double delta) noexcept {
  return flange_force(y, k0, delta, flange_branch(y, delta));
}

}  // namespace wheelset
