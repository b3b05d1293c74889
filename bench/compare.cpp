// bench_compare: one scenario, several integrators, each tuned to the same measured
// accuracy against a tight reference; prints a table and writes JSON for bench/compare
// (which adds SciPy's solve_ivp rows from the Python reference model).
//
//   bench_compare [--t-end S] [--target E] [--json FILE]
//   bench_compare --once RTOL [--t-end S]   one dopri5 run at RTOL (atol = 1e-4 RTOL) in
//       run_dopri5_once(), for instruction counts per step: bench/callgrind-step
//
// Scenario: default parameters (docs/model.md §2) with e_L = e_R = 0.2 mm, beta = 45 deg, v = 25 m/s,
// y(0) = 1 mm (the paper's Fig. 8 case; smooth, no flange contact, so every method,
// including those without event location, is on equal terms).
// Error: max over components of |x(t_end) - x_ref(t_end)| / max_t |x_ref|.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "floor_rk4.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/config/scenario.hpp"

using namespace wheelset;
namespace odeint = boost::numeric::odeint;

namespace {

struct Row {
  std::string method;
  std::string setting;
  long steps;
  double error;
  double wall_s;
};

Parameters case_parameters() {
  Parameters p;
  p.e_L = p.e_R = 0.2e-3;
  p.beta = M_PI / 4;
  return p;
}
constexpr double speed = 25.0;
State case_start() {
  State x = State::Zero();
  x[Y] = 1e-3;
  return x;
}

double seconds_per_run(const std::function<void()>& f) {
  // best of 5 batches, each at least 0.2 s long: robust to the other core's load
  using clk = std::chrono::steady_clock;
  int reps = 1;
  for (;;) {
    const auto t0 = clk::now();
    for (int i = 0; i < reps; ++i) f();
    const double dt = std::chrono::duration<double>(clk::now() - t0).count();
    if (dt > 0.2) break;
    reps *= 2;
  }
  double best = 1e300;
  for (int b = 0; b < 5; ++b) {
    const auto t0 = clk::now();
    for (int i = 0; i < reps; ++i) f();
    best = std::min(best, std::chrono::duration<double>(clk::now() - t0).count() / reps);
  }
  return best;
}

using Arr = std::array<double, 6>;

// One dopri5 run of the scenario with flange events, as the table's "wheelset dopri5" row;
// returns the accepted steps. Not inlined, so callgrind can count it alone
// (--toggle-collect=*run_dopri5_once*).
[[gnu::noinline]] long run_dopri5_once(const Model& model, State& x, double t_end, double tol) {
  integrate::DormandPrince54<State> dp;
  WheelsetSystem sys(model);
  integrate::AdaptiveOptions o;
  o.rtol = tol;
  o.atol = 1e-4 * tol;
  return integrate::integrate_adaptive(dp, sys, x, 0.0, t_end, o, [](const auto&) { return true; }).accepted;
}

// The table as JSON for bench/compare's report.
bool write_json(const std::string& path, double t_end, double target, const State& x0, const State& ref,
                const State& scale, const Parameters& p, const std::vector<Row>& rows) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "{\n  \"t_end\": %.17g,\n  \"target\": %.17g,\n  \"speed\": %.17g,\n", t_end, target, speed);
  std::fprintf(f, "  \"initial\": [%.17g,%.17g,%.17g,%.17g,%.17g,%.17g],\n", x0[0], x0[1], x0[2], x0[3], x0[4], x0[5]);
  std::fprintf(f, "  \"reference\": [%.17g,%.17g,%.17g,%.17g,%.17g,%.17g],\n", ref[0], ref[1], ref[2], ref[3], ref[4], ref[5]);
  std::fprintf(f, "  \"scale\": [%.17g,%.17g,%.17g,%.17g,%.17g,%.17g],\n", scale[0], scale[1], scale[2], scale[3], scale[4], scale[5]);
  std::fprintf(f, "  \"parameters\": {\"e_L\": %.17g, \"e_R\": %.17g, \"beta\": %.17g},\n", p.e_L, p.e_R, p.beta);
  std::fprintf(f, "  \"rows\": [\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    std::fprintf(f, "    {\"method\": \"%s\", \"setting\": \"%s\", \"steps\": %ld, \"error\": %.6g, \"wall_s\": %.6g}%s\n",
                 r.method.c_str(), r.setting.c_str(), r.steps, std::isfinite(r.error) ? r.error : -1.0,
                 std::isfinite(r.wall_s) ? r.wall_s : -1.0, i + 1 < rows.size() ? "," : "");
  }
  std::fprintf(f, "  ]\n}\n");
  std::fclose(f);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double t_end = 2.0, target = 1e-7;
  double once_rtol = 0.0;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--t-end") && i + 1 < argc) t_end = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--target") && i + 1 < argc) target = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--once") && i + 1 < argc) once_rtol = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_compare [--t-end S] [--target E] [--json FILE] | --once RTOL [--t-end S]\n");
      return 2;
    }
  }
  const Parameters p = case_parameters();
  const Model model = make_model(p, speed);
  const State x0 = case_start();
  if (once_rtol > 0.0) {
    State x = x0;
    const long steps = run_dopri5_once(model, x, t_end, once_rtol);
    std::printf("dopri5 rtol=%g: %ld accepted steps, y(t_end) = %.17g m\n", once_rtol, steps, x[Y]);
    return 0;
  }

  // Tight reference, and the scale of each component over the trajectory.
  State ref = x0, scale = x0.cwiseAbs();
  {
    integrate::DormandPrince54<State> dp;
    WheelsetSystem sys(model);
    integrate::AdaptiveOptions o;
    o.rtol = 1e-13;
    o.atol = 1e-18;
    integrate::integrate_adaptive(dp, sys, ref, 0.0, t_end, o, [&](const integrate::DormandPrince54<State>& s) {
      scale = scale.cwiseMax(s.state_end().cwiseAbs());
      return true;
    });
  }
  auto error_of = [&](const State& x) { return (x - ref).cwiseQuotient(scale).cwiseAbs().maxCoeff(); };

  std::vector<Row> rows;
  // Walk a method's settings from loose to tight until its error meets the target, then
  // time that setting. Fixed-step methods shrink h by 1.25, adaptive ones rtol by 1.25
  // (atol = 1e-4 rtol, in SI units of the state).
  auto tune = [&](const std::string& name, bool fixed, const std::function<State(double, long&)>& run) {
    const double first = fixed ? 2e-3 : 1e-3, last = fixed ? 1e-7 : 1e-14, shrink = 1.25;
    for (double setting = first; setting > last; setting /= shrink) {
      long steps = 0;
      const double e = error_of(run(setting, steps));
      if (e > target) continue;
      const double w = seconds_per_run([&] {
        long s2 = 0;
        volatile double sink = run(setting, s2)[Y];
        (void)sink;
      });
      char buf[64];
      std::snprintf(buf, sizeof buf, fixed ? "h=%.3g s" : "rtol=%.3g", setting);
      rows.push_back({name, buf, steps, e, w});
      return;
    }
    rows.push_back({name, "target not reached", 0, NAN, NAN});
  };
  auto tune_fixed = [&](const std::string& name, const std::function<State(double, long&)>& run) { tune(name, true, run); };
  auto tune_adaptive = [&](const std::string& name, const std::function<State(double, long&)>& run) {
    tune(name, false, run);
  };

  tune_fixed("wheelset rk4", [&](double h, long& steps) {
    integrate::RungeKutta4<State> st;
    WheelsetSystem sys(model);
    State x = x0;
    steps = integrate::integrate_fixed(st, sys, x, 0.0, t_end, h, [](double, const State&) { return true; }).accepted;
    return x;
  });
  tune_adaptive("wheelset dopri5", [&](double tol, long& steps) {
    State x = x0;
    steps = run_dopri5_once(model, x, t_end, tol);
    return x;
  });
  // Boost.Odeint driving the same right-hand side (std::array state, mapped to Eigen).
  auto boost_rhs = [&](const Arr& s, Arr& d, double t) {
    Eigen::Map<const State> xs(s.data());
    Eigen::Map<State> ds(d.data());
    State dd;
    rhs(model, xs, t, flange_branch(xs[Y], model.p.delta), dd);
    ds = dd;
  };
  tune_fixed("boost runge_kutta4", [&](double h, long& steps) {
    Arr s;
    for (int i = 0; i < 6; ++i) s[i] = x0[i];
    odeint::runge_kutta4<Arr> st;
    const long n = static_cast<long>(std::ceil(t_end / h - 1e-9));
    for (long i = 0; i < n; ++i) {
      const double t = i * h;
      st.do_step(boost_rhs, s, t, (i + 1 == n) ? t_end - t : h);
    }
    steps = n;
    return State(Eigen::Map<State>(s.data()));
  });
  tune_adaptive("boost runge_kutta_dopri5", [&](double tol, long& steps) {
    Arr s;
    for (int i = 0; i < 6; ++i) s[i] = x0[i];
    auto stepper = odeint::make_controlled(1e-4 * tol, tol, odeint::runge_kutta_dopri5<Arr>());
    steps = static_cast<long>(odeint::integrate_adaptive(stepper, boost_rhs, s, 0.0, t_end, 1e-4));
    return State(Eigen::Map<State>(s.data()));
  });
  tune_fixed("hand-inlined rk4 (floor)", [&](double h, long& steps) {
    State x;
    steps = bench::floor_rk4(p, speed, x0.data(), t_end, h, x.data());
    return x;
  });

  std::printf("scenario: v = %g m/s, e = 0.2 mm, beta = 45 deg, y0 = 1 mm, t_end = %g s, target error %.1e\n",
              speed, t_end, target);
  std::printf("%-28s %-20s %10s %12s %12s\n", "method", "setting", "steps", "error", "wall [s]");
  for (const Row& r : rows)
    std::printf("%-28s %-20s %10ld %12.3e %12.4e\n", r.method.c_str(), r.setting.c_str(), r.steps, r.error, r.wall_s);

  return json_path.empty() || write_json(json_path, t_end, target, x0, ref, scale, p, rows) ? 0 : 1;
}
