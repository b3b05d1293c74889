// Wear-loop benchmark (wear issue, "Performance"): the paper's case (v = 25 m/s,
// e_L = e_R = 0.4 mm, beta = 180 deg, examples/wear_paper_v25_e04_beta180.toml settings)
// worn over a given distance through the library, without file output. Reports the
// wall time per 1,000 km. Peak memory of the full command is measured by bench/wear_bench.
#include <benchmark/benchmark.h>

#include <numbers>
#include <string>
#include <vector>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/wear/life_map.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace {

wheelset::Scenario paper_case(double km, const std::string& extra_wear = "") {
  const std::string text = std::string(
                               "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n"
                               "[run]\nspeed = \"25 m/s\"\n[integrator]\nmethod = \"dopri5\"\nrtol = 1e-9\n"
                               "atol = 1e-13\n[wear]\nmax_depth_per_step = \"1 um\"\nn_rev = 5\n"
                               "settle_revolutions = 60\nresettle_revolutions = 10\ndistance = \"") +
                           std::to_string(km) + " km\"\noutput_interval = \"" + std::to_string(km) + " km\"\n" + extra_wear;
  return wheelset::input::parse_scenario(text, "bench");
}

void BM_WearPaperCase(benchmark::State& state) {
  const double km = static_cast<double>(state.range(0));
  const wheelset::Scenario s = paper_case(km);
  long steps = 0;
  for (auto _ : state) {
    wheelset::wear::WearState st = wheelset::wear::initial_wear_state(s);
    while (!wheelset::wear::wear_finished(s, st)) wheelset::wear::wear_step(s, st);
    steps = st.step;
    benchmark::DoNotOptimize(st.radius[0].data());
  }
  state.counters["wear_steps"] = static_cast<double>(steps);
  state.counters["s_per_1000km"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * km / 1000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WearPaperCase)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Runs s until it ends; reports the wear steps, the distance where it ended and why.
void run_to_its_end(benchmark::State& state, const wheelset::Scenario& s) {
  wheelset::wear::WearState st;
  for (auto _ : state) {
    st = wheelset::wear::initial_wear_state(s);
    while (!wheelset::wear::wear_finished(s, st)) wheelset::wear::wear_step(s, st);
    benchmark::DoNotOptimize(st.radius[0].data());
  }
  state.counters["wear_steps"] = static_cast<double>(st.step);
  state.counters["end_km"] = st.distance / 1000.0;
  state.SetLabel(wheelset::wear::to_string(st.end));
}

// The egg case asked for 1,000,000 km (docs/model.md §15): it runs away near 440,000 km and
// must end in bounded time, at the reprofiling limit (arg 1) or, with limits = false,
// at the validity guard (arg 0). Reports the distance where it ended and why.
void BM_WearEggMillionKm(benchmark::State& state) {
  const bool limits = state.range(0) != 0;
  run_to_its_end(state, paper_case(1e6, limits ? "" : "limits = false\n"));
}
BENCHMARK(BM_WearEggMillionKm)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond);

// The speed target of docs/model.md §15: 1,000,000 km of the Fig. 8 case (e = 0.2 mm,
// beta = 45 deg, examples/wear_paper_v25_e02_beta45.toml settings) with limits = false,
// so that only the validity guard can stop it early. Reports where and why it ended.
// The argument is the revolutions simulated per wear step (docs/wear.md §8, the lever):
// 15 = the defaults (resettle 10 + n_rev 5), 5 = resettle 4 + n_rev 1, 3 = resettle 2 + n_rev 1,
// 2 = the Newton start (newton_resettle, docs/model.md §23: a probe revolution) + n_rev 1.
void BM_WearFig8MillionKm(benchmark::State& state) {
  const long revolutions = state.range(0);
  const std::string per_step = revolutions == 15  ? std::string()
                               : revolutions == 2 ? std::string("n_rev = 1\nnewton_resettle = true\n")
                                                  : "n_rev = 1\nresettle_revolutions = " + std::to_string(revolutions - 1) + "\n";
  const std::string text =
      "[parameters]\ne_L = \"0.2 mm\"\ne_R = \"0.2 mm\"\nbeta = \"45 deg\"\n[run]\nspeed = \"25 m/s\"\n"
      "[integrator]\nmethod = \"dopri5\"\nrtol = 1e-9\natol = 1e-13\n[wear]\ndistance = \"1000000 km\"\n"
      "output_interval = \"1000000 km\"\nlimits = false\n" + per_step;
  run_to_its_end(state, wheelset::input::parse_scenario(text, "bench"));
}
BENCHMARK(BM_WearFig8MillionKm)->Arg(15)->Arg(5)->Arg(3)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// `wheelset life` on a 20 x 12 grid (GPE 0.1..0.5 mm, beta 0..180 deg) on 2 threads of the
// point pool; the target is under a minute on 2 cores. Arg 0: the scenario of
// examples/life_egg_small.toml (10 um OOR limit, at most 200,000 km). Arg 1: the default
// limits (docs/model.md §15) up to 1,000,000 km. Arg 2: the same with the Newton start and
// n_rev = 1 (docs/model.md §23).
void BM_LifeGrid20x12(benchmark::State& state) {
  const long variant = state.range(0);
  const std::string wear = variant == 0   ? "distance = \"200000 km\"\nlimit_oor = \"10 um\"\n"
                           : variant == 1 ? "distance = \"1000000 km\"\n"
                                          : "distance = \"1000000 km\"\nn_rev = 1\nnewton_resettle = true\n";
  const wheelset::Scenario s = wheelset::input::parse_scenario(
      "[run]\nspeed = \"25 m/s\"\n[integrator]\nmethod = \"dopri5\"\nrtol = 1e-9\natol = 1e-13\n"
      "[wear]\nmax_depth_per_step = \"1 um\"\n" + wear,
      "bench");
  wheelset::wear::LifeMapOptions o;
  for (int i = 0; i < 20; ++i) o.gpes.push_back(0.1e-3 + 0.4e-3 * i / 19.0);
  for (int i = 0; i < 12; ++i) o.betas.push_back(std::numbers::pi * i / 11.0);
  o.threads = 2;
  std::size_t reached = 0;
  for (auto _ : state) {
    const std::vector<wheelset::wear::LifePoint> points = wheelset::wear::life_map(s, o);
    reached = 0;
    for (const auto& q : points) reached += wheelset::wear::is_reprofiling_limit(q.end) ? 1 : 0;
  }
  state.counters["points_reaching_a_limit"] = static_cast<double>(reached);
}
BENCHMARK(BM_LifeGrid20x12)->Arg(0)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
