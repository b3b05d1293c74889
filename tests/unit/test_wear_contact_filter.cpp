// The contact filter (wear/contact_filter.hpp, docs/model.md §15): the attenuation it applies
// to each harmonic order, measured by a DFT of the filtered profile, equals the analytic
// transfer function 2 J1(k a)/(k a) of the Hertz elliptic distribution (computed here from
// its own integral, not from the library's formula); a uniform wear stays uniform; the
// mean (the worn mass) is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/contact_filter.hpp"
#include "wheelset/wear/wear_loop.hpp"
#include "wheelset/wear/profile_analysis.hpp"

using namespace wheelset::wear;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double a = 6.578e-3, r0 = 0.4572;  // docs/model.md §2
constexpr int n_seg = 240;                   // segment 12.0 mm < 2a = 13.2 mm

// Fourier transform of the normalised sqrt(1 - (x/a)^2) on |x| < a at wavenumber k, by
// Gauss-Chebyshev quadrature of the second kind (x = a cos t), independent of the Bessel
// function: (2/pi) int_0^pi sin^2 t cos(k a cos t) dt
double transfer_by_quadrature(double k) {
  const int m = 2000;
  double s = 0.0;
  for (int i = 1; i <= m; ++i) {
    const double t = i * pi / (m + 1);
    s += std::sin(t) * std::sin(t) * std::cos(k * a * std::cos(t));
  }
  return 2.0 / (m + 1) * s;
}

}  // namespace

TEST(ContactFilter, AttenuationPerOrderEqualsTheAnalyticTransferFunction) {
  // Gauss-Chebyshev with 2000 nodes integrates this smooth integrand to round-off (its
  // error falls like (ka)^(2m)/(2m)!); the filter multiplies each order by H exactly up to
  // the DFT's round-off (~n_seg * eps). The bound: 1e-6.
  const std::vector<double> K = contact_kernel(n_seg, a, r0);
  std::vector<double> scratch;
  for (int order = 1; order < n_seg / 2; ++order) {
    std::vector<double> v(n_seg);
    for (int k = 0; k < n_seg; ++k) v[static_cast<std::size_t>(k)] = std::cos(order * segment_centre(k, n_seg) - 0.3);
    apply_contact_filter(K, v, scratch);
    double re = 0.0, im = 0.0;
    for (int k = 0; k < n_seg; ++k) {
      re += v[static_cast<std::size_t>(k)] * std::cos(order * segment_centre(k, n_seg));
      im += v[static_cast<std::size_t>(k)] * std::sin(order * segment_centre(k, n_seg));
    }
    const double measured = 2.0 * std::hypot(re, im) / n_seg;
    const double analytic = transfer_by_quadrature(order / r0);
    ASSERT_NEAR(measured, std::abs(analytic), 1e-6) << "order " << order;
    EXPECT_NEAR(contact_transfer(order * a / r0), analytic, 1e-12) << "order " << order;
  }
}

TEST(ContactFilter, UniformWearStaysUniformAndTheMeanIsKept) {
  // H(0) = 1: the kernel sums to 1, so a constant is unchanged and the sum (the worn mass)
  // is kept, to the round-off of n_seg products (n_seg * eps = 5e-14): 1e-12.
  const std::vector<double> K = contact_kernel(n_seg, a, r0);
  std::vector<double> scratch, u(n_seg, 3.7e-7), v(n_seg);
  apply_contact_filter(K, u, scratch);
  for (double x : u) ASSERT_NEAR(x, 3.7e-7, 1e-12 * 3.7e-7);
  double before = 0.0, after = 0.0;
  for (int k = 0; k < n_seg; ++k) {
    v[static_cast<std::size_t>(k)] = 1e-6 * (1.0 + std::sin(7.0 * k) * std::sin(7.0 * k));  // arbitrary, positive
    before += v[static_cast<std::size_t>(k)];
  }
  apply_contact_filter(K, v, scratch);
  for (double x : v) after += x;
  EXPECT_NEAR(after, before, 1e-12 * before);
}

TEST(ContactFilter, ResolvesOnlySegmentsShorterThanThePatch) {
  EXPECT_FALSE(contact_filter_resolves(60, a, r0));   // 48 mm segments
  EXPECT_FALSE(contact_filter_resolves(218, a, r0));  // pi r0 / a = 218.4
  EXPECT_TRUE(contact_filter_resolves(219, a, r0));
}

TEST(ContactFilter, WearRunWithTheFilterBalancesItsMass) {
  // worn mass = k_w x work = rho T x removed radius, as tests/unit/test_wear_loop.cpp's
  // MassBalance, now with the wear spread by the filter (kernel sum 1 to round-off): 1e-9.
  const wheelset::Scenario s = wheelset::input::parse_scenario(
      "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\nn_seg = 240\n[run]\nspeed = \"25 m/s\"\n"
      "[integrator]\nrtol = 1e-9\natol = 1e-13\n[wear]\ndistance = \"3000 km\"\ncontact_filter = true\n",
      "test.toml");
  WearState st = initial_wear_state(s);
  while (!wear_finished(s, st)) wear_step(s, st);
  ASSERT_EQ(st.end, WearEnd::DistanceReached);
  const wheelset::Parameters& p = s.parameters;
  const double T = p.r0 * (2 * pi / p.n_seg) * p.c;
  for (int j = 0; j < 2; ++j) {
    double removed = 0;
    for (int k = 0; k < p.n_seg; ++k) removed += st.initial_radius[j][k] - st.radius[j][k];
    EXPECT_NEAR(st.worn_mass[j], p.rho * T * removed, 1e-9 * st.worn_mass[j]);
  }
}
