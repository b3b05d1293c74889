// Micro benchmarks of the hot path: one right-hand side, one step of each integrator,
// one evaluation of each single-patch contact law, and a macro run (10 s at 100 m/s).
#include <benchmark/benchmark.h>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/euler.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/contact/fastsim.hpp"
#include "wheelset/model/contact/polach.hpp"
#include "wheelset/model/contact/shen_hedrick_elkins.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/config/scenario.hpp"

#include <array>

using namespace wheelset;

namespace {
Model paper_model(double v = 25.0) {
  Parameters p;
  p.e_L = p.e_R = 0.2e-3;
  p.beta = 0.785;
  return make_model(p, v);
}
Model worn_model() {
  Parameters p;
  p.e_L = p.e_R = 0.2e-3;
  std::vector<double> r(60);
  for (int k = 0; k < 60; ++k) r[k] = 0.4572 + 1e-5 * std::cos(2 * 2 * M_PI * (k + 0.5) / 60);
  return make_model(p, 25.0, WheelProfile(r), WheelProfile(r));
}
State start() {
  State x = State::Zero();
  x[Y] = 1e-3;
  x[YDOT] = 1e-3;
  return x;
}
}  // namespace

// One right-hand side per iteration, time advancing.
static void time_rhs(benchmark::State& st, const Model& m) {
  WheelsetSystem sys(m);
  State x = start(), d;
  double t = 0;
  for (auto _ : st) {
    sys(x, d, t);
    t += 1e-5;
    benchmark::DoNotOptimize(d);
  }
}

template <Model (*make)()>
static void BM_rhs(benchmark::State& st) {
  time_rhs(st, make());
}
Model round_paper_model() { return paper_model(); }
BENCHMARK(BM_rhs<round_paper_model>)->Name("BM_rhs");
BENCHMARK(BM_rhs<worn_model>)->Name("BM_rhs_worn_profile");

// The right-hand side per contact model (docs/model.md §14, docs/contact.md): arg 0 the
// creep law (the order of creep_laws), arg 1 patch (0 fixed, 1 Hertz), arg 2 spin (0/1);
// FASTSIM on its default 40 x 40 grid.
static void BM_rhs_contact(benchmark::State& st) {
  Parameters p;
  p.e_L = p.e_R = 0.2e-3;
  p.beta = 0.785;
  p.contact.law = creep_laws[st.range(0)];
  p.contact.patch = st.range(1) != 0 ? PatchModel::hertz : PatchModel::fixed;
  p.contact.spin = st.range(2) != 0;
  time_rhs(st, make_model(p, 25.0));
  st.SetLabel(std::string(to_string(p.contact.law)) + (st.range(1) ? " hertz" : " fixed") + (st.range(2) ? " spin" : ""));
}
BENCHMARK(BM_rhs_contact)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}, {0, 1}});

template <class Stepper>
static void BM_fixed_step(benchmark::State& st) {
  const Model m = paper_model();
  WheelsetSystem sys(m);
  Stepper stepper;
  State x = start();
  double t = 0;
  for (auto _ : st) {
    stepper.do_step(sys, x, t, 1e-4);
    t += 1e-4;
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_fixed_step<integrate::Euler<State>>)->Name("BM_euler_step");
BENCHMARK(BM_fixed_step<integrate::RungeKutta4<State>>)->Name("BM_rk4_step");

static void BM_dopri_trial_step(benchmark::State& st) {
  const Model m = paper_model();
  WheelsetSystem sys(m);
  integrate::DormandPrince54<State> dp;
  State x = start(), x1, err;
  double t = 0;
  dp.init(sys, x, t);
  for (auto _ : st) {
    dp.try_step(sys, x, t, 2e-4, x1, err);
    dp.accept();
    x = x1;
    t += 2e-4;
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_dopri_trial_step);

// Macro: 10 s simulated at 100 m/s with the default adaptive integrator, no output.
static void BM_run_10s_at_100ms(benchmark::State& st) {
  Scenario s;
  s.speed = 100.0;
  s.duration = 10.0;
  s.initial[Y] = 5e-3;
  s.parameters.e_L = s.parameters.e_R = 0.2e-3;
  long steps = 0;
  for (auto _ : st) {
    const RunSummary r = simulate(s, {});
    steps = r.steps;
    benchmark::DoNotOptimize(r);
  }
  st.counters["steps"] = double(steps);
}
BENCHMARK(BM_run_10s_at_100ms)->Unit(benchmark::kMillisecond);

// One contact patch per call (docs/model.md §4, §13): the paper's patch and load, creepages
// cycling through 16 values from the linear range into saturation, with spin.
namespace {
struct PatchCase {
  Parameters p;
  Patch patch{p.a, p.b};
  geometry::KalkerCoefficients C = geometry::kalker_coefficients(p.a / p.b, 0.28);
  CreepConstants vermeulen_johnson = make_creep_constants(p.G, p.a, p.b, p.h1, p.h2, p.mu);
  std::array<PatchCreepage, 16> xi;
  PatchCase() {
    for (int k = 0; k < 16; ++k) xi[k] = {2e-4 * (k - 7.5), 1.5e-4 * (7.5 - k), 0.05 * (k - 8)};
  }
};
}  // namespace

template <class Law>
static void contact_law_loop(benchmark::State& st, Law law) {
  const PatchCase c;
  unsigned k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(law(c, c.xi[k++ & 15u]));
  }
}

static void BM_patch_vermeulen_johnson(benchmark::State& st) {
  contact_law_loop(st, [](const PatchCase& c, const PatchCreepage& xi) {
    return creep_force(c.vermeulen_johnson, xi.xi_x, xi.xi_y, c.p.N0);
  });
}
static void BM_patch_kalker_linear(benchmark::State& st) {
  contact_law_loop(st, [](const PatchCase& c, const PatchCreepage& xi) {
    return kalker_linear(c.patch, c.p.G, c.C, xi);
  });
}
static void BM_patch_shen_hedrick_elkins(benchmark::State& st) {
  contact_law_loop(st, [](const PatchCase& c, const PatchCreepage& xi) {
    return shen_hedrick_elkins(c.patch, c.p.G, c.C, xi, c.p.mu, c.p.N0);
  });
}
static void BM_patch_polach(benchmark::State& st) {
  contact_law_loop(st, [](const PatchCase& c, const PatchCreepage& xi) {
    return polach(c.patch, c.p.G, c.C, xi, c.p.N0, 25.0, polach_dry());
  });
}
static void BM_patch_fastsim(benchmark::State& st) {
  const FastsimGrid grid{int(st.range(0)), int(st.range(0))};
  contact_law_loop(st, [grid](const PatchCase& c, const PatchCreepage& xi) {
    return fastsim(c.patch, c.p.G, c.C, xi, c.p.mu, c.p.N0, grid);
  });
}
BENCHMARK(BM_patch_vermeulen_johnson);
BENCHMARK(BM_patch_kalker_linear);
BENCHMARK(BM_patch_shen_hedrick_elkins);
BENCHMARK(BM_patch_polach);
BENCHMARK(BM_patch_fastsim)->Arg(10)->Arg(20)->Arg(40);
