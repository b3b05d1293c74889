// Out-of-roundness analysis and initial profiles of the wear issue (docs/model.md §8,
// docs/wear.md): harmonic analysis, harmonics from the scenario, measured-profile CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <vector>

#include <unistd.h>

#include "wheelset/wear/oor_growth.hpp"

#include "wheelset/input/profile_text.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/initial_profile.hpp"
#include "wheelset/wear/profile_analysis.hpp"

using namespace wheelset;
using namespace wheelset::wear;
using wheelset::input::parse_harmonics;
using wheelset::input::read_measured_profile;

namespace {

constexpr double pi = std::numbers::pi;

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("wheelset_test_wear_profile_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(WearProfile, HarmonicAnalysisRecoversEveryOrder) {
  // A profile made of orders 1..8 with known amplitudes and phases: the DFT over 60
  // equispaced samples is exact for orders < 30, so only round-off remains
  // (60 terms of ~1e-5 m: 1e-18 m; the bound 1e-15 m leaves a margin of 1000).
  const int n = 60;
  std::vector<double> r(n, 0.4572);
  double amp[9], ph[9];
  for (int o = 1; o <= 8; ++o) {
    amp[o] = 1e-6 * (9 - o);
    ph[o] = 0.3 * o - 1.0;
    for (int k = 0; k < n; ++k) r[k] += amp[o] * std::cos(o * segment_centre(k, n) - ph[o]);
  }
  const ProfileStats s = analyse_profile(r);
  EXPECT_NEAR(s.mean, 0.4572, 1e-15);
  for (int o = 1; o <= 8; ++o) {
    EXPECT_NEAR(s.amplitude[o], amp[o], 1e-15) << "order " << o;
    EXPECT_NEAR(std::remainder(s.phase[o] - ph[o], 2 * pi), 0.0, 1e-9) << "order " << o;
  }
  double lo = 1, hi = 0;
  for (double v : r) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_DOUBLE_EQ(s.oor_pp, hi - lo);
}

TEST(WearProfile, ParsesHarmonicList) {
  const auto h = input::parse_harmonics("2: 20 um, 30 deg; 3: 0.005 mm");
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].order, 2);
  EXPECT_DOUBLE_EQ(h[0].amplitude, 20e-6);
  EXPECT_DOUBLE_EQ(h[0].phase, 30 * pi / 180);
  EXPECT_EQ(h[1].order, 3);
  EXPECT_DOUBLE_EQ(h[1].amplitude, 5e-6);
  EXPECT_EQ(h[1].phase, 0.0);
  EXPECT_TRUE(input::parse_harmonics("").empty());
  EXPECT_THROW(input::parse_harmonics("two: 1 um"), std::invalid_argument);
  EXPECT_THROW(input::parse_harmonics("2: 1 kg"), std::invalid_argument);
  EXPECT_THROW(input::parse_harmonics("2 1 um"), std::invalid_argument);
  EXPECT_THROW(input::parse_harmonics("0: 1 um"), std::invalid_argument);
}

TEST(WearProfile, ScenarioHarmonicsGiveTheSameHarmonics) {
  const Scenario s = input::parse_scenario(
      "[parameters]\nr0 = \"460 mm\"\n[wear]\nharmonics_L = \"1: 10 um, 20 deg; 2: 30 um, -40 deg\"\n"
      "harmonics_R = \"5: 3 um, 90 deg\"\nradius_offset_R = \"-0.2 mm\"\n",
      "inline.toml");
  const auto r = initial_radii(s.parameters, s.wear);
  const ProfileStats L = analyse_profile(r[0]), R = analyse_profile(r[1]);
  // exact DFT: round-off only (see above)
  EXPECT_NEAR(L.amplitude[1], 10e-6, 1e-15);
  EXPECT_NEAR(L.amplitude[2], 30e-6, 1e-15);
  EXPECT_NEAR(L.phase[1], 20 * pi / 180, 1e-9);
  EXPECT_NEAR(L.phase[2], -40 * pi / 180, 1e-9);
  EXPECT_NEAR(L.amplitude[3], 0.0, 1e-15);
  EXPECT_NEAR(R.amplitude[5], 3e-6, 1e-15);
  EXPECT_NEAR(R.mean, 0.460 - 0.2e-3, 1e-15);
  EXPECT_NEAR(L.mean, 0.460, 1e-15);
}

TEST(WearProfile, MeasuredCsvIsReadBackWithItsHarmonics) {
  // 97 unevenly spaced points (jitter up to 30 % of the spacing) of a known mix of
  // orders 1, 2, 3, 5, written in arbitrary order, in degrees and millimetres.
  const int m = 97;
  const double amp[4] = {0.012, 0.030, 0.008, 0.004};  // mm
  const int ord[4] = {1, 2, 3, 5};
  const double ph[4] = {0.5, -1.2, 2.0, 0.1};
  auto dev = [&](double a) {
    double d = 0;
    for (int i = 0; i < 4; ++i) d += amp[i] * std::cos(ord[i] * a - ph[i]);
    return d;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const auto dir = temp_dir("csv");
  const auto path = (dir / "measured.csv").string();
  {
    std::ofstream f(path);
    f << "# synthetic measurement\nangle_deg,deviation_mm\n";
    for (int i = m - 1; i >= 0; --i) {  // descending: the reader sorts
      const double a = (i + jitter(rng)) * 2 * pi / m;
      f.precision(17);
      f << a * 180 / pi + (i % 3 == 0 ? 360.0 : 0.0) << "," << dev(a) << "\n";  // some beyond 360 deg
    }
  }
  const MeasuredProfile p = input::read_measured_profile(path);
  ASSERT_EQ(p.angle.size(), static_cast<std::size_t>(m));
  const std::vector<double> d = resample_onto_segments(p, 60);
  std::vector<double> r(60);
  for (int k = 0; k < 60; ++k) r[k] = 0.4572 + d[k];
  const ProfileStats s = analyse_profile(r);
  // Cubic-spline interpolation error <= 5/384 h^4 max|f''''| with h <= 1.6 * 2pi/97 = 0.104:
  // for order 5 (n^4 A = 2.5 mm) that is 3.8e-6 mm, for the whole mix < 1e-5 mm = 1e-8 m.
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.amplitude[ord[i]], amp[i] * 1e-3, 1e-8) << "order " << ord[i];
    EXPECT_NEAR(std::remainder(s.phase[ord[i]] - ph[i], 2 * pi), 0.0, 1e-8 / (amp[i] * 1e-3)) << "order " << ord[i];
  }
  for (int o : {4, 6, 7, 8}) EXPECT_LT(s.amplitude[o], 1e-8) << "order " << o;

  // and through the scenario, relative to the scenario file's directory
  const Scenario sc = input::parse_scenario("[wear]\nprofile_R = \"measured.csv\"\n", (dir / "scen.toml").string());
  const auto radii = initial_radii(sc.parameters, sc.wear);
  EXPECT_NEAR(analyse_profile(radii[1]).amplitude[2], 30e-6, 1e-8);
  EXPECT_EQ(analyse_profile(radii[0]).oor_pp, 0.0);
  std::filesystem::remove_all(dir);
}

TEST(WearProfile, BadMeasuredCsvIsRefusedWithFileAndLine) {
  const auto dir = temp_dir("bad");
  const auto path = (dir / "bad.csv").string();
  std::ofstream(path) << "angle_deg,deviation_mm\n0,0.1\n90,abc\n";
  try {
    input::read_measured_profile(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "angle_deg,deviation_mm\n0,0.1\n360,0.2\n10,0\n";
  EXPECT_THROW(input::read_measured_profile(path), std::runtime_error);  // 0 and 360 deg coincide
  std::ofstream(path) << "deg,mm\n0,0.1\n";
  EXPECT_THROW(input::read_measured_profile(path), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(WearScenario, WearSectionKeysAndChecks) {
  const Scenario s = input::parse_scenario(
      "[wear]\ndistance = \"2500 km\"\nmax_depth_per_step = \"0.5 um\"\nn_rev = 3\nsettle_revolutions = 7\n"
      "resettle_revolutions = 1\noutput_interval = \"500 km\"\ngpe_angle = \"30 deg\"\n",
      "w.toml");
  EXPECT_DOUBLE_EQ(s.wear.distance, 2.5e6);
  EXPECT_DOUBLE_EQ(s.wear.max_depth, 0.5e-6);
  EXPECT_EQ(s.wear.n_rev, 3);
  EXPECT_EQ(s.wear.settle_revolutions, 7);
  EXPECT_EQ(s.wear.resettle_revolutions, 1);
  EXPECT_DOUBLE_EQ(s.wear.output_interval, 5e5);
  EXPECT_EQ(gpe_shift_segments(s.parameters.n_seg, s.wear.gpe_angle), 5);
  EXPECT_NO_THROW(validate_for_wear(s));
  EXPECT_THROW(input::parse_scenario("[wear]\nn_rev = 0\n", "w.toml"), ScenarioError);
  EXPECT_THROW(input::parse_scenario("[wear]\ndistanse = \"1 km\"\n", "w.toml"), ScenarioError);
  EXPECT_THROW(input::parse_scenario("[wear]\ndistance = \"1 kg\"\n", "w.toml"), ScenarioError);
  EXPECT_THROW(input::parse_scenario("[wear]\ndistance = \"1 km\"\noutput_interval = \"2 km\"\n", "w.toml"), ScenarioError);
  EXPECT_THROW(input::parse_scenario("[wear]\nharmonics_L = \"30: 1 um\"\n", "w.toml"), ScenarioError);  // 2*30 >= n_seg
  EXPECT_THROW(validate_for_wear(input::parse_scenario("[wear]\ngpe_angle = \"7 deg\"\n", "w.toml")), ScenarioError);
  EXPECT_THROW(validate_for_wear(input::parse_scenario("[parameters]\nn_seg = 12\n", "w.toml")), ScenarioError);
  // the wear constants live in [parameters] only; [wear] points there
  for (const char* text : {"[wear]\nk_w = 6e-9\n", "[wear]\nrho = \"7800 kg/m^3\"\n", "[wear]\nn_seg = 40\n"}) {
    try {
      input::parse_scenario(text, "w.toml");
      FAIL() << text;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("in [parameters]"), std::string::npos) << e.what();
    }
  }
  EXPECT_DOUBLE_EQ(input::parse_scenario("[parameters]\nk_w = \"6e-9 kg/J\"\n", "w.toml").parameters.k_w, 6e-9);
  try {
    input::parse_scenario("[wear]\nmax_depth_per_step = \"-1 um\"\n", "w.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("w.toml:2: wear.max_depth_per_step"), std::string::npos) << e.what();
  }
}

// OOR growing linearly in distance, OOR = a (d - d0): the distance to a threshold is
// d0 + threshold/a, whether interpolated within the run or extrapolated beyond it (exact for
// a straight line; 1e-12 relative is rounding). Flat or shrinking OOR reaches no threshold.
TEST(OorGrowth, LinearGrowthGivesTheAnalyticDistance) {
  const double a = 5.6e-10, d0 = 1000.0;  // [m/km], [km]
  std::vector<double> km, oor;
  for (int i = 1; i <= 10; ++i) {
    km.push_back(d0 + 10000.0 * i);
    oor.push_back(a * 10000.0 * i);
  }
  const wear::OorGrowth beyond = wear::oor_growth(km, oor, 1e-4);
  EXPECT_FALSE(beyond.reached);
  EXPECT_NEAR(beyond.mean_rate, a, 1e-12 * a);
  EXPECT_NEAR(beyond.last_rate, a, 1e-12 * a);
  EXPECT_NEAR(beyond.distance_km, d0 + 1e-4 / a, 1e-12 * (d0 + 1e-4 / a));
  const wear::OorGrowth within = wear::oor_growth(km, oor, 3e-5);
  EXPECT_TRUE(within.reached);
  EXPECT_NEAR(within.distance_km, d0 + 3e-5 / a, 1e-12 * (d0 + 3e-5 / a));
  const std::vector<double> flat(km.size(), 2e-5);
  EXPECT_TRUE(std::isnan(wear::oor_growth(km, flat, 1e-4).distance_km));
  EXPECT_TRUE(std::isnan(wear::oor_growth({1.0}, {1e-6}, 1e-4).distance_km));  // one step: no rate
}
