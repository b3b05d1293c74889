// The track vertical model against the rigid one (docs/model.md §17.7): one right-hand
// side, and a 2 s run at 100 m/s with a GPE (default adaptive integrator, no output),
// with the accepted steps and right-hand-side evaluations as counters. The track model's
// stiffest mode (the rails on their pads, ~1 kHz) sets its explicit step size.
#include <benchmark/benchmark.h>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/config/scenario.hpp"
#include "wheelset/model/track/system.hpp"

using namespace wheelset;

namespace {

Scenario gpe_run(VerticalModel vertical) {
  Scenario s;
  s.speed = 100.0;
  s.duration = 2.0;
  s.initial[Y] = 5e-3;
  s.parameters.e_L = s.parameters.e_R = 0.2e-3;
  s.parameters.beta = 0.785;
  s.parameters.vertical.model = vertical;
  return s;
}

void run(benchmark::State& st, VerticalModel vertical) {
  const Scenario s = gpe_run(vertical);
  RunSummary r;
  for (auto _ : st) {
    r = simulate(s, {});
    benchmark::DoNotOptimize(r);
  }
  st.counters["steps"] = double(r.steps);
  st.counters["rhs_evaluations"] = double(r.rhs_evaluations);
}

}  // namespace

static void BM_run_2s_at_100ms_rigid(benchmark::State& st) { run(st, VerticalModel::Rigid); }
static void BM_run_2s_at_100ms_track(benchmark::State& st) { run(st, VerticalModel::Track); }
BENCHMARK(BM_run_2s_at_100ms_rigid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_run_2s_at_100ms_track)->Unit(benchmark::kMillisecond);

static void BM_rhs_track(benchmark::State& st) {
  Parameters p = gpe_run(VerticalModel::Track).parameters;
  const Model m = make_model(p, 100.0);
  TrackWheelsetSystem sys(m);
  TrackState x = TrackState::Zero(), d;
  x[Y] = 1e-3;
  x[YDOT] = 1e-3;
  double t = 0;
  for (auto _ : st) {
    sys(x, d, t);
    t += 1e-5;
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_rhs_track);
