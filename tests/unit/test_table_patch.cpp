// The patch of each contact on a contact table (docs/model.md §27.9): Kalker's coefficients
// beyond his table (the thin-strip limit) against his asymptotes and his table's last
// columns; a table whose patch is [parameters]' at every row against the runs on
// [parameters]' patch; the Hertz scaling of each contact's patch with its load against
// Kalker's linear theory in closed form; the conformal rows' semi-axes; WheelsetSystem's own table
// right-hand side against the general path's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/conicity.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/geometry/kalker_table.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/model/jacobian.hpp"

using namespace wheelset;
namespace wg = wheelset::geometry;

namespace {

wg::ContactTable s1002_table() {
  wg::TrackLayout layout;
  layout.nominal_radius = Parameters{}.r0;
  const wg::ContactGeometry g({wg::s1002(), wg::s1002(), wg::uic60()}, layout);
  return g.table({5e-5, 0.012});
}

// Kalker's Table E.3 at its narrow ends (docs/model.md §13.1), nu = 0, 0.25, 0.5:
// C11, C22, C23 at b/a = 0.1 (a/b = 10) and at a/b = 0.1.
struct EndRow {
  double a_over_b, nu, C11, C22, C23;
};
constexpr EndRow table_ends[] = {
    {10.0, 0.0, 10.7, 10.7, 12.2}, {10.0, 0.25, 11.7, 12.8, 14.6}, {10.0, 0.5, 12.9, 16.0, 18.0},
    {0.1, 0.0, 2.51, 2.51, 0.334}, {0.1, 0.25, 3.31, 2.52, 0.473}, {0.1, 0.5, 4.85, 2.53, 0.731},
};

std::vector<State> samples(const RunSpec& r) {
  std::vector<State> out;
  const RunSummary s = simulate(r, [&](double, const State& x, const Outputs&) { out.push_back(x); });
  EXPECT_EQ(s.status, RunStatus::Completed);
  return out;
}

double relative_difference(const std::vector<State>& a, const std::vector<State>& b) {
  EXPECT_EQ(a.size(), b.size());
  double diff = 0, scale_y = 0, scale_psi = 0;
  for (const State& x : a) scale_y = std::max(scale_y, std::abs(x[Y])), scale_psi = std::max(scale_psi, std::abs(x[PSI]));
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    diff = std::max(diff, std::abs(a[i][Y] - b[i][Y]) / scale_y);
    diff = std::max(diff, std::abs(a[i][PSI] - b[i][PSI]) / scale_psi);
  }
  return diff;
}

RunSpec tread_run(const Parameters& p) {
  RunSpec r;
  r.parameters = p;
  r.speed = 60.0;
  r.duration = 0.5;
  r.initial[Y] = 3e-3;
  r.integrator.rtol = 1e-11;
  r.integrator.atol = 1e-15;
  r.output_interval = 1e-3;
  return r;
}

}  // namespace

// The asymptotes of Kalker 1990 (Table E.3's limits, as CONTACT's linrol writes them) at the
// table's narrow ends against the table's last columns: within 5 % at a/b = 10 and 7 % at
// a/b = 0.1 (measured: 0.1-4.5 % and 0.6-6.4 %; the asymptotes are the g -> 0 limits, the
// table's ends are at g = 0.1).
TEST(KalkerThinStrip, AsymptotesAgreeWithTheTablesLastColumns) {
  for (const EndRow& e : table_ends) {
    const wg::KalkerCoefficients a = wg::kalker_asymptotes(e.a_over_b, e.nu);
    const double tol = e.a_over_b > 1 ? 0.05 : 0.07;
    EXPECT_NEAR(a.C11 / e.C11, 1.0, tol) << e.a_over_b << " " << e.nu;
    EXPECT_NEAR(a.C22 / e.C22, 1.0, tol) << e.a_over_b << " " << e.nu;
    EXPECT_NEAR(a.C23 / e.C23, 1.0, tol) << e.a_over_b << " " << e.nu;
  }
}

// kalker_coefficients_extended: the table inside, continuous at its ends (to 1e-6 relative
// over a step of 1e-9 in a/b: the blend is Lipschitz), its ratio to the asymptotes tends to 1
// (within 1 % at g = 0.001), C11, C22, C23 rise monotonically toward the strip
// (a/b = 10 ... 1000), and C33 stays positive.
TEST(KalkerThinStrip, ExtendedCoefficientsAreContinuousAndTendToTheAsymptotes) {
  for (double nu : {0.0, 0.25, 0.28, 0.5}) {
    for (double end : {10.0, 0.1}) {
      const wg::KalkerCoefficients in = wg::kalker_coefficients(end, nu);
      const double beyond_ab = end > 1 ? end * (1 + 1e-9) : end * (1 - 1e-9);
      const wg::KalkerCoefficients out = wg::kalker_coefficients_extended(beyond_ab, nu);
      EXPECT_NEAR(out.C11 / in.C11, 1.0, 1e-6) << end << " " << nu;
      EXPECT_NEAR(out.C22 / in.C22, 1.0, 1e-6) << end << " " << nu;
      EXPECT_NEAR(out.C23 / in.C23, 1.0, 1e-6) << end << " " << nu;
      EXPECT_NEAR(out.C33 / in.C33, 1.0, 1e-6) << end << " " << nu;
      const double far = end > 1 ? 1000.0 : 0.001;
      const wg::KalkerCoefficients x = wg::kalker_coefficients_extended(far, nu), a = wg::kalker_asymptotes(far, nu);
      EXPECT_NEAR(x.C11 / a.C11, 1.0, 0.01);
      EXPECT_NEAR(x.C22 / a.C22, 1.0, 0.01);
      EXPECT_NEAR(x.C23 / a.C23, 1.0, 0.01);
      EXPECT_GT(x.C33, 0.0);
    }
    wg::KalkerCoefficients previous = wg::kalker_coefficients(10.0, nu);
    for (double ab = 10.5; ab <= 1000.0; ab *= 1.05) {
      const wg::KalkerCoefficients c = wg::kalker_coefficients_extended(ab, nu);
      EXPECT_GT(c.C11, previous.C11) << ab;
      EXPECT_GT(c.C22, previous.C22) << ab;
      EXPECT_GT(c.C23, previous.C23) << ab;
      EXPECT_GT(c.C33, 0.0) << ab;
      previous = c;
    }
  }
  EXPECT_THROW(wg::kalker_coefficients_extended(0.0, 0.28), std::out_of_range);
  EXPECT_THROW(wg::kalker_coefficients_extended(std::numeric_limits<double>::quiet_NaN(), 0.28), std::out_of_range);
}

// The lookup's patch on S1002 / UIC60 1:40: the table's a, b at its Hertzian grid rows, and
// Kalker's coefficients the table's (inside Kalker's table) or the extended ones (the flange,
// a/b up to 24) at the rows' a/b. Conformal rows (a, b NaN) take a, b linear between the
// nearest Hertzian rows: checked on a copy of the table with rows made conformal.
TEST(TablePatch, LookupCarriesEachContactsPatch) {
  wg::ContactTable t = s1002_table();
  const double nu = 0.28;
  const ContactTableLookup lookup = ContactTableLookup::from_table(t, nu);
  ASSERT_TRUE(lookup.has_patch());
  EXPECT_FALSE(ContactTableLookup::from_table(t).has_patch());
  double largest_ab = 0;
  for (const wg::ContactRow& r : t.rows) {
    if (r.L.second || r.R.second) continue;
    const TableContact c = lookup.at(r.y);
    ASSERT_TRUE(c.has_patch);
    const wg::ContactPoint* points[2] = {&r.L.first, &r.R.first};
    for (int j = 0; j < 2; ++j) {
      const wg::ContactPoint& q = *points[j];
      if (!std::isfinite(q.a)) continue;
      EXPECT_NEAR(c.a[j], q.a, 1e-15) << r.y;  // a node: the cubic gives its value to rounding
      EXPECT_NEAR(c.b[j], q.b, 1e-15) << r.y;
      const wg::KalkerCoefficients k = wg::kalker_coefficients_extended(q.a / q.b, nu);
      EXPECT_NEAR(c.kalker[j].C11, k.C11, 1e-12 * k.C11) << r.y;
      EXPECT_NEAR(c.kalker[j].C23, k.C23, 1e-12 * k.C23) << r.y;
      largest_ab = std::max(largest_ab, q.a / q.b);
    }
  }
  EXPECT_GT(largest_ab, 10.0);  // the table reaches beyond Kalker's table (the flange)
  // three grid rows around y = 2 mm made conformal on the left wheel
  std::vector<std::size_t> grid;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (!t.rows[i].L.second && !t.rows[i].R.second) grid.push_back(i);
  std::size_t k0 = 0;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (std::abs(t.rows[grid[k]].y - 2e-3) < std::abs(t.rows[grid[k0]].y - 2e-3)) k0 = k;
  const wg::ContactPoint lo = t.rows[grid[k0 - 2]].L.first, hi = t.rows[grid[k0 + 2]].L.first;
  for (int d = -1; d <= 1; ++d) {
    wg::ContactPoint& q = t.rows[grid[k0 + d]].L.first;
    q.a = q.b = q.C11 = q.C22 = q.C23 = q.C33 = std::numeric_limits<double>::quiet_NaN();
  }
  const ContactTableLookup filled = ContactTableLookup::from_table(t, nu);
  for (int d = -1; d <= 1; ++d) {
    const double w = (d + 2) / 4.0;
    const TableContact c = filled.at(t.rows[grid[k0 + d]].y);
    EXPECT_NEAR(c.a[0], (1 - w) * lo.a + w * hi.a, 1e-15);
    EXPECT_NEAR(c.b[0], (1 - w) * lo.b + w * hi.b, 1e-15);
  }
  // a table without a, b: no patch (the runs take [parameters] a, b, docs/model.md §27.8)
  for (wg::ContactRow& r : t.rows)
    for (wg::WheelContact* w : {&r.L, &r.R}) w->first.a = w->first.b = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ContactTableLookup::from_table(t, nu).has_patch());
}

// A table whose patch is [parameters]' at every row (a, b of §2; C11 = pi / h1, C22 = pi / h2
// for Vermeulen-Johnson, Kalker's table at a/b for the other laws) gives the runs on
// [parameters]' patch: the fixed patch, GPE on both wheels, on the tread at 60 m/s. Not bit
// for bit: h_i = pi / (pi / h_i) and the cubic of a constant channel are exact to an ulp or
// two. The runs take RK4 at a fixed step of 0.1 ms (an adaptive run's accepted steps would
// differ where an error estimate crosses its limit, which moves the trajectory by the
// integrator's own error, 1e-9 at rtol 1e-11); tolerance 1e-12 (measured 8e-16 to 4e-15). The
// right-hand side itself on states over the tread is compared too, to 1e-13 of each
// component's largest magnitude (measured 4e-16 to 1e-15).
// The Hertz patch is not compared this way: the table's patch scales with N_j / (N0 sec
// gamma_j), [parameters]' with N_j / N0 (§27.9).
TEST(TablePatch, ParametersPatchAtEveryRowGivesTheParametersRuns) {
  const wg::ContactTable base = s1002_table();
  for (CreepLaw law : {CreepLaw::vermeulen_johnson, CreepLaw::shen_hedrick_elkins, CreepLaw::kalker_linear}) {
    Parameters p;
    p.e_L = p.e_R = 0.3e-3;
    p.beta = std::numbers::pi / 3;
    p.contact.law = law;
    p.contact.spin = law != CreepLaw::vermeulen_johnson;
    wg::ContactTable t = base;
    const wg::KalkerCoefficients k = wg::kalker_coefficients(p.a / p.b, p.contact.poisson);
    for (wg::ContactRow& r : t.rows)
      for (wg::WheelContact* w : {&r.L, &r.R}) {
        wg::ContactPoint& q = w->first;
        q.a = p.a, q.b = p.b;
        if (law == CreepLaw::vermeulen_johnson) {
          q.C11 = std::numbers::pi / p.h1, q.C22 = std::numbers::pi / p.h2, q.C23 = 1, q.C33 = 1;
        } else {
          q.C11 = k.C11, q.C22 = k.C22, q.C23 = k.C23, q.C33 = k.C33;
        }
      }
    auto fixed_step = [](const Parameters& q) {
      RunSpec r = tread_run(q);
      r.integrator.method = Method::RK4;
      r.integrator.dt = 1e-4;
      return r;
    };
    p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(t));
    const Model m_parameters = make_model(p, 60.0);
    const std::vector<State> parameters_patch = samples(fixed_step(p));
    p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(t, p.contact.poisson));
    ASSERT_TRUE(p.contact_table->has_patch());
    const Model m_table = make_model(p, 60.0);
    const std::vector<State> table_patch = samples(fixed_step(p));
    EXPECT_LT(relative_difference(parameters_patch, table_patch), 1e-12) << to_string(law);
    State scale = State::Zero(), diff = State::Zero();
    for (int i = 0; i < 40; ++i) {
      State x;
      x << 1e-5 * std::sin(i), 5e-3 * std::sin(0.7 * i), 2e-3 * std::cos(1.3 * i), 1e-3 * std::cos(i), 0.05 * std::sin(2.1 * i),
          0.05 * std::cos(0.4 * i);
      State a, b;
      rhs(m_parameters, x, 0.01 * i, FlangeBranch::Free, a);
      rhs(m_table, x, 0.01 * i, FlangeBranch::Free, b);
      scale = scale.cwiseMax(a.cwiseAbs());
      diff = diff.cwiseMax((a - b).cwiseAbs());
    }
    for (int k = 0; k < state_size; ++k) EXPECT_LE(diff[k], 1e-13 * scale[k]) << to_string(law) << " " << k;
    // and the table's own patch does differ (the case tests something)
    p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(base, p.contact.poisson));
    EXPECT_GT(relative_difference(parameters_patch, samples(fixed_step(p))), 1e-3) << to_string(law);
  }
}

// The Hertz scaling of each contact's patch (docs/model.md §27.9): with Kalker's linear law
// the creep force of wheel j is -G a_j b_j k_j^2 C11,j xi_x,j with k_j = (N_j / (N0 sec
// gamma_j))^(1/3) = (Q_j / N0)^(1/3) and a_j, b_j, C11,j the lookup's at y, written out here
// from the outputs' loads; a large GPE so that the loads swing by +-40 %. The fixed patch
// gives k_j = 1. Tolerance 1e-12 relative (the force is that product, rounded).
TEST(TablePatch, HertzScalingOfEachContactsPatchWithItsLoad) {
  Parameters p;
  p.e_L = 2e-3, p.e_R = 1e-3;
  p.beta = 1.0;
  p.contact.law = CreepLaw::kalker_linear;
  for (PatchModel patch : {PatchModel::hertz, PatchModel::fixed}) {
    p.contact.patch = patch;
    p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(s1002_table(), p.contact.poisson));
    const Model m = make_model(p, 70.0);
    State x;
    x << 0.0, 2.5e-3, 1e-4, 1e-3, 1e-2, 1e-2;
    double swing = 0;
    for (double t : {0.0, 0.011, 0.023, 0.037, 0.05}) {
      Forces f;
      evaluate_forces(m, x, t, FlangeBranch::Free, f);
      const TableContact c = p.contact_table->at(x[Y]);
      for (int j = 0; j < 2; ++j) {
        const double sec_g = std::sqrt(1 + c.tan_gamma[j] * c.tan_gamma[j]);
        const double Q = f.wheel[j].N / sec_g;
        swing = std::max(swing, std::abs(Q / p.N0 - 1));
        const double k = patch == PatchModel::hertz ? std::cbrt(Q / p.N0) : 1.0;
        const double expected = -p.G * c.a[j] * c.b[j] * k * k * c.kalker[j].C11 * f.wheel[j].xi_x;
        EXPECT_NEAR(f.wheel[j].Fx, expected, 1e-12 * std::abs(expected)) << t << " " << j;
      }
    }
    EXPECT_GT(swing, 0.3);
  }
}

// The speed derivative of the right-hand side on the table's patch (docs/model.md §14, used by
// the continuation) against a central difference over two models at v +- 1e-3 m/s: the
// creep derivative takes each contact's patch. Tolerance 1e-5 of the largest entry (the
// difference's truncation; the law's own derivative is a central difference too).
TEST(TablePatch, SpeedDerivativeTakesEachContactsPatch) {
  Parameters p;
  p.e_L = p.e_R = 0.3e-3;
  p.contact.law = CreepLaw::shen_hedrick_elkins;
  p.contact.spin = true;
  p.contact.patch = PatchModel::hertz;
  p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(s1002_table(), p.contact.poisson));
  State x;
  x << 1e-5, 2e-3, 1e-4, 1e-4, 2e-2, 3e-2;
  const double v = 50.0, h = 1e-3, t = 0.1;
  const Model m = make_model(p, v), up = make_model(p, v + h), down = make_model(p, v - h);
  const State d = rhs_speed_derivative(m, x, t, FlangeBranch::Free);
  State fu, fd;
  rhs(up, x, t, FlangeBranch::Free, fu);
  rhs(down, x, t, FlangeBranch::Free, fd);
  const State numeric = (fu - fd) / (2 * h);
  const double scale = numeric.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (int i = 0; i < state_size; ++i) EXPECT_NEAR(d[i], numeric[i], 1e-5 * scale) << i;
}

// Klingel's kinematic wavelength on S1002 / UIC60 1:40 (docs/model.md §27.7) on each contact's
// patch: the free wheelset (suspension 1e-3 of the paper's, no damping, G 100 times the paper's
// so that the creep holds it to rolling) at 2 m/s released at 2 mm rolls 2 pi sqrt(e r0 /
// tan gamma_e(A)) with EN 15302's equivalent conicity at its amplitude. Tolerance 2 % as in
// test_profile_equations.cpp's check on §2's patch.
TEST(TablePatch, KlingelWavelengthOnEachContactsPatch) {
  Parameters p;
  p.s_x *= 1e-3, p.s_y *= 1e-3, p.k_x = 0, p.k_y = 0;
  p.G *= 100;
  const wg::ContactTable t = s1002_table();
  p.contact_table = std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(t, p.contact.poisson));
  ASSERT_TRUE(p.contact_table->has_patch());
  p.b0 = t.tape_circle_Y;
  RunSpec r = tread_run(p);
  r.speed = 2.0;
  r.duration = 24.0;
  r.initial[Y] = 2e-3;
  r.integrator.rtol = 1e-9;
  r.integrator.atol = 1e-13;
  std::vector<double> ts, ys;
  const RunSummary s = simulate(r, [&](double time, const State& x, const Outputs&) { ts.push_back(time), ys.push_back(x[Y]); });
  ASSERT_EQ(s.status, RunStatus::Completed);
  std::vector<double> crossings;
  for (std::size_t i = 1; i < ys.size(); ++i)
    if (ys[i - 1] > 0 && ys[i] <= 0) crossings.push_back(ts[i - 1] + (ts[i] - ts[i - 1]) * ys[i - 1] / (ys[i - 1] - ys[i]));
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double amplitude = 0;
  for (std::size_t i = 0; i < ys.size(); ++i)
    if (ts[i] >= crossings.front() && ts[i] <= crossings.back()) amplitude = std::max(amplitude, std::abs(ys[i]));
  const double tan_ge = wg::equivalent_conicity(wg::delta_r_of(t), amplitude);
  const double klingel = 2 * std::numbers::pi * std::sqrt(p.b0 * p.r0 / tan_ge);
  EXPECT_NEAR(r.speed * period / klingel, 1.0, 0.02) << "A = " << amplitude << " m, tan gamma_e = " << tan_ge;
}

TEST(TablePatch, VermeulenJohnsonInlineIsTheDispatchersForce) {
  // The right-hand side on a table's patch takes Vermeulen-Johnson's closed form inline
  // (table_vermeulen_johnson, docs/model.md §27.9) instead of wheel_creep_force's dispatch:
  // the same constants and the same Hertz scale, so the same bits, fixed and Hertz patch,
  // below and at the reference load, saturated and lifted (N <= 0: no force). The patch is the
  // centred one of S1002 / UIC60 (§27.9's numbers), N_ref the table's N0 sec(gamma).
  for (PatchModel pm : {PatchModel::fixed, PatchModel::hertz}) {
    Parameters p;
    p.contact.patch = pm;
    const Model m = make_model(p, 40.0);
    const wg::KalkerCoefficients k{3.76, 3.35, 1.21, 0.92};
    const double a = 4.86e-3, b = 9.84e-3, N_ref = p.N0 * 1.0012;
    for (double N : {-1.0, 0.0, 0.6 * p.N0, N_ref, 1.4 * p.N0})
      for (double xi : {1e-5, 3e-3, 0.05}) {
        const WheelCreepForce d = wheel_creep_force(m.contact, table_patch(m.contact, a, b, k, N_ref), xi, -0.7 * xi, 0.0, N);
        const CreepForce c = table_vermeulen_johnson(m.contact, a, b, k.C11, k.C22, N_ref, xi, -0.7 * xi, N);
        EXPECT_EQ(c.Fx, d.Fx) << N << " " << xi;
        EXPECT_EQ(c.Fy, d.Fy) << N << " " << xi;
        EXPECT_EQ(c.u, d.u) << N << " " << xi;
      }
  }
}

TEST(TablePatch, WheelsetSystemsTableRightHandSideIsTheGeneralPaths) {
  // WheelsetSystem takes the table's generic forces directly on the ideal track (table_rhs,
  // docs/model.md §27.3) instead of the general path's tests of the track, the table and the
  // law: evaluate_forces() still takes the general path (evaluate_forces_on), so the two must
  // give the same bits at the same sin and cos of the wheel angle (WheelAngle's, as the
  // system's), with each contact's patch (fixed and Hertz) and on §2's patch, at states on
  // the tread, in two-point and flange contact and beyond the table's 12 mm.
  const wg::ContactTable t = s1002_table();
  for (bool own_patch : {true, false})
    for (PatchModel pm : {PatchModel::fixed, PatchModel::hertz}) {
      if (!own_patch && pm == PatchModel::hertz) continue;  // §2's patch is fixed on a table (§27.10)
      Parameters p;
      p.e_L = p.e_R = 0.3e-3;
      p.contact.patch = pm;
      p.contact_table = std::make_shared<const ContactTableLookup>(
          own_patch ? ContactTableLookup::from_table(t, p.contact.poisson) : ContactTableLookup::from_table(t));
      const Model m = make_model(p, 70.0);
      ASSERT_TRUE(table_forces_are_generic(m));
      const WheelsetSystem sys(m);
      WheelAngle angle(m.Omega, m.p.sigma_L);
      for (int i = 0; i < 40; ++i) {
        State x;
        x << 1e-5 * std::sin(i), 13e-3 * std::sin(0.7 * i), 2e-3 * std::cos(1.3 * i), 1e-3 * std::cos(i),
            0.05 * std::sin(2.1 * i), 0.05 * std::cos(0.4 * i);
        State a, b;
        const double t = 0.01 * i;
        sys(x, a, t);
        double s_th, c_th;
        angle.sincos(t, s_th, c_th);
        Forces f;
        evaluate_forces(m, x, t, s_th, c_th, FlangeBranch::Free, f);
        rhs_from_forces(m, x, f, b);
        for (int k = 0; k < state_size; ++k) EXPECT_EQ(a[k], b[k]) << own_patch << " " << i << " " << k;
      }
    }
}
