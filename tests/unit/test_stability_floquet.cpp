// Shooting and Floquet analysis of the forced periodic response (analysis/shooting.hpp,
// docs/model.md §10): the multipliers tend to exp(lambda T) of the linear analysis as
// e -> 0, and a purely forced periodic response has a single stroboscopic Poincare point.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/shooting.hpp"

using namespace wheelset;

namespace {

// Largest distance from each multiplier to the nearest exp(lambda T) (the sets are matched
// greedily; both have six members).
double multiplier_distance(const FloquetMultipliers& f, const std::array<Eigenmode, state_size>& modes,
                           double T) {
  std::array<bool, state_size> used{};
  double worst = 0.0;
  for (const auto& mu : f.mu) {
    int best = -1;
    double dmin = 0.0;
    for (int k = 0; k < state_size; ++k) {
      if (used[k]) continue;
      const double d = std::abs(mu - std::exp(modes[k].lambda * T));
      if (best < 0 || d < dmin) {
        best = k;
        dmin = d;
      }
    }
    used[best] = true;
    worst = std::max(worst, dmin);
  }
  return worst;
}

}  // namespace

TEST(StabilityFloquet, MultipliersTendToLinearExponentials) {
  const double v = 120.0;
  Parameters p;
  p.beta = 0.8;
  const auto modes = eigenmodes(equilibrium_jacobian(p, v));
  ShootingOptions o;
  double prev = 0.0;
  for (double e : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    p.e_L = e;
    p.e_R = 0.5 * e;
    const Model m = make_model(p, v);
    const PeriodicResponse r = forced_periodic_response(m, State::Zero(), o);
    ASSERT_TRUE(r.converged) << "e = " << e << ", residual " << r.residual;
    const double d = multiplier_distance(r.floquet, modes, r.period);
    std::printf("  e = %.0e m: max |mu - exp(lambda T)| = %.3g (Newton iterations %d)\n", e, d, r.iterations);
    // the forced orbit is O(e) from the equilibrium and the creep law's slope changes by
    // O(u) ~ O(e) along it, so the monodromy differs by O(e) from exp(J T): tenfold smaller
    // e, at least fivefold closer (until the ~1e-9 floor of the integration tolerance)
    if (prev > 0.0) {
      EXPECT_LT(d, std::max(0.2 * prev, 1e-9));
    }
    prev = d;
  }
  // the O(e) constant measured above is ~250 per metre; at e = 1e-8 m that is 2.5e-6
  EXPECT_LT(prev, 1e-5);
}

// At e = 0 the equilibrium is the periodic orbit of any period: the monodromy over T is
// exp(J T), whose eigenvalues are exp(lambda T) to the integration tolerance (rtol 1e-10).
TEST(StabilityFloquet, CentredMonodromyEqualsMatrixExponential) {
  const double v = 150.0;
  const Parameters p;
  const Model m = make_model(p, v);
  const FlowSensitivity fs = flow_with_sensitivity(m, State::Zero(), 0.0, rotation_period(m), flow_settings);
  ASSERT_TRUE(fs.ok);
  const auto modes = eigenmodes(equilibrium_jacobian(p, v));
  EXPECT_LT(multiplier_distance(floquet_multipliers(fs.Phi), modes, rotation_period(m)), 1e-8);
}

// The variational sensitivities agree with finite differences of the flow (checks the
// packing of Phi and of dx/dv, through flange contact events).
TEST(StabilityFloquet, SensitivitiesMatchFiniteDifferencesOfTheFlow) {
  Parameters p;
  p.e_L = 0.3e-3;
  const double v = 60.0, T = 0.25;
  const Model m = make_model(p, v);
  State x0;
  x0 << 0.0, 9.5e-3, 1e-3, 0.0, 0.05, 0.0;  // starts in flange contact
  IntegratorSettings o = flow_settings;
  o.rtol = 1e-12;
  o.atol = 1e-15;
  const FlowSensitivity fs = flow_with_sensitivity(m, x0, 0.0, T, o);
  ASSERT_TRUE(fs.ok);
  ASSERT_GT(fs.stats.events, 0);
  const double scale[state_size] = {1e-3, 1e-3, 1e-3, 1e-1, 1e-1, 1e-1};
  StateMatrix fd;
  for (int j = 0; j < state_size; ++j) {
    const double h = 1e-6 * scale[j];
    State xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    ASSERT_TRUE(flow(m, xp, 0.0, T, o));
    ASSERT_TRUE(flow(m, xm, 0.0, T, o));
    fd.col(j) = (xp - xm) / (2 * h);
  }
  // FD error: truncation (h^2) and tolerance/h ~ 1e-12/1e-9 relative: 1e-5 of the row scale
  for (int i = 0; i < state_size; ++i)
    EXPECT_LT((fs.Phi.row(i) - fd.row(i)).cwiseAbs().maxCoeff(), 1e-5 * fd.row(i).cwiseAbs().maxCoeff()) << i;
  const double hv = 1e-4;
  State xp = x0, xm = x0;
  ASSERT_TRUE(flow(make_model(p, v + hv), xp, 0.0, T, o));
  ASSERT_TRUE(flow(make_model(p, v - hv), xm, 0.0, T, o));
  const State dv = (xp - xm) / (2 * hv);
  EXPECT_LT((fs.dx_dv - dv).cwiseAbs().maxCoeff(), 1e-5 * dv.cwiseAbs().maxCoeff());
}

// A forced periodic response (stable, e != 0, below v_cr) seen stroboscopically at the
// rotation period is one point: started on the shooting solution, every stroboscopic
// point of a 1 s window equals x0 to the integration tolerance.
TEST(StabilityPoincare, ForcedResponseGivesSingleStroboscopicPoint) {
  Parameters p;
  p.e_L = 0.2e-3;
  p.e_R = 0.2e-3;
  p.beta = 0.785;
  const Model m = make_model(p, 50.0);
  ShootingOptions so;
  const PeriodicResponse r = forced_periodic_response(m, State::Zero(), so);
  ASSERT_TRUE(r.converged);
  ASSERT_TRUE(r.floquet.stable());
  AttractorOptions o;
  o.flow.rtol = 1e-11;
  o.flow.atol = 1e-15;
  o.settle = 0.0;
  o.window = 1.0;
  const AttractorResult a = run_attractor(m, r.x0, o);
  ASSERT_GT(a.strobe.size(), 10u);
  const double amp = r.x0.head<3>().cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (const auto& pt : a.strobe) worst = std::max(worst, (pt.x.head<3>() - r.x0.head<3>()).cwiseAbs().maxCoeff());
  std::printf("  %zu stroboscopic points within %.3g m of x0 (orbit size %.3g m)\n", a.strobe.size(), worst, amp);
  // tolerance: rtol 1e-11 over ~35 periods of a stable orbit: 1e-8 of the orbit size
  EXPECT_LT(worst, 1e-8 * amp + 1e-15);
  EXPECT_FALSE(a.hunting);
  // started from rest instead, the same attractor is reached and classified as forced
  AttractorOptions o2;
  const AttractorResult b = run_attractor(m, rest_state(), o2);
  EXPECT_FALSE(b.hunting);
  EXPECT_LT(b.spread_late, 1e-6 * amp + 1e-12);
}
