#pragma once
#include "wheelset/model/parameters.hpp"

namespace wheelset::bench {
// Hand-inlined RK4 from x0 (layout of model/state.hpp) over [0, t_end] with step h;
// writes the final state, returns the number of steps.
long floor_rk4(const Parameters& p, double v, const double* x0, double t_end, double h, double* x_out);
}  // namespace wheelset::bench
