#include "wheelset/analysis/lyapunov.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace wheelset {

LyapunovResult lyapunov_exponents(const Model& m, const State& x0, const LyapunovOptions& o, bool forced) {
  LyapunovResult r;
  State x = x0;
  if (o.transient > 0.0 && !flow(m, x, 0.0, o.transient, o.flow)) return r;
  VariationalSystem sys(m, false);
  VariationalState z = VariationalSystem::initial(x);
  Eigen::Array<double, state_size, 1> sum = Eigen::Array<double, state_size, 1>::Zero();
  const int n = std::max(1, static_cast<int>(std::lround(o.duration / o.renorm_interval)));
  const double tau = o.duration / n;
  double t = o.transient;
  for (int k = 0; k < n; ++k) {
    const auto st = integrate::integrate_with(o.flow, sys, z, t, t + tau);
    if (st.stop != integrate::Stop::Completed || !z.allFinite()) return r;
    t += tau;
    const StateMatrix Phi = VariationalSystem::phi(z);
    Eigen::HouseholderQR<StateMatrix> qr(Phi);
    const StateMatrix R = qr.matrixQR().triangularView<Eigen::Upper>();
    StateMatrix Q = qr.householderQ();
    for (int i = 0; i < state_size; ++i) {
      const double d = R(i, i);
      sum[i] += std::log(std::max(std::abs(d), 1e-300));  // guard against an exact zero
      if (d < 0.0) Q.col(i) = -Q.col(i);  // keep the orientation: Q R with positive diagonal
    }
    Eigen::Map<StateMatrix>(z.data() + VariationalSystem::phi_offset) = Q;
    r.history.emplace_back(t, sum[0] / ((k + 1) * tau));
  }
  for (int i = 0; i < state_size; ++i) r.spectrum[i] = sum[i] / (n * tau);
  std::sort(r.spectrum.begin(), r.spectrum.end(), std::greater<double>());
  r.largest = r.spectrum[0];
  const int zeros = static_cast<int>(std::count_if(r.spectrum.begin(), r.spectrum.end(),
                                                   [&](double l) { return std::abs(l) <= o.zero_tol; }));
  // the forcing phase adds one neutral direction outside the six states
  const int neutral = zeros + (forced ? 1 : 0);
  if (r.largest > o.zero_tol) r.motion = MotionType::chaotic;
  else if (neutral >= 2) r.motion = MotionType::quasi_periodic;
  else if (neutral == 1) r.motion = MotionType::periodic;
  else r.motion = MotionType::equilibrium;
  r.ok = true;
  return r;
}

}  // namespace wheelset
