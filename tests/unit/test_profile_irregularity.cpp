// The equations on a contact table on an irregular track (docs/model.md §27, §28.5): each
// wheel's contact is looked up at its displacement relative to its own rail. Checked against
// the cone: a table of the paper's cone without contact angle, on the same ERRI track, is the
// cone's run on it, rigid and on the track model; against the linearised model: on S1002 /
// UIC60 1:40 the steady response to a sinusoidal alignment is the frequency response of the
// Jacobian with the input vector derived by hand from the table's slopes; and the sweeps on
// N realisations (§28.8) run on profiles with their defining property.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/sweeps/point_on_track_realisations.hpp"

using namespace wheelset;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The paper's cone as a table: dr_j = s_j lambda y, tan(gamma_j) = 0, on +-12 mm (beyond it
// the lookup continues linearly, which is the cone still).
std::shared_ptr<const ContactTableLookup> cone_table(double lambda) {
  const double step = 5e-5;
  std::vector<ContactTableLookup::Values> v;
  for (int k = -240; k <= 240; ++k) v.push_back({lambda * k * step, -lambda * k * step, 0.0, 0.0});
  return std::make_shared<const ContactTableLookup>(-240 * step, step, std::move(v));
}

// S1002 on UIC60 1:40 at 1435 / 1360 mm (docs/model.md §26), the model's r0 at the tape circle.
std::shared_ptr<const ContactTableLookup> s1002_table(const Parameters& p) {
  namespace wg = wheelset::geometry;
  wg::TrackLayout layout;
  layout.nominal_radius = p.r0;
  const wg::ContactGeometry g({wg::s1002(), wg::s1002(), wg::uic60()}, layout);
  return std::make_shared<const ContactTableLookup>(ContactTableLookup::from_table(g.table({5e-5, 0.012})));
}

IrregularitySettings erri_low_track(double length) {
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::erri_low;
  o.seed = 17;
  o.length = length;
  return o;
}

struct Sample {
  State x;
  double N[2];
  double F_flange;
};

std::vector<Sample> run(const RunSpec& spec) {
  std::vector<Sample> out;
  const RunSummary s = simulate(spec, [&](double, const State& x, const Outputs& o) {
    out.push_back({x, {o.N[0], o.N[1]}, o.F_flange});
  });
  EXPECT_EQ(s.status, RunStatus::Completed);
  return out;
}

// Largest difference of y and psi relative to their largest values, and of the loads relative
// to N0, between two runs at the same sample times.
struct Difference {
  double states = 0, loads = 0;
};
Difference difference(const std::vector<Sample>& a, const std::vector<Sample>& b, double N0) {
  EXPECT_EQ(a.size(), b.size());
  double scale_y = 0, scale_psi = 0;
  for (const Sample& s : a) scale_y = std::max(scale_y, std::abs(s.x[Y])), scale_psi = std::max(scale_psi, std::abs(s.x[PSI]));
  Difference d;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    d.states = std::max({d.states, std::abs(a[i].x[Y] - b[i].x[Y]) / scale_y, std::abs(a[i].x[PSI] - b[i].x[PSI]) / scale_psi});
    for (int j = 0; j < 2; ++j) d.loads = std::max(d.loads, std::abs(a[i].N[j] - b[i].N[j]) / N0);
  }
  return d;
}

}  // namespace

// §28.5 on a table: the cone's r_j = R_j + s_j lambda (y - y_rail,j) is the table's
// dr_j(y - y_rail,j) for dr_j = s_j lambda y, and the rails' heights enter both the same way
// (the rigid model's m_w v^2 z_rail'', the track model's Hertz compression), so on one ERRI
// low track (alignment, gauge, level and cross level all nonzero) the two runs are the same
// equations. The cone run stays off its flange (checked: a flange force would be a term the
// table does not have). Tolerance 1e-9 as in TrackModelOnAConeTableIsTheConesTrackModel: the
// closed form of the law against the general path, the interpolant's rounding, rtol 1e-11.
// The track changes the run (checked against the ideal track, > 1e-2), so the case tests it.
TEST(ProfileIrregularity, ConeTableOnAnIrregularTrackIsTheConesRun) {
  for (VerticalModel vertical : {VerticalModel::Rigid, VerticalModel::Track}) {
    Parameters p;
    p.vertical.model = vertical;
    p.e_L = p.e_R = 0.2e-3;
    p.beta = std::numbers::pi / 4;
    RunSpec r;
    r.speed = vertical == VerticalModel::Track ? 80.0 : 25.0;
    r.duration = vertical == VerticalModel::Track ? 0.3 : 0.8;
    r.initial[Y] = 1e-3;
    r.integrator.rtol = 1e-11;
    r.integrator.atol = 1e-15;
    r.output_interval = 1e-3;
    r.parameters = p;
    const std::vector<Sample> ideal = run(r);
    r.parameters.irregularity = erri_low_track(200.0);
    const std::vector<Sample> cone = run(r);
    r.parameters.contact_table = cone_table(p.lambda);
    const std::vector<Sample> table = run(r);
    for (const Sample& s : cone) ASSERT_EQ(s.F_flange, 0.0) << "the cone run must stay off its flange";
    const Difference d = difference(cone, table, p.N0);
    const char* name = vertical == VerticalModel::Track ? "track model" : "rigid";
    std::printf("  %s: cone table against the cone on ERRI low: states %.3g, loads %.3g of N0; ideal track %.3g\n",
                name, d.states, d.loads, difference(cone, ideal, p.N0).states);
    EXPECT_LT(d.states, 1e-9) << name;
    EXPECT_LT(d.loads, 1e-9) << name;
    EXPECT_GT(difference(cone, ideal, p.N0).states, 1e-2) << name;
  }
}

// A sinusoidal alignment a = A sin(2 pi s / wavelength) on S1002 / UIC60 (§28.5, §28.7): each
// wheel's radius and angle are the table's at y - a, so the input is minus the table's part of
// the y column. By hand from the table's slopes at y = 0 (central differences of the lookup)
// and the creep law's linear coefficients f_x = G pi a b / h1 (§4):
//   xddot:   -f_x (dr_L' + dr_R') / (rbar m)              (zero for equal wheels)
//   psiddot:  b0 f_x (dr_L' - dr_R') / (rbar I)
//   yddot:    N0 (tan gamma_L' - tan gamma_R') / m         (the normal forces -s_j Q tan gamma_j)
// The steady response (i omega - J)^-1 B A, J the Jacobian of the centred state on the table
// (§27.6), against the run's response fitted over whole periods once the free motion has
// decayed: 1 %. The amplitude is 0.1 micrometre so that the response stays within 1/100 of a
// table step of y = 0, where the interpolant is its linearisation (its slope changes across a
// step), and the creep law's cubic term is ~1e-7 of the linear one.
TEST(ProfileIrregularity, SinusoidalAlignmentOnS1002MatchesLinearFrequencyResponse) {
  const double v = 20.0, A = 1e-7;  // [m/s], [m]
  Parameters p;
  p.contact_table = s1002_table(p);
  ASSERT_LT(max_real_part(p, v), 0.0) << "the centred state must be stable at " << v << " m/s";
  const StateMatrix J = equilibrium_jacobian(p, v);
  const double decay = -max_real_part(p, v);
  const Model ideal = make_model(p, v);
  const double h = 1e-8;  // [m]
  const TableContact up = p.contact_table->at(h), down = p.contact_table->at(-h);
  double dr[2], dtan[2];
  for (int j = 0; j < 2; ++j) dr[j] = (up.dr[j] - down.dr[j]) / (2 * h), dtan[j] = (up.tan_gamma[j] - down.tan_gamma[j]) / (2 * h);
  ASSERT_GT(dr[LEFT], 0.1);  // S1002 / UIC60's conicity at the centre is 0.41 (§27.8)
  const double f_x = p.G * std::numbers::pi * p.a * p.b / p.h1;  // [N]
  Eigen::Matrix<std::complex<double>, state_size, 1> B = Eigen::Matrix<std::complex<double>, state_size, 1>::Zero();
  B[XDOT] = -f_x * (dr[LEFT] + dr[RIGHT]) / (ideal.rbar * (2.0 * p.m_w));
  B[PSIDOT] = p.b0 * f_x * (dr[LEFT] - dr[RIGHT]) / (ideal.rbar * p.I);
  B[YDOT] = p.N0 * (dtan[LEFT] - dtan[RIGHT]) / (2.0 * p.m_w);

  for (double wavelength : {15.0, 30.0}) {
    Parameters q = p;
    q.irregularity.spectrum = IrregularitySpectrum::sinusoid;
    q.irregularity.wavelength = wavelength;
    q.irregularity.amplitude[ALIGNMENT] = A;
    const Model m = make_model(q, v);
    ASSERT_TRUE(m.irregularity);
    const double omega = two_pi * v / wavelength;  // [rad/s]
    const Eigen::Matrix<std::complex<double>, state_size, state_size> M =
        std::complex<double>(0.0, omega) * Eigen::Matrix<std::complex<double>, state_size, state_size>::Identity() -
        J.cast<std::complex<double>>();
    const Eigen::Matrix<std::complex<double>, state_size, 1> X = M.partialPivLu().solve(B * A);

    const double period = two_pi / omega;
    const double t_fit = std::ceil(25.0 / decay / period) * period;  // 25 time constants
    const int periods_fit = 10, per_period = 64, samples = periods_fit * per_period;
    const double dt = period / per_period;
    WheelsetSystem sys(m);
    State x = State::Zero();
    integrate::DormandPrince54<State> dp;
    integrate::AdaptiveOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-18;
    // projections onto sin and cos over whole periods (midpoint rule on the dense output)
    std::complex<double> y_amp(0.0, 0.0), psi_amp(0.0, 0.0);
    double max_y = 0.0;
    int next = 0;
    integrate::integrate_adaptive(dp, sys, x, 0.0, t_fit + periods_fit * period + dt, opt, [&](const auto& st) {
      State xs;
      while (next < samples) {
        const double t = t_fit + (next + 0.5) * dt;
        if (t > st.t_end()) break;
        st.dense(t, xs);
        y_amp += std::complex<double>(xs[Y] * std::sin(omega * t), xs[Y] * std::cos(omega * t));
        psi_amp += std::complex<double>(xs[PSI] * std::sin(omega * t), xs[PSI] * std::cos(omega * t));
        max_y = std::max(max_y, std::abs(xs[Y]));
        ++next;
      }
      return true;
    });
    ASSERT_EQ(next, samples);
    y_amp *= 2.0 / samples;
    psi_amp *= 2.0 / samples;
    std::printf("  %g m: |y| up to %.3g m; y %.3g, psi %.3g relative to the frequency response\n", wavelength, max_y,
                std::abs(y_amp - X[Y]) / std::abs(X[Y]), std::abs(psi_amp - X[PSI]) / std::abs(X[PSI]));
    EXPECT_LT(max_y, 0.01 * p.contact_table->step()) << wavelength;
    EXPECT_LT(std::abs(y_amp - X[Y]), 0.01 * std::abs(X[Y])) << wavelength << " m: " << y_amp << " vs " << X[Y];
    EXPECT_LT(std::abs(psi_amp - X[PSI]), 0.01 * std::abs(X[PSI])) << wavelength << " m: " << psi_amp << " vs " << X[PSI];
  }
}

// The sweeps on N realisations (§28.8) on profiles: a point on realisations 0..N-1 is
// admissible exactly when it is on each alone, with the largest of their statistics (the
// definition of the criterion on N); and the table reaches the runs (the statistic differs
// from the cone's on the same tracks).
TEST(ProfileIrregularity, PointOnTrackRealisationsOnProfilesHoldsOnEachAlone) {
  Parameters p;
  p.irregularity = erri_low_track(120.0);  // 30 m/s * (2 s + 2 s)
  p.e_L = p.e_R = 0.3e-3;
  Parameters cone = p;
  p.contact_table = s1002_table(p);
  sweeps::MapOptions o;
  o.attractor.settle = 2.0;
  o.attractor.window = 2.0;
  o.track_realisations.count = 2;
  const double speed = 30.0;
  const sweeps::MapPoint all = sweeps::assess_point_on_track_realisations(p, speed, o, 0, 2);
  ASSERT_TRUE(all.track);
  bool every = true;
  double YQ = 0.0, SumY = 0.0;
  for (std::uint64_t r = 0; r < 2; ++r) {
    const sweeps::MapPoint one = sweeps::assess_point_on_track_realisations(p, speed, o, r, 1);
    ASSERT_TRUE(one.track);
    YQ = std::max(YQ, one.track->YQ_2m), SumY = std::max(SumY, one.track->SumY_2m);
    every = every && one.admissible;
  }
  EXPECT_TRUE(every);  // the default wheelset at 30 m/s on ERRI low: admissible on both
  EXPECT_EQ(all.admissible, every);
  EXPECT_EQ(all.track->realisations_run, 2u);
  EXPECT_EQ(all.track->YQ_2m, YQ);
  EXPECT_EQ(all.track->SumY_2m, SumY);
  EXPECT_GT(all.track->SumY_2m, 0.0);
  const sweeps::MapPoint on_cone = sweeps::assess_point_on_track_realisations(cone, speed, o, 0, 2);
  ASSERT_TRUE(on_cone.track);
  EXPECT_NE(on_cone.track->SumY_2m, all.track->SumY_2m);
}
