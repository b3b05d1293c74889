// Wear-growth analysis (wear/growth_analysis.hpp, docs/model.md §15): synthetic series of
// known growth are recovered exactly (to round-off of the least squares), the runaway onset
// of an exponential series is where the definition puts it, growth.csv reads back, and the
// egg case's OOR runs away after its steady growth to 400,000 km (the measurement).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>
#include <unistd.h>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/study/wear_run.hpp"

using namespace wheelset;
using namespace wheelset::wear;

namespace {

struct Series {
  std::vector<double> d, y;
};

template <class F>
Series sample(F f, double d0, double d1, double step) {
  Series s;
  for (double d = d0; d <= d1 * (1 + 1e-12); d += step) {
    s.d.push_back(d);
    s.y.push_back(f(d));
  }
  return s;
}

// least squares of exact data: QR on a Vandermonde matrix scaled to [0, 1], condition
// ~1e2..1e3, so coefficients come back to ~1e-13 relative; 1e-9 leaves a margin
constexpr double rel = 1e-9;

}  // namespace

TEST(WearGrowth, LinearSeriesIsRecovered) {
  const double a = 1e-6, b = 2e-9;  // [m], [m/km]
  const Series s = sample([&](double d) { return a + b * d; }, 1000, 20000, 1000);
  const GrowthFit f = fit_growth(s.d, s.y, 0.0);
  EXPECT_EQ(f.model, GrowthModel::Linear);
  EXPECT_NEAR(f.coefficients[0], a, rel * a);
  EXPECT_NEAR(f.coefficients[1], b, rel * b);
  EXPECT_NEAR(f.growth_rate, b, rel * b);
  const double last = a + b * 20000;
  EXPECT_NEAR(f.doubling_distance_km, last / b, rel * last / b);
  EXPECT_TRUE(std::isnan(f.runaway_onset_km));
}

TEST(WearGrowth, QuadraticSeriesIsRecovered) {
  const double a = 1e-6, b = 1e-10, c = 3e-13;
  const Series s = sample([&](double d) { return a + d * (b + d * c); }, 1000, 30000, 1000);
  const GrowthFit f = fit_growth(s.d, s.y, 0.0);
  EXPECT_EQ(f.model, GrowthModel::Quadratic);
  EXPECT_NEAR(f.coefficients[2], c, rel * c);
  EXPECT_NEAR(f.growth_rate, b + 2 * c * 30000, rel * (b + 2 * c * 30000));
  // the fit doubles its last value after the doubling distance
  const double e = 30000, D = f.doubling_distance_km;
  const double at_end = a + e * (b + e * c), later = a + (e + D) * (b + (e + D) * c);
  EXPECT_NEAR(later, 2 * at_end, rel * at_end);
}

TEST(WearGrowth, ExponentialSeriesIsRecoveredAndItsOnsetIsWhereDefined) {
  // k = 1e-4 /km in every interval, above runaway_rate (1.39e-5 /km); k * mid > 4 first in
  // the interval (40000, 41000) km (mid 40500): the onset is 41000 km
  const double a = 1e-7, b = 1e-4;
  const Series s = sample([&](double d) { return a * std::exp(b * d); }, 1000, 60000, 1000);
  const GrowthFit f = fit_growth(s.d, s.y, 0.0);
  EXPECT_EQ(f.model, GrowthModel::Exponential);
  EXPECT_NEAR(f.coefficients[1], b, rel * b);
  EXPECT_NEAR(f.exponential_rate, b, rel * b);
  EXPECT_NEAR(f.doubling_distance_km, std::numbers::ln2 / b, rel * std::numbers::ln2 / b);
  EXPECT_EQ(f.runaway_onset_km, s.d[40]);
  EXPECT_DOUBLE_EQ(s.d[40], 41000.0);
  // below the noise floor there is no runaway
  EXPECT_TRUE(std::isnan(fit_growth(s.d, s.y, 1.0).runaway_onset_km));
  // too few points: no fit
  EXPECT_TRUE(std::isnan(fit_growth({1, 2}, {1, 2}, 0.0).growth_rate));
}

TEST(WearGrowth, GrowthCsvReadsBack) {
  const Series s = sample([](double d) { return 1e-7 * std::exp(1e-4 * d); }, 1000, 60000, 1000);
  std::vector<results::GrowthRow> rows = {{0, 0, fit_growth(s.d, s.y, 0.0)}, {1, 3, fit_growth({1, 2}, {1, 2}, 0.0)}};
  const auto path = (std::filesystem::temp_directory_path() / ("wheelset_growth_test_" + std::to_string(::getpid()) + ".csv")).string();
  results::write_growth_csv(path, rows);
  const std::vector<results::GrowthRow> back = results::read_growth_csv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].fit.model, GrowthModel::Exponential);
  EXPECT_EQ(back[0].fit.coefficients[1], rows[0].fit.coefficients[1]);  // shortest round trip: exact
  EXPECT_EQ(back[0].fit.runaway_onset_km, rows[0].fit.runaway_onset_km);
  EXPECT_EQ(back[1].wheel, 1);
  EXPECT_EQ(back[1].order, 3);
  EXPECT_TRUE(std::isnan(back[1].fit.growth_rate));
  std::filesystem::remove(path);
}

TEST(WearGrowth, EggCaseOorRunsAwayAfterItsSteadyGrowth) {
  // The paper's egg case to 1,000,000 km without limits, at a coarse 4 um step so that it
  // runs in seconds. Measured on main (the issue): OOR grows steadily to 0.23 mm at
  // 400,000 km, then runs away (0.31 mm at 440,000 km, 0.8 mm at 461,000 km). So the
  // onset of the OOR lies after 400,000 km and before the validity guard ends the run.
  const Scenario s = input::parse_scenario(
      "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n[run]\nspeed = \"25 m/s\"\n"
      "[integrator]\nrtol = 1e-9\natol = 1e-13\n[wear]\ndistance = \"1000000 km\"\noutput_interval = \"100000 km\"\n"
      "max_depth_per_step = \"4 um\"\nlimits = false\n",
      "egg.toml");
  const auto dir = std::filesystem::temp_directory_path() / ("wheelset_growth_egg_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  study::WearRunOptions o;
  o.out_dir = dir.string();
  const study::WearRunReport r = study::run_wear(s, o);
  EXPECT_EQ(r.state.end, WearEnd::GuardOor);
  const std::vector<results::GrowthRow> g = results::read_growth_csv((dir / "growth.csv").string());
  ASSERT_EQ(g.size(), 18u);
  for (const results::GrowthRow& row : g) {
    if (row.order != 0) continue;
    std::printf("wheel %d: OOR %s fit, runaway onset %.0f km, end %.0f km\n", row.wheel, to_string(row.fit.model),
                row.fit.runaway_onset_km, r.distance / 1e3);
    EXPECT_GT(row.fit.runaway_onset_km, 400000.0);
    EXPECT_LT(row.fit.runaway_onset_km, r.distance / 1e3);
  }
  std::filesystem::remove_all(dir);
}
