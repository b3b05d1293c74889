// The results layer's writers of a scenario as TOML (read back by the scenario reader) and
// of a wear run's summary.json: round trips, every value identical bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "results_test_support.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/scenario_toml.hpp"
#include "wheelset/results/wear_summary_json.hpp"
#include "wheelset/wear/profile_analysis.hpp"

using namespace wheelset;
using namespace wheelset::io;
using namespace wheelset::results_test;

namespace {

void expect_same_run(const Scenario& a, const Scenario& b) {
  for (const ParameterInfo& info : parameter_table())
    EXPECT_TRUE(same(get_parameter(a.parameters, info.name), get_parameter(b.parameters, info.name))) << info.name;
  for (auto fld : {&RunSpec::speed, &RunSpec::duration, &RunSpec::derail_limit, &RunSpec::output_interval})
    EXPECT_TRUE(same(a.*fld, b.*fld));
  expect_same_state(a.initial, b.initial);
  EXPECT_EQ(a.integrator.method, b.integrator.method);
  for (auto fld : {&IntegratorSettings::dt, &IntegratorSettings::rtol, &IntegratorSettings::atol,
                   &IntegratorSettings::max_step})
    EXPECT_TRUE(same(a.integrator.*fld, b.integrator.*fld));
  EXPECT_EQ(a.integrator.adaptive, b.integrator.adaptive);
  EXPECT_EQ(a.integrator.locate_events, b.integrator.locate_events);
}

// A scenario whose numbers need all 17 digits, with text that TOML must escape.
Scenario awkward_scenario() {
  Scenario s;
  s.source = "built in code";
  s.name = "quote \" backslash \\ tab\t";
  s.description = "line\nbreak, e = 0.123456789012345 mm";
  s.parameters.e_L = 0.123456789012345e-3, s.parameters.e_R = 1e-3 / 3.0, s.parameters.beta = 1.0 / 3.0;
  s.parameters.n_seg = 61;
  s.speed = 100.0 / 3.0, s.duration = 0.7, s.output_interval = 1e-3 / 3.0;
  s.initial[X] = -0.0, s.initial[Y] = 1e-3 / 3.0, s.initial[PSI] = -2.5e-7, s.initial[PSIDOT] = 0.1;
  s.integrator.rtol = 1e-8 / 3.0, s.integrator.atol = 1.2345e-15, s.integrator.max_step = 1e-3 / 3.0;
  s.integrator.locate_events = false;
  s.wear.distance = 1e6 / 3.0, s.wear.max_depth = 1e-6 / 3.0, s.wear.n_rev = 7;
  s.wear.settle_revolutions = 3, s.wear.resettle_revolutions = 2, s.wear.output_interval = 1e6 / 21.0;
  s.wear.gpe_angle = 3 * 2.0 * std::numbers::pi / 61, s.wear.radius_offset[0] = -1e-5 / 3.0;
  s.wear.harmonics[1] = {{2, 2e-5 / 3.0, 1.0 / 3.0}, {3, 1e-6, -0.0}};
  return s;
}

}  // namespace

TEST(ResultRoundTrip, ScenarioToml) {
  const Scenario s = awkward_scenario();
  const std::string text = results::scenario_toml(s);
  EXPECT_EQ(text.find("dt ="), std::string::npos) << "adaptive dopri5 without dt chooses its first step";
  const Scenario q = input::parse_scenario(text, s.source);
  EXPECT_EQ(q.source, s.source);
  EXPECT_EQ(q.name, s.name);
  EXPECT_EQ(q.description, s.description);
  expect_same_run(q, s);
  EXPECT_FALSE(q.integrator.dt_given);
  for (auto fld : {&WearSettings::distance, &WearSettings::max_depth, &WearSettings::output_interval,
                   &WearSettings::gpe_angle})
    EXPECT_TRUE(same(q.wear.*fld, s.wear.*fld));
  for (auto fld : {&WearSettings::n_rev, &WearSettings::settle_revolutions, &WearSettings::resettle_revolutions})
    EXPECT_EQ(q.wear.*fld, s.wear.*fld);
  for (int j = 0; j < 2; ++j) {
    EXPECT_TRUE(same(q.wear.radius_offset[j], s.wear.radius_offset[j]));
    ASSERT_EQ(q.wear.harmonics[j].size(), s.wear.harmonics[j].size());
    for (std::size_t k = 0; k < s.wear.harmonics[j].size(); ++k) {
      EXPECT_EQ(q.wear.harmonics[j][k].order, s.wear.harmonics[j][k].order);
      EXPECT_TRUE(same(q.wear.harmonics[j][k].amplitude, s.wear.harmonics[j][k].amplitude));
      EXPECT_TRUE(same(q.wear.harmonics[j][k].phase, s.wear.harmonics[j][k].phase));
    }
  }
  EXPECT_EQ(results::scenario_toml(q), text);
  // a fixed-step method keeps its step
  Scenario f = s;
  f.integrator.method = Method::RK4, f.integrator.dt = 1e-3 / 3.0, f.output_interval = f.integrator.dt;
  const Scenario g = input::parse_scenario(results::scenario_toml(f), f.source);
  expect_same_run(g, f);
}

TEST(ResultRoundTrip, WearSummaryJson) {
  Scenario s = awkward_scenario();
  wear::WearState st;
  const int n = 20;
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < n; ++k) {
      st.initial_radius[static_cast<std::size_t>(j)].push_back(0.4572 + 1e-6 * k);
      st.radius[static_cast<std::size_t>(j)].push_back(0.4572 + 1e-6 * k - 1e-7 * (k % 3) * (j + 1));
    }
  st.step = 12, st.distance = 1234.5, st.revolutions = 1.0 / 3.0, st.worn_mass[0] = denormal, st.work[1] = 1e308;
  st.status = wear::SimulationStatus::Derailed;
  st.stats.steps = 99, st.stats.rejected_steps = 3, st.stats.flange_events = 2, st.stats.rhs_evaluations = 700;
  st.stats.revolutions = 41, st.stats.max_abs_y = 0.1, st.stats.wheel_lift = true;
  for (const bool interrupted : {false, true}) {
    const std::string path = file("wear_summary.json");
    if (interrupted) results::write_wear_summary_json(path, s, st, std::string("out/wear"));
    else results::write_wear_summary_json(path, s, st);
    const results::WearSummaryFile f = results::read_wear_summary_json(path);
    EXPECT_EQ(f.status, interrupted ? "interrupted" : "derailed");
    EXPECT_EQ(f.wear_steps_done, interrupted ? 12 : -1);
    EXPECT_EQ(f.scenario.name, s.name);
    EXPECT_EQ(f.scenario.description, s.description);
    Scenario written = s;
    written.duration = f.scenario.duration, written.output_interval = f.scenario.output_interval;  // not in the file
    expect_same_run(f.scenario, written);
    EXPECT_TRUE(same(f.scenario.wear.distance, s.wear.distance));
    EXPECT_TRUE(same(f.scenario.wear.output_interval, s.wear.output_interval));
    EXPECT_TRUE(same(f.scenario.wear.gpe_angle, s.wear.gpe_angle));
    EXPECT_TRUE(same(f.scenario.wear.radius_offset[0], s.wear.radius_offset[0]));
    EXPECT_EQ(f.scenario.wear.n_rev, s.wear.n_rev);
    EXPECT_TRUE(same(f.distance_km, 1.2345));
    EXPECT_TRUE(same(f.revolutions, st.revolutions));
    EXPECT_EQ(f.wear_steps, 12);
    EXPECT_TRUE(same(f.final_profile[0].worn_mass, denormal));
    EXPECT_TRUE(same(f.final_profile[1].frictional_work, 1e308));
    double depth = 0.0;
    for (int k = 0; k < n; ++k) depth = std::max(depth, st.initial_radius[1][std::size_t(k)] - st.radius[1][std::size_t(k)]);
    EXPECT_TRUE(same(f.final_profile[1].max_wear_depth, depth));
    const wear::ProfileStats a = wear::analyse_profile(st.radius[1]);
    EXPECT_TRUE(same(f.final_profile[1].mean_radius, a.mean));
    ASSERT_EQ(f.final_profile[1].harmonic_amplitude.size(), std::size_t(wear::harmonic_orders));
    EXPECT_TRUE(same(f.final_profile[1].harmonic_amplitude[1], a.amplitude[2]));
    EXPECT_TRUE(same(f.initial_profile[0].oor_pp, wear::analyse_profile(st.initial_radius[0]).oor_pp));
    EXPECT_EQ(f.statistics.steps, 99);
    EXPECT_EQ(f.statistics.rhs_evaluations, 700);
    EXPECT_EQ(f.statistics.revolutions, 41);
    EXPECT_TRUE(same(f.statistics.max_abs_y, 0.1));
    EXPECT_TRUE(f.statistics.wheel_lift);
  }
}

TEST(ResultRoundTrip, TrackVerticalModelInScenarioTomlAndSummary) {
  // the track model's keys (docs/model.md §17) survive scenario.toml and summary.json's
  // parameters bit for bit; the rigid model writes neither
  Scenario s;
  s.source = "track.toml";
  s.parameters.vertical.model = VerticalModel::Track;
  s.parameters.vertical.k_p = 1.0 / 3.0 * 1e8;
  s.parameters.vertical.c_f = 0.1 + 0.2;
  s.parameters.vertical.I_x = 700.5;
  const Scenario q = input::parse_scenario(results::scenario_toml(s), s.source);
  EXPECT_EQ(q.parameters.vertical.model, VerticalModel::Track);
  const Parameters back = results::parameters_from_json(nlohmann::json::parse(results::parameters_json(s.parameters).dump()));
  EXPECT_EQ(back.vertical.model, VerticalModel::Track);
  for (const VerticalKeyInfo& k : vertical_key_table()) {
    EXPECT_TRUE(same(q.parameters.vertical.*k.field, s.parameters.vertical.*k.field)) << k.name;
    EXPECT_TRUE(same(back.vertical.*k.field, s.parameters.vertical.*k.field)) << k.name;
  }
  const Scenario rigid;
  EXPECT_EQ(results::scenario_toml(rigid).find("[vertical]"), std::string::npos);
  EXPECT_FALSE(results::parameters_json(rigid.parameters).contains("vertical"));
}
