// The bogie and the car (docs/model.md §29): the fixed-frame limit against the single
// wheelset's trajectories and critical speed, mirror symmetry, the rigid bogie's kinematic
// wavelength on a cone, the independent SciPy reference (tests/reference/vehicle_ref.py:
// trajectories and eigenvalues), and `wheelset run`'s files on a bogie.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <complex>
#include <numbers>
#include <vector>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/results/vehicle_run.hpp"
#include "command_output.hpp"
#include <nlohmann/json.hpp>
#include "vehicle_reference.hpp"
#include "vehicle_test_support.hpp"
#include "wheelset_test_paths.hpp"

using namespace wheelset;

namespace {

// A bogie whose frame is F times heavier and its secondary suspension F times stiffer and
// more damped (docs/model.md §29.7).
VehicleParameters heavy_frame_bogie(double F) {
  VehicleParameters vp;
  vp.vehicle = Vehicle::bogie;
  return test::heavy_stiff(vp, F);
}

std::vector<double> sample_times(double t_end, int n) {
  std::vector<double> t;
  for (int k = 1; k <= n; ++k) t.push_back(t_end * k / n);
  return t;
}

// Largest deviation of wheelset i's samples from the single wheelset's, relative to the
// single wheelset's largest |y| and |psi| [-].
struct LimitError {
  double y = 0.0, psi = 0.0;
};

LimitError fixed_frame_error(double F, double v) {
  const Parameters p = test::gpe_wheelset();
  VehicleParameters vp = heavy_frame_bogie(F);
  vp.other_wheelsets[0] = {0.2e-3, 0.6e-3, 2.5, 1.3};
  const VehicleModel vm = make_vehicle_model(p, vp, v);
  BogieSystem sys(vm);
  BogieSystem::state_type x0 = BogieSystem::state_type::Zero();
  x0[0 * 6 + Y] = 2e-3;
  x0[0 * 6 + PSIDOT] = 1e-3;
  x0[1 * 6 + Y] = -1e-3;
  const std::vector<double> times = sample_times(2.0, 200);
  const auto bogie = test::dense_samples(sys, x0, times);
  LimitError e;
  for (int i = 0; i < 2; ++i) {
    WheelsetSystem single(vm.wheelset[std::size_t(i)]);
    const auto ref = test::dense_samples(single, State(x0.segment<6>(6 * i)), times);
    double y_max = 0.0, psi_max = 0.0, dy = 0.0, dpsi = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      y_max = std::max(y_max, std::abs(ref[k][Y]));
      psi_max = std::max(psi_max, std::abs(ref[k][PSI]));
      dy = std::max(dy, std::abs(bogie[k][6 * i + Y] - ref[k][Y]));
      dpsi = std::max(dpsi, std::abs(bogie[k][6 * i + PSI] - ref[k][PSI]));
    }
    e.y = std::max(e.y, dy / y_max);
    e.psi = std::max(e.psi, dpsi / psi_max);
  }
  return e;
}

// A bogie and a car with GPE on every wheelset and damped frames (k_z > 0 so that every
// parameter enters).
VehicleParameters reference_vehicle(Vehicle kind) {
  VehicleParameters vp;
  vp.vehicle = kind;
  vp.bogie.k_z = 3.0e3;
  vp.other_wheelsets = {{{0.2e-3, 0.6e-3, 2.5, 1.3}, {0.0, 0.5e-3, 0.0, 0.7}, {1e-3, 0.4e-3, 3.0, 0.2}}};
  return vp;
}

// Trajectory of the vehicle against the reference's to 1e-6 of each component's largest
// value (both integrate to rtol 1e-12; 1e-6 is the reference comparisons' tolerance,
// tests/reference/README.md).
template <int N>
void compare_trajectory_with_reference(Vehicle kind, double v) {
  using Sys = VehicleSystem<N>;
  using Vec = typename Sys::state_type;
  const Parameters p = test::gpe_wheelset();
  const VehicleParameters vp = reference_vehicle(kind);
  const VehicleModel vm = make_vehicle_model(p, vp, v);
  Sys sys(vm);
  Vec x0 = Vec::Zero();
  x0[Y] = 3e-3;
  x0[PSIDOT] = 2e-3;
  x0[6 + Y] = -1e-3;
  x0[6 * N + BY] = 1e-3;
  x0[6 * N + BPHIDOT] = 2e-3;
  const std::vector<double> times = sample_times(1.0, 50);
  const std::vector<Vec> ours = test::dense_samples(sys, x0, times);
  const double worst = test::compare_trajectory_with_reference(test::reference_input(p, vp, v), x0, times, ours);
  testing::Test::RecordProperty("worst_relative_error", testing::PrintToString(worst));
}

// Eigenvalues against the reference's to 1e-8 of |lambda| (each of ours matched to the
// nearest of the reference's).
void compare_eigenvalues_with_reference(Vehicle kind, double v) {
  const Parameters p;
  const VehicleParameters vp = reference_vehicle(kind);
  nlohmann::json in = test::reference_input(p, vp, v);
  in["command"] = "eigenvalues";
  const nlohmann::json out = test::vehicle_reference(in);
  ASSERT_TRUE(out.contains("re")) << out.dump();
  std::vector<std::complex<double>> ref;
  for (std::size_t k = 0; k < out["re"].size(); ++k) ref.emplace_back(out["re"][k].get<double>(), out["im"][k].get<double>());
  const std::vector<std::complex<double>> ours = vehicle_eigenvalues(p, vp, v);
  ASSERT_EQ(ours.size(), ref.size());
  double worst = 0.0;
  for (const std::complex<double>& l : ours) {
    double best = 1e300;
    for (const std::complex<double>& r : ref) best = std::min(best, std::abs(l - r));
    worst = std::max(worst, best / std::abs(l));
    EXPECT_LT(best, 1e-8 * std::abs(l)) << l;
  }
  testing::Test::RecordProperty("worst_relative_error", testing::PrintToString(worst));
}

}  // namespace

TEST(VehicleReference, BogieTrajectory) { compare_trajectory_with_reference<2>(Vehicle::bogie, 40.0); }
TEST(VehicleReference, CarTrajectory) { compare_trajectory_with_reference<4>(Vehicle::car, 40.0); }
TEST(VehicleReference, BogieEigenvalues) {
  for (double v : {20.0, 60.0, 150.0}) compare_eigenvalues_with_reference(Vehicle::bogie, v);
}
TEST(VehicleReference, CarEigenvalues) {
  for (double v : {20.0, 60.0, 150.0}) compare_eigenvalues_with_reference(Vehicle::car, v);
}

TEST(VehicleModel, FrameAtRestGivesTheSingleWheelsetsRightHandSide) {
  // a frame at rest is the fixed frame of §7: each wheelset's slopes are §7's to the bit
  const Parameters p = test::gpe_wheelset();
  VehicleParameters vp;
  vp.vehicle = Vehicle::car;
  vp.other_wheelsets = {{{0.2e-3, 0.6e-3, 2.5, 1.3}, {0.0, 0.5e-3, 0.0, 0.0}, {1e-3, 1e-3, 3.0, 0.2}}};
  const VehicleModel vm = make_vehicle_model(p, vp, 40.0);
  CarSystem sys(vm);
  CarSystem::state_type x = CarSystem::state_type::Zero(), dx;
  for (int i = 0; i < 4; ++i) {
    x[6 * i + Y] = 1e-3 * (i + 1) * (i % 2 ? -1 : 1);
    x[6 * i + PSI] = 2e-4 * (i + 1);
    x[6 * i + YDOT] = 0.01 * i;
    x[6 * i + XDOT] = 1e-3;
  }
  for (double t : {0.0, 0.123, 1.7}) {
    sys(x, dx, t);
    for (int i = 0; i < 4; ++i) {
      const State xi = x.segment<6>(6 * i);
      State ref;
      WheelsetSystem single(vm.wheelset[std::size_t(i)]);
      single(xi, ref, t);
      for (int c = 0; c < 6; ++c) EXPECT_EQ(dx[6 * i + c], ref[c]) << "wheelset " << i << " component " << c << " t=" << t;
    }
  }
}

TEST(VehicleModel, HeavyStiffFrameReproducesTheSingleWheelsetsTrajectories) {
  // The frame's displacement under the primary forces is ~ (2 s_y) / (2 k_sy F) of the
  // wheelset's (docs/model.md §29.7): ~2e-5 at F = 1e6, ~2e-8 at F = 1e9. The error must
  // fall as 1/F (within a factor 2 of 1000 from 1e6 to 1e9) and be below 1e-6 at F = 1e9.
  const LimitError e6 = fixed_frame_error(1e6, 30.0);
  const LimitError e9 = fixed_frame_error(1e9, 30.0);
  RecordProperty("error_y_1e6", testing::PrintToString(e6.y));
  RecordProperty("error_y_1e9", testing::PrintToString(e9.y));
  EXPECT_LT(e9.y, 1e-6);
  EXPECT_LT(e9.psi, 1e-6);
  EXPECT_GT(e6.y / e9.y, 500.0);
  EXPECT_LT(e6.y / e9.y, 2000.0);
  EXPECT_LT(e6.y, 1e-4);
}

TEST(VehicleModel, HeavyStiffFrameReproducesTheSingleWheelsetsCriticalSpeed) {
  // v_cr of the single wheelset and of the bogie, whose wheelset blocks are the same
  // analytic Jacobian (§29.6). At F = 1e9 the frame's coupling shifts v_cr by ~1e-8
  // relative; both bisections stop at 1e-5 m/s.
  Parameters p;
  const LinearCriticalSpeed single = linear_critical_speed(p, 5.0, 300.0);
  ASSERT_TRUE(single.found);
  const VehicleCriticalSpeed bogie = vehicle_linear_critical_speed(p, heavy_frame_bogie(1e9), 5.0, 300.0);
  ASSERT_TRUE(bogie.found);
  EXPECT_NEAR(bogie.v_cr, single.v_cr, 1e-6 * single.v_cr + 2e-5);
  EXPECT_NEAR(bogie.frequency_hz, single.frequency_hz, 1e-6 * single.frequency_hz);
  // the two wheelsets hunt, the frame stays
  EXPECT_TRUE(bogie.moves_most == "wheelset1" || bogie.moves_most == "wheelset2") << bogie.moves_most;
}

TEST(VehicleModel, MirroredBogieRunsTheMirroredTrajectory) {
  // y -> -y, psi -> -psi, phi -> -phi with each wheelset's GPE mirrored (left <-> right:
  // e_L' = e_R, e_R' = e_L, sigma_L' = sigma_L + beta, beta' = -beta). The wheel angle grid
  // of each wheelset evaluates its sines to ~1e-15; the tolerance 1e-9 of each component's
  // largest value leaves room for the trajectory's growth of that round-off over 1.5 s.
  Parameters pa = test::gpe_wheelset();
  VehicleParameters va;
  va.vehicle = Vehicle::bogie;
  va.other_wheelsets[0] = {0.2e-3, 0.6e-3, 2.5, 1.3};
  Parameters pb = pa;
  pb.e_L = pa.e_R;
  pb.e_R = pa.e_L;
  pb.sigma_L = pa.sigma_L + pa.beta;
  pb.beta = -pa.beta;
  VehicleParameters vb = va;
  const WheelsetGpe g = va.other_wheelsets[0];
  vb.other_wheelsets[0] = {g.e_R, g.e_L, -g.beta, g.sigma_L + g.beta};
  const VehicleModel ma = make_vehicle_model(pa, va, 45.0), mb = make_vehicle_model(pb, vb, 45.0);
  BogieSystem sa(ma), sb(mb);
  using Vec = BogieSystem::state_type;
  Vec xa = Vec::Zero();
  xa[Y] = 4e-3;
  xa[6 + PSI] = 1e-3;
  xa[12 + BY] = 1e-3;
  xa[12 + BPHIDOT] = 1e-3;
  Vec mirror = Vec::Ones();
  for (int i = 0; i < 2; ++i)
    for (int c : {Y, PSI, YDOT, PSIDOT}) mirror[6 * i + c] = -1.0;
  for (int c = 0; c < 6; ++c) mirror[12 + c] = -1.0;
  const Vec xb = mirror.cwiseProduct(xa);
  const std::vector<double> times = sample_times(1.5, 150);
  const auto ta = test::dense_samples(sa, xa, times), tb = test::dense_samples(sb, xb, times);
  Vec scale = Vec::Zero();
  for (const Vec& x : ta) scale = scale.cwiseMax(x.cwiseAbs());
  for (std::size_t k = 0; k < times.size(); ++k)
    for (int c = 0; c < Vec::RowsAtCompileTime; ++c)
      EXPECT_NEAR(tb[k][c], mirror[c] * ta[k][c], 1e-9 * scale[c]) << "t=" << times[k] << " c=" << c;
}

namespace {

// The least damped oscillatory eigenvalue's wavelength v 2 pi / Im(lambda) [m] of a rigid
// bogie: primary x 1e8, creep coefficients x 1e4 (G), no lateral or yaw secondary
// suspension (the free bogie of the formulas below), at 5 m/s.
double rigid_bogie_wavelength(Parameters p, double v) {
  p.s_x *= 1e8;
  p.s_y *= 1e8;
  p.G *= 1e4;
  VehicleParameters vp;
  vp.vehicle = Vehicle::bogie;
  vp.bogie.k_sy = vp.bogie.c_sy = vp.bogie.k_spsi = vp.bogie.c_spsi = 0.0;
  double best_ratio = 1e300, omega = 0.0;
  for (const std::complex<double>& l : vehicle_eigenvalues(p, vp, v))
    if (l.imag() > 1e-6 && -l.real() / std::abs(l) < best_ratio) {
      best_ratio = -l.real() / std::abs(l);
      omega = l.imag();
    }
  return omega > 0.0 ? v * 2.0 * std::numbers::pi / omega : 0.0;
}

}  // namespace

TEST(VehicleModel, RigidBogieOnAConeHasTheKinematicWavelength) {
  // Equal longitudinal and lateral creep coefficients (h1 = h2): the rigid bogie's
  // wavelength 2 pi sqrt(r0 b0 (1 + a_b^2 / b0^2) / lambda) (docs/model.md §29.7). 2 % as
  // the check asks; the creep and primary stiffness above leave ~1e-4.
  Parameters p;
  p.h2 = p.h1;
  const double a_b = BogieParameters{}.a_b;
  const double expected = 2.0 * std::numbers::pi * std::sqrt(p.r0 * p.b0 * (1.0 + a_b * a_b / (p.b0 * p.b0)) / p.lambda);
  const double wavelength = rigid_bogie_wavelength(p, 5.0);
  RecordProperty("wavelength", std::to_string(wavelength));
  EXPECT_NEAR(wavelength, expected, 0.02 * expected);
}

TEST(VehicleModel, RigidBogieWavelengthFollowsTheCreepCoefficientRatio) {
  // The paper's h1 != h2: f22 / f11 = h1 / h2 (docs/model.md §4) enters the rigid bogie's
  // wavelength as 2 pi sqrt(r0 b0 (1 + (f22 / f11) a_b^2 / b0^2) / lambda) (§29.7), 3.6 %
  // shorter than with f22 = f11: a 1 % tolerance tells the two apart.
  Parameters p;
  const double a_b = BogieParameters{}.a_b;
  const double ratio = p.h1 / p.h2;
  const double expected =
      2.0 * std::numbers::pi * std::sqrt(p.r0 * p.b0 * (1.0 + ratio * a_b * a_b / (p.b0 * p.b0)) / p.lambda);
  EXPECT_NEAR(rigid_bogie_wavelength(p, 5.0), expected, 0.01 * expected);
}

TEST(VehicleRun, CliWritesEveryBodyAndTheWorstWheel) {
  // `wheelset run` on the bogie example: each body's columns and summary entries, the safety
  // criteria the largest over the wheelsets (docs/model.md §29.5a), and the first row's
  // states the initial ones (every wheelset at [initial] y = 2 mm, the frame at rest)
  const std::string out = std::string(testing::TempDir()) + "vehicle_cli_run";
  const std::string cmd = std::string(WHEELSET_BINARY) + " run " WHEELSET_SOURCE_DIR
                          "/examples/cooperrider_bogie.toml --out " + out + " --quiet --no-progress 2>&1; echo rc=$?";
  const std::string text = command_output(cmd);
  ASSERT_NE(text.find("rc=0"), std::string::npos) << text;
  std::ifstream js(out + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(js);
  EXPECT_EQ(s["vehicle"], "bogie");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["max_YQ"].get<double>(),
            std::max(s["wheelset1.max_YQ"].get<double>(), s["wheelset2.max_YQ"].get<double>()));
  EXPECT_EQ(s["max_SumY"].get<double>(),
            std::max(s["wheelset1.max_SumY"].get<double>(), s["wheelset2.max_SumY"].get<double>()));
  EXPECT_GT(s["frame1.max_y"].get<double>(), 0.0);
  EXPECT_EQ(s["input"]["model"]["vehicle"], "bogie");
  std::ifstream csv(out + "/timeseries.csv");
  std::string comment, header, first;
  std::getline(csv, comment);
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, [] {
    std::string h;
    for (const std::string& c : results::vehicle_timeseries_columns(Vehicle::bogie)) h += (h.empty() ? "" : ",") + c;
    return h;
  }());
  for (const char* column : {"wheelset1.y", "wheelset2.YQ_L", "frame1.psi", "frame1.phidot"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  std::vector<double> row;
  std::stringstream ss(first);
  for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
  ASSERT_EQ(row.size(), results::vehicle_timeseries_columns(Vehicle::bogie).size());
  EXPECT_EQ(row[1 + Y], 2e-3);       // wheelset1.y
  EXPECT_EQ(row[1 + 13 + Y], 2e-3);  // wheelset2.y (13 columns per wheelset)
  EXPECT_EQ(row[1 + 26 + BY], 0.0);  // frame1.y
}
