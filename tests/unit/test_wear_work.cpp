// Frictional work per segment (docs/model.md §8) and the segment bookkeeping
// (docs/model.md §1), checked against the engine's own contact angle, the sign of the
// frictional power, and the convergence order of the fixed-step integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "wheelset/config/scenario.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/wear/frictional_work_system.hpp"
#include "wheelset/wear/segment_work.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

constexpr double pi = std::numbers::pi;

Parameters paper_case() {
  Parameters p;
  p.e_L = p.e_R = 0.4e-3;
  p.beta = pi;
  return p;
}

// Max over segments and wheels of |a - b|, and of |b|.
double max_diff(const std::vector<double> (&a)[2], const std::vector<double> (&b)[2]) {
  double d = 0;
  for (int j = 0; j < 2; ++j)
    for (std::size_t k = 0; k < a[j].size(); ++k) d = std::max(d, std::abs(a[j][k] - b[j][k]));
  return d;
}
double max_abs(const std::vector<double> (&a)[2]) {
  double d = 0;
  for (int j = 0; j < 2; ++j)
    for (double v : a[j]) d = std::max(d, std::abs(v));
  return d;
}

}  // namespace

TEST(SegmentBookkeeping, IntervalsMatchTheEngineContactAngle) {
  // segment_work.hpp assigns the passage [g+i, g+i+1) * T_seg of the engine clock to the
  // engine segment (-(g+i+1)) mod n, i.e. the physical segment n-1-(i mod n). Check it
  // against the engine's contact_angle() (docs/model.md §1) at the middle of each piece.
  const Model m = make_model(paper_case(), 25.0);
  const int n = m.p.n_seg;
  const double T_seg = rotation_period(m) / n;
  const double alpha = 2 * pi / n;
  for (int g : {0, 1, 17}) {
    for (int i = 0; i < 3 * n; ++i) {
      const double t_mid = (g + i + 0.5) * T_seg;
      const int engine_segment = static_cast<int>(std::floor(contact_angle(m, t_mid) / alpha));
      EXPECT_EQ(engine_segment, ((-(g + i + 1)) % n + n) % n) << "g " << g << " i " << i;
      EXPECT_EQ((engine_segment + g) % n, n - 1 - (i % n)) << "g " << g << " i " << i;
    }
  }
}

TEST(FrictionalWorkSystem, PowerMatchesTheEngineOutputsAndMotionIsUnchanged) {
  // The augmented system wraps WheelsetSystem: its first six components are that
  // system's right-hand side, bit for bit. The powers come from the same forces, so they
  // match the engine's P_j output to a few ulp (WheelsetSystem evaluates sin/cos of the
  // wheel angle by its cached polynomial, evaluate_outputs by std::sin/cos; bound 1e-12
  // relative).
  const Model m = make_model(paper_case(), 25.0);
  FrictionalWorkSystem sys(m);
  WheelsetSystem ref(m);
  WorkState z;
  z << 1e-4, 2e-3, -1e-4, 1e-3, -2e-3, 5e-3, 0.7, 0.9;
  WorkState dz;
  State x = z.head<6>(), dx;
  for (double t : {0.0, 0.013, 0.1}) {
    sys(z, dz, t);
    ref(x, dx, t);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(dz[i], dx[i]) << "component " << i;
    const Outputs o = evaluate_outputs(m, x, t);
    EXPECT_NEAR(dz[W_L], o.P[LEFT], 1e-12 * std::abs(o.P[LEFT]));
    EXPECT_NEAR(dz[W_R], o.P[RIGHT], 1e-12 * std::abs(o.P[RIGHT]));
    EXPECT_GE(dz[W_L], 0.0);
    EXPECT_GE(dz[W_R], 0.0);
  }
}

TEST(SegmentWork, IsNonNegativeAndPeriodicAfterSettling) {
  const Model m = make_model(paper_case(), 25.0);
  IntegratorSettings in;
  in.rtol = 1e-10;
  in.atol = 1e-14;
  SegmentWorkRequest rq;
  rq.settle = 20;
  rq.n_rev = 1;
  State x = State::Zero();
  std::vector<double> W1[2], W2[2];
  SegmentWorkStatistics st;
  ASSERT_EQ(simulate_segment_work(m, in, rq, x, W1, st), SimulationStatus::Ok);
  rq.settle = 0;
  ASSERT_EQ(simulate_segment_work(m, in, rq, x, W2, st), SimulationStatus::Ok);
  for (int j = 0; j < 2; ++j)
    for (double w : W1[j]) EXPECT_GE(w, 0.0);
  // the forced response is T_rev-periodic: two consecutive revolutions after 20 of
  // settling agree to the transient left (measured ~1e-9 relative) plus rtol; 1e-6 bound
  EXPECT_LT(max_diff(W1, W2), 1e-6 * max_abs(W1));
  EXPECT_EQ(st.revolutions, 22);
}

TEST(SegmentWork, FixedStepWorkConvergesAtFourthOrder) {
  // RK4 with 2, 4, 8, 16 steps per segment passage against a tight Dormand-Prince
  // solution of the same three revolutions from rest. The work is a state component, so
  // it converges with the method's order 4: successive error ratios near 2^4 = 16
  // (accepted 12..20, an observed order between 3.6 and 4.3; one step per passage,
  // 1.9 ms, is close to the stability limit of the creep-damped modes, ~2.8/850 s,
  // and still pre-asymptotic, so it is left out).
  const Model m = make_model(paper_case(), 25.0);
  SegmentWorkRequest rq;
  rq.settle = 2;
  rq.n_rev = 1;
  IntegratorSettings ref;
  ref.rtol = 1e-13;
  ref.atol = 1e-18;
  std::vector<double> Wref[2];
  SegmentWorkStatistics st;
  State x = State::Zero();
  ASSERT_EQ(simulate_segment_work(m, ref, rq, x, Wref, st), SimulationStatus::Ok);
  const double T_seg = rotation_period(m) / m.p.n_seg;
  double err[4];
  for (int q = 0; q < 4; ++q) {
    IntegratorSettings in;
    in.method = Method::RK4;
    in.dt = T_seg / (2 << q) * (1.0 + 1e-12);  // rounds to 2^(q+1) steps per segment
    std::vector<double> W[2];
    x = State::Zero();
    ASSERT_EQ(simulate_segment_work(m, in, rq, x, W, st), SimulationStatus::Ok);
    err[q] = max_diff(W, Wref) / max_abs(Wref);
  }
  for (int q = 1; q < 4; ++q) {
    const double ratio = err[q - 1] / err[q];
    std::printf("RK4 work error %.3e -> %.3e, ratio %.2f\n", err[q - 1], err[q], ratio);
    EXPECT_GT(ratio, 12.0) << "halving " << q << ": " << err[q - 1] << " -> " << err[q];
    EXPECT_LT(ratio, 20.0) << "halving " << q << ": " << err[q - 1] << " -> " << err[q];
  }
  // and the adaptive method converges to it as its tolerance shrinks
  double prev = 1.0;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    IntegratorSettings in;
    in.rtol = rtol;
    in.atol = rtol * 1e-4;
    std::vector<double> W[2];
    x = State::Zero();
    ASSERT_EQ(simulate_segment_work(m, in, rq, x, W, st), SimulationStatus::Ok);
    const double e = max_diff(W, Wref) / max_abs(Wref);
    std::printf("dopri5 rtol %.0e: work error %.3e\n", rtol, e);
    EXPECT_LT(e, prev) << "rtol " << rtol;
    EXPECT_LT(e, 1e3 * rtol) << "rtol " << rtol;  // global error within 1000 x the local tolerance
    prev = e;
  }
}
