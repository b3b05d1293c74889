// The bogie and the car on an irregular track (docs/model.md §29.12): each wheelset meets the
// one realisation at its own distance a_i behind the leading wheelset. Checked against the
// single wheelset in the fixed-frame limit of §29.7 on a measured-track sinusoid shifted by
// a_i (the file path of §28.4, which knows nothing of the vehicle's offsets), the linear
// analysis on the ideal track, and `wheelset run` on a bogie on a sinusoid; the track model
// on a vehicle is tests/unit/test_vehicle_track.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "command_output.hpp"
#include "vehicle_test_support.hpp"
#include "wheelset_test_paths.hpp"

using namespace wheelset;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double wavelength = 20.0;                            // [m]
constexpr double amplitude[4] = {1e-3, 0.8e-3, 0.4e-3, 0.2e-3};  // alignment, level, cross level, gauge [m]

// The built-in sinusoid of §28.7, every component in phase.
IrregularitySettings built_in_sinusoid() {
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::sinusoid;
  for (int c = 0; c < 4; ++c) o.amplitude[std::size_t(c)] = amplitude[c];
  o.wavelength = wavelength;
  return o;
}

// The same sinusoid delayed by `delay` [m], x_c(s - delay), as a measured track of 8
// wavelengths sampled 400 times each (§28.4): its harmonic sits on the band's grid, so the
// track is the sinusoid within the interpolants' 1e-9 (test_irregularity_runs.cpp).
IrregularitySettings delayed_sinusoid_file(double delay) {
  auto track = std::make_shared<MeasuredTrack>();
  track->path = "delayed sinusoid";
  const int n = 3200;
  for (int i = 0; i < n; ++i) {
    const double s = 8.0 * wavelength * i / n;
    track->s.push_back(s);
    const double sn = std::sin(two_pi * (s - delay) / wavelength);
    for (int c = 0; c < 4; ++c) track->value[std::size_t(c)].push_back(amplitude[c] * sn);
  }
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::file;
  o.measured = track;
  return o;
}

// The fixed-frame limit of §29.7 with GPE on every other wheelset.
VehicleParameters heavy(Vehicle v, double F) {
  VehicleParameters vp;
  vp.vehicle = v;
  vp = test::heavy_stiff(vp, F);
  vp.other_wheelsets = {{{0.2e-3, 0.6e-3, 2.5, 1.3}, {0.0, 0.5e-3, 0.0, 0.0}, {0.4e-3, 0.1e-3, 3.0, 0.2}}};
  return vp;
}

// Each wheelset of the vehicle (F = 1e6, from rest, 2 s at 30 m/s: three wavelengths) against
// the single wheelset on the file's sinusoid delayed by a_i. The fixed-frame test of §29.7
// bounds the frame's part of the difference by 1e-4 of the single wheelset's peak (measured
// 2e-5 there); the two tracks add 1e-8. Wheelset i against the undelayed single wheelset
// (i >= 1) must differ by more than 1e-2 of the peak: the comparison sees the delay.
template <int N>
void compare_with_delayed_single_wheelsets(Vehicle vehicle) {
  const double v = 30.0;
  Parameters p = test::gpe_wheelset();
  p.irregularity = built_in_sinusoid();
  const VehicleParameters vp = heavy(vehicle, 1e6);
  const VehicleModel vm = make_vehicle_model(p, vp, v);
  // the wheelsets' distances behind the leading one, §29.12, and one realisation for all
  const double a_b = vp.bogie.a_b, l_c = vp.car.l_c;
  const std::vector<double> expected =
      N == 2 ? std::vector<double>{0.0, 2 * a_b} : std::vector<double>{0.0, 2 * a_b, 2 * l_c, 2 * l_c + 2 * a_b};
  for (int i = 0; i < N; ++i) {
    EXPECT_NEAR(vm.wheelset[std::size_t(i)].track_offset, expected[std::size_t(i)], 1e-15 * l_c) << i;
    EXPECT_EQ(vm.wheelset[std::size_t(i)].irregularity.get(), vm.wheelset[0].irregularity.get()) << i;
  }
  ASSERT_NE(vm.wheelset[0].irregularity, nullptr);

  VehicleSystem<N> sys(vm);
  const auto x0 = VehicleSystem<N>::state_type::Zero().eval();
  std::vector<double> times;
  for (int k = 1; k <= 200; ++k) times.push_back(2.0 * k / 200);
  const auto run = test::dense_samples(sys, x0, times);
  for (int i = 0; i < N; ++i) {
    const double a_i = expected[std::size_t(i)];
    auto single_run = [&](double delay) {
      Parameters q = wheelset_parameters(p, vp, i);
      q.irregularity = delayed_sinusoid_file(delay);
      const Model m = make_model(q, v);
      WheelsetSystem single(m);
      return test::dense_samples(single, State(State::Zero()), times);
    };
    const auto ref = single_run(a_i);
    double y_max = 0.0, psi_max = 0.0, dy = 0.0, dpsi = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      y_max = std::max(y_max, std::abs(ref[k][Y]));
      psi_max = std::max(psi_max, std::abs(ref[k][PSI]));
      dy = std::max(dy, std::abs(run[k][6 * i + Y] - ref[k][Y]));
      dpsi = std::max(dpsi, std::abs(run[k][6 * i + PSI] - ref[k][PSI]));
    }
    testing::Test::RecordProperty("error_y_wheelset" + std::to_string(i + 1), testing::PrintToString(dy / y_max));
    EXPECT_LT(dy, 1e-4 * y_max) << "wheelset " << i + 1 << " y, peak " << y_max;
    EXPECT_LT(dpsi, 1e-4 * psi_max) << "wheelset " << i + 1 << " psi, peak " << psi_max;
    if (i == 0) continue;
    const auto undelayed = single_run(0.0);
    double from_undelayed = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k)
      from_undelayed = std::max(from_undelayed, std::abs(run[k][6 * i + Y] - undelayed[k][Y]));
    EXPECT_GT(from_undelayed, 1e-2 * y_max) << "wheelset " << i + 1;
  }
}

}  // namespace

TEST(VehicleIrregularity, HeavyBogieGivesEachWheelsetTheDelayedSingleWheelsetsRun) {
  compare_with_delayed_single_wheelsets<2>(Vehicle::bogie);
}

TEST(VehicleIrregularity, HeavyCarGivesEachWheelsetTheDelayedSingleWheelsetsRun) {
  compare_with_delayed_single_wheelsets<4>(Vehicle::car);
}

TEST(VehicleIrregularity, LinearStabilityIsTheIdealTracks) {
  // x = 0 is an equilibrium of the ideal track only: the eigenvalues leave [track] out, bit
  // for bit (§29.12)
  Parameters irregular;
  irregular.irregularity = built_in_sinusoid();
  VehicleParameters vp;
  vp.vehicle = Vehicle::bogie;
  const auto a = vehicle_eigenvalues(irregular, vp, 60.0);
  const auto b = vehicle_eigenvalues(Parameters{}, vp, 60.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << k;
}

TEST(VehicleIrregularity, CliRunsABogieOnASinusoidAndWritesItsRealisation) {
  // `wheelset run` on a bogie on the sinusoid: completes, writes irregularity.csv (one
  // period, 256 rows) beside timeseries.csv, and the trailing wheelset, 2 a_b behind,
  // moves otherwise than the leading one (both start at rest with the same GPE)
  const std::string dir = std::string(testing::TempDir()) + "vehicle_irregular_run";
  const std::string scenario = dir + ".toml";
  {
    std::ofstream f(scenario);
    f << "[model]\nvehicle = \"bogie\"\n[run]\nspeed = \"30 m/s\"\nduration = \"1 s\"\n"
         "[track]\nirregularity = \"sinusoid\"\nwavelength = \"20 m\"\nalignment_amplitude = \"1 mm\"\n";
  }
  const std::string text = command_output(std::string(WHEELSET_BINARY) + " run " + scenario + " --out " + dir +
                                          " --quiet --no-progress 2>&1; echo rc=$?");
  ASSERT_NE(text.find("rc=0"), std::string::npos) << text;
  std::ifstream js(dir + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(js);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["input"]["track"]["irregularity"], "sinusoid");
  const double y1 = s["wheelset1.max_abs_y"].get<double>(), y2 = s["wheelset2.max_abs_y"].get<double>();
  EXPECT_GT(y1, 0.0);
  EXPECT_GT(std::abs(y1 - y2), 1e-3 * y1) << y1 << " " << y2;
  std::ifstream csv(dir + "/irregularity.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#') ++rows;
  EXPECT_EQ(rows, 1 + 256);  // the header and one period of the sinusoid's grid (§28.7)
}
