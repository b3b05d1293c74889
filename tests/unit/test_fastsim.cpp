// FASTSIM, Kalker's simplified theory on one patch (docs/model.md §13.5).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "contact_law_checks.hpp"
#include "wheelset/model/contact/fastsim.hpp"
#include "wheelset/model/contact/kalker_linear.hpp"

using namespace wheelset;

namespace {
// CONTACT's FASTSIM test case (CONTACT examples/fastsim.inp): a = 8 mm, b = 4 mm,
// Fn = 82 kN, mu = 0.3, G = 82 GPa, nu = 0.28
const Patch patch{8e-3, 4e-3};
constexpr double G = 82e9, mu = 0.3, N = 82e3;
const geometry::KalkerCoefficients C = geometry::kalker_coefficients(patch.a / patch.b, 0.28);
const double Gab = G * patch.a * patch.b;
const double c = std::sqrt(patch.a * patch.b);
// Kalker's flexibilities (docs/model.md §13.5)
const double L2 = 8.0 * patch.a / (3.0 * G * C.C22);
const double L3 = std::numbers::pi * patch.a * std::sqrt(patch.a / patch.b) / (4.0 * G * C.C23);

PatchForce law(const PatchCreepage& xi, int n = 40) { return fastsim(patch, G, C, xi, mu, N, {n, n}); }

// The simplified theory with the parabolic bound for a pure longitudinal creepage,
// integrated in closed form along each strip: the traction k (A - x) grows from the leading
// edge until it meets the bound, which it then follows. With kappa = k a^2 / g0, a strip of
// half length A carries (g0 / a^2) (2 A^2 kappa - A kappa^2 + kappa^3 / 6) if kappa < 2 A and
// (g0 / a^2) (4/3) A^3 (full slip) otherwise. Integrated over y = b sin(theta) by the
// midpoint rule on 200000 points (error far below 1e-7). Returns |Fx| / (mu N) for the
// creepage whose linear force is u mu N.
double strip_theory_longitudinal(double u) {
  const double a = patch.a, b = patch.b;
  const double g0 = 2.0 * mu * N / (std::numbers::pi * a * b);
  const double k = u * mu * N / (8.0 / 3.0 * a * a * b);
  const double kappa = k * a * a / g0;
  const int n = 200000;
  const double dtheta = std::numbers::pi / n;
  double F = 0.0;
  for (int i = 0; i < n; ++i) {
    const double theta = -0.5 * std::numbers::pi + (i + 0.5) * dtheta;
    const double A = a * std::cos(theta);
    const double strip = kappa < 2.0 * A ? 2.0 * A * A * kappa - A * kappa * kappa + kappa * kappa * kappa / 6.0
                                         : 4.0 / 3.0 * A * A * A;
    F += strip * b * std::cos(theta) * dtheta;
  }
  return g0 / (a * a) * F / (mu * N);
}
}  // namespace

TEST(Fastsim, LinearSlopeIsKalkersThroughTheFlexibilities) {
  // Before any cell slips, a creepage gives a traction linear in x along each strip, which
  // the cell-centre sum integrates exactly; across the strips the midpoint rule integrates
  // a(y)^2 ~ 1 - y^2/b^2 with the relative error 1/(2 ny^2) exactly. So the slope is
  // G a b C_ii (1 + 1/(2 ny^2)), to round-off, for any nx.
  const double xi = 1e-12;
  for (auto [nx, ny] : {std::pair{40, 40}, {10, 7}, {3, 160}, {1, 1}}) {
    const double grid = 1.0 + 1.0 / (2.0 * ny * ny);
    const PatchForce fx = fastsim(patch, G, C, {xi, 0, 0}, mu, N, {nx, ny});
    const PatchForce fy = fastsim(patch, G, C, {0, xi, 0}, mu, N, {nx, ny});
    EXPECT_NEAR(fx.Fx / (-Gab * C.C11 * xi), grid, 1e-12) << nx << "x" << ny;
    EXPECT_NEAR(fy.Fy / (-Gab * C.C22 * xi), grid, 1e-12) << nx << "x" << ny;
    EXPECT_NEAR(fx.Fy, 0.0, 1e-12 * std::fabs(fx.Fx));
  }
}

TEST(Fastsim, SpinSlopeAndMomentsConvergeInSecondOrder) {
  // The spin's traction is quadratic along a strip, so the cell sums carry an O(n^-2) error:
  // the error falls by 4 per doubling of the grid (3.9-4.2 observed for n = 20...160).
  // Limits: Fy/phi = -G c^3 C23 (Kalker, through L3); FASTSIM's own moments
  // Mz/phi = -(8/15) a^2 b^3 / L3 and Mz/xi_y = (pi/4) a^3 b / L2 (its Mz is not Kalker's C33).
  const double phi = 1e-9, xi = 1e-12;
  const double Fy_phi = -Gab * c * C.C23 * phi;
  const double Mz_phi = -(8.0 / 15.0) * patch.a * patch.a * std::pow(patch.b, 3) * phi / L3;
  const double Mz_xi = std::numbers::pi / 4.0 * std::pow(patch.a, 3) * patch.b * xi / L2;
  double prev[3] = {0, 0, 0};
  for (int n : {20, 40, 80, 160}) {
    const PatchForce s = law({0, 0, phi}, n), e = law({0, xi, 0}, n);
    const double err[3] = {s.Fy / Fy_phi - 1.0, s.Mz / Mz_phi - 1.0, e.Mz / Mz_xi - 1.0};
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::fabs(err[k]), 10.0 / (n * n)) << "n=" << n << " k=" << k;
      if (n > 20) {
        EXPECT_NEAR(prev[k] / err[k], 4.0, 0.4) << "n=" << n << " k=" << k;
      }
      prev[k] = err[k];
    }
  }
}

TEST(Fastsim, PureCreepageFollowsTheStripTheoryInClosedForm) {
  // An independent integration of the same theory (strip by strip in closed form); the grid
  // error at 160 x 160 is below 3e-5 (second order, see above), so 1e-4.
  for (double u : {0.3, 1.0, 1.5, 2.0, 2.9}) {
    const double xi = u * mu * N / (Gab * C.C11);
    EXPECT_NEAR(-law({xi, 0, 0}, 160).Fx / (mu * N), strip_theory_longitudinal(u), 1e-4) << u;
  }
}

TEST(Fastsim, FullSlidingCarriesMuN) {
  // At large creepage every cell lies on the parabolic bound, whose integral is mu N; the
  // cell sums converge to it in second order (6.5e-3 at 10 x 10, 3.6e-4 at 40 x 40).
  for (int n : {10, 40, 160}) {
    const PatchForce f = law({1.0, 0, 0}, n);
    EXPECT_NEAR(-f.Fx / (mu * N), 1.0, 1.0 / (n * n)) << n;
    const PatchForce g = law({0.3, -0.4, 0.0}, n);
    EXPECT_NEAR(std::hypot(g.Fx, g.Fy) / (mu * N), 1.0, 1.0 / (n * n)) << n;
    EXPECT_NEAR(g.Fy / g.Fx, -0.4 / 0.3 * C.C22 / C.C11, 1e-2) << n;  // slip along the creepage
  }
}

TEST(Fastsim, OddLipschitzAndLifted) {
  const PatchCreepage xi{3e-4, -6e-4, 0.5};
  law_checks::expect_odd([](const PatchCreepage& x) { return law(x); }, xi);
  // Each cell step is a translation followed by the projection onto a disc, which is
  // non-expansive, so |dFy| <= G a b C22 (1 + 1/(2 ny^2)) |d xi_y|: no jumps.
  law_checks::expect_lipschitz_sweep([](double y) { return law({1e-4, y, 0.5}, 20).Fy; }, -0.004, 0.004,
                                  2e-6, Gab * C.C22 * (1.0 + 1.0 / 800.0));
  EXPECT_EQ(law(xi).Fy, fastsim(patch, G, C, xi, mu, N, FastsimGrid{}).Fy);  // default 40 x 40
  const PatchForce lifted = fastsim(patch, G, C, xi, mu, 0.0, {});
  EXPECT_EQ(lifted.Fx, 0.0);
  EXPECT_EQ(lifted.Fy, 0.0);
  EXPECT_EQ(lifted.Mz, 0.0);
}

TEST(Fastsim, ContactsSpinCase) {
  // CONTACT's case with xi_y = -0.000625 and spin 0.000625 1/mm. CONTACT's eta and cphi
  // are this tool's xi_y and phi [1/m] with the same signs: in both, the linear law is
  // Fy = -G c^2 (C22 xi_y + c C23 phi) (-0.672 mu N here; the spin dominates). Exact theory
  // (CONTACT): Fy / (mu Fn) = -0.6074; CONTACT's FASTSIM (parabolic bound, 40 x 40): -0.6118.
  // This FASTSIM gives -0.6517 at 40 x 40 and converges to about -0.648 (-0.6490 at 160,
  // -0.6485 at 320), 6.7 % beyond the exact value. The simplified theory with Kalker's three
  // flexibilities gives this (the pure-creepage test above checks the implementation against
  // the theory's closed form). CONTACT's -0.6118 is most likely a coarse-grid value: an
  // emulation of a CONTACT-style cell grid approaches the same limit from the other side
  // (docs/model.md §13.5). Here the convergence is monotone and of first order (the kinks of
  // the slip zones; steps of 3.1e-3, 3.1e-3, 1.8e-3, 0.9e-3 from 10 to 160).
  const PatchCreepage xi{0.0, -0.000625, 0.625};
  const double lin = kalker_linear(patch, G, C, xi).Fy / (mu * N);
  EXPECT_NEAR(lin, -0.672, 0.002);
  double prev = 0.0, prev_step = 0.0;
  for (int n : {10, 20, 40, 80, 160}) {
    const double Fy = law(xi, n).Fy / (mu * N);
    RecordProperty("Fy_over_muN_" + std::to_string(n), std::to_string(Fy));
    if (n >= 40) {  // the theory's gap (6.7 %) plus the grid's, see above
      EXPECT_NEAR(Fy, -0.6074, 0.075 * 0.6074) << n;
    }
    EXPECT_GT(Fy, lin) << n;                        // saturation lowers |Fy|
    if (n > 10) {
      const double step = Fy - prev;
      if (n > 40) {
        EXPECT_NEAR(prev_step / step, 2.0, 0.3) << n;  // first order once the slip zones resolve
      }
      prev_step = step;
    }
    prev = Fy;
  }
  EXPECT_NEAR(law(xi, 160).Fy / (mu * N), -0.6490, 0.0005);
}

TEST(Fastsim, StripsInVectorsEqualTheScalarLoop) {
  // fastsim computes fastsim_reference's strips in SIMD vectors of the CPU's widest target
  // and adds them in its order: the same bits, for every grid shape (one strip, fewer
  // strips than a vector, not a multiple of one, more than a block of 64) and from
  // adhesion through partial slip to full sliding, with spin, on small and large patches.
  const PatchCreepage creepages[] = {{0, 0, 0},          {1e-5, -2e-5, 0},   {3e-4, -6e-4, 0.5}, {-2e-3, 1e-3, -1.5},
                                     {1.0, 0.0, 0.0},    {0.3, -0.4, 0.0},   {0.0, 4e-3, 3.0},   {-7e-4, -7e-4, 10.0}};
  const Patch patches[] = {patch, {3e-3, 5e-3}, {6.3e-3, 6.3e-3}};
  const int grids[][2] = {{1, 1}, {1, 7}, {5, 3}, {20, 20}, {40, 40}, {13, 9}, {7, 65}, {3, 130}};
  for (const Patch& pa : patches)
    for (const PatchCreepage& xi : creepages)
      for (const auto& g : grids)
        for (double load : {N, 0.37 * N}) {
          const FastsimGrid grid{g[0], g[1]};
          const PatchForce v = fastsim(pa, G, C, xi, mu, load, grid), s = fastsim_reference(pa, G, C, xi, mu, load, grid);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(v.Fx), std::bit_cast<std::uint64_t>(s.Fx)) << g[0] << " x " << g[1];
          EXPECT_EQ(std::bit_cast<std::uint64_t>(v.Fy), std::bit_cast<std::uint64_t>(s.Fy)) << g[0] << " x " << g[1];
          EXPECT_EQ(std::bit_cast<std::uint64_t>(v.Mz), std::bit_cast<std::uint64_t>(s.Mz)) << g[0] << " x " << g[1];
        }
}
