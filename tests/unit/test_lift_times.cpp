// Lift-off and landing times of the rigid vertical model (model/lift_times.hpp,
// docs/model.md §25): they are the zeros of the normal loads of docs/model.md §5, none is
// missed, the wheelset system offers them as time breakpoints, and a lift run integrated
// on them stays within its tolerance of a tight reference with far fewer rejections.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/lift_times.hpp"

namespace wheelset {
namespace {

Model lift_model(double e_L, double e_R, double beta, double speed) {
  Parameters p;
  p.e_L = e_L;
  p.e_R = e_R;
  p.beta = beta;
  p.sigma_L = 0.3;
  return make_model(p, speed);
}

// Every sign change of a normal load on a fine grid over two revolutions brackets exactly
// one lift time (both wheels' changes one, when they coincide), every lift time is a zero
// of a load, and next_after walks them in order.
void expect_lift_times_are_the_zeros(const Model& m, int per_revolution, bool wheels_coincide = false) {
  const LiftTimes lift(m);
  ASSERT_EQ(lift.per_revolution(), per_revolution);
  const double T = rotation_period(m), t_end = 7.0 * T;
  std::vector<double> times;
  for (double b = lift.next_after(5.0 * T); b < t_end; b = lift.next_after(b)) times.push_back(b);
  ASSERT_EQ(times.size(), static_cast<std::size_t>(2 * per_revolution));
  for (double b : times) {
    const std::array<double, 2> N = normal_loads(m, b);
    // a zero to round-off: |dN/dt| <= F_c Omega, times a few ulp of t (t ~ 0.1 s)
    const double tol = (m.F_c[0] + m.F_c[1]) * m.Omega * 1e-15 + 1e-9 * m.p.N0;
    EXPECT_TRUE(std::abs(N[0]) < tol || std::abs(N[1]) < tol) << "t " << b << " N " << N[0] << " " << N[1];
  }
  const int n = 4000;
  std::size_t found = 0;
  for (int i = 0; i < n; ++i) {
    const double a = 5.0 * T + 2.0 * T * i / n, b = 5.0 * T + 2.0 * T * (i + 1) / n;
    const auto Na = normal_loads(m, a), Nb = normal_loads(m, b);
    int changes = ((Na[0] > 0) != (Nb[0] > 0)) + ((Na[1] > 0) != (Nb[1] > 0));
    if (wheels_coincide) changes = std::min(changes, 1);
    int inside = 0;
    for (double t : times) inside += (t > a && t <= b);
    EXPECT_EQ(inside, changes) << "between " << a << " and " << b;
    found += static_cast<std::size_t>(inside);
  }
  EXPECT_EQ(found, times.size());
}

TEST(LiftTimes, AreTheZerosOfTheNormalLoads) {
  // F_c = m_w e Omega^2: at 220 m/s and 1 mm about 3.5 N0, at 0.2 mm below N0
  expect_lift_times_are_the_zeros(lift_model(1e-3, 1e-3, 0.8, 220.0), 4);
  expect_lift_times_are_the_zeros(lift_model(1e-3, 0.2e-3, 0.8, 220.0), 2);
  // beta = 0 and equal wheels: both wheels lift together, their roots are one
  expect_lift_times_are_the_zeros(lift_model(1e-3, 1e-3, 0.0, 220.0), 2, true);
}

TEST(LiftTimes, NoneWithoutLift) {
  const Model m = lift_model(0.2e-3, 0.2e-3, 0.8, 220.0);
  ASSERT_LT(m.F_c[0], m.p.N0);
  const WheelsetSystem sys(m);
  EXPECT_EQ(sys.next_breakpoint(0.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(LiftTimes(lift_model(0.0, 0.0, 0.0, 100.0)).per_revolution(), 0);
}

// The wheelset system without its breakpoints, for the comparison.
class WithoutBreakpoints {
 public:
  static constexpr int n_switching = WheelsetSystem::n_switching;
  explicit WithoutBreakpoints(const Model& m) : sys_(m) {}
  void operator()(const State& x, State& dxdt, double t) const noexcept { sys_(x, dxdt, t); }
  std::array<double, n_switching> switching_functions(const State& x, double t) const noexcept {
    return sys_.switching_functions(x, t);
  }
  void set_region(const std::array<int, n_switching>& s) noexcept { sys_.set_region(s); }

 private:
  WheelsetSystem sys_;
};

template <class Sys>
State lift_run(const Model& m, double rtol, integrate::Statistics& st) {
  Sys sys(m);
  State x = State::Zero();
  x[Y] = 3e-3;
  integrate::DormandPrince54<State> dp;
  integrate::AdaptiveOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-3;
  st = integrate::integrate_adaptive(dp, sys, x, 0.0, 0.5, o, [](const auto&) { return true; });
  return x;
}

// A run lifting both wheels once per revolution (about 38 revolutions in 0.5 s) at rtol
// 1e-9: the global error stays within a modest multiple of rtol against a reference at
// rtol 1e-13 (the bound of Integrators.AdaptiveErrorFollowsTheTolerance), with fewer
// rejected and fewer trial steps than without the breakpoints (whose error, 3.3e-7 when
// written, is above that bound: a step across a kink is less accurate than its estimate).
TEST(LiftTimes, LiftRunMeetsItsToleranceWithFewerRejections) {
  const Model m = lift_model(1e-3, 1e-3, std::numbers::pi / 4, 220.0);
  integrate::Statistics ref_st, st, plain_st;
  const State ref = lift_run<WheelsetSystem>(m, 1e-13, ref_st);
  const State x = lift_run<WheelsetSystem>(m, 1e-9, st);
  const State plain = lift_run<WithoutBreakpoints>(m, 1e-9, plain_st);
  ASSERT_EQ(st.stop, integrate::Stop::Completed);
  ASSERT_EQ(plain_st.stop, integrate::Stop::Completed);
  const double scale = ref.head<3>().cwiseAbs().maxCoeff();  // [m], [rad]
  const double err = (x - ref).head<3>().cwiseAbs().maxCoeff() / scale;
  const double plain_err = (plain - ref).head<3>().cwiseAbs().maxCoeff() / scale;
  RecordProperty("error", std::to_string(err));
  RecordProperty("error_without_breakpoints", std::to_string(plain_err));
  std::printf("with lift breakpoints: %ld accepted, %ld rejected, error %.3g; without: %ld, %ld, %.3g\n",
              st.accepted, st.rejected, err, plain_st.accepted, plain_st.rejected, plain_err);
  EXPECT_LT(err, 100 * 1e-9);
  // the kinks caused about half of the rejections (1746 against 900 when written); the rest
  // come where the creep forces switch between saturated and unsaturated and the step size
  // swings with the explicit method's stability bound, which the breakpoints do not touch
  EXPECT_GT(plain_st.rejected, 3 * st.rejected / 2) << plain_st.rejected << " vs " << st.rejected;
  EXPECT_LT(st.accepted + st.rejected, plain_st.accepted + plain_st.rejected);
}

}  // namespace
}  // namespace wheelset
