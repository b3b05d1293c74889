// Where the time of a stability map goes, run by run: every run of the map of
// examples/stability_gpe_map.toml's settings (20-240 m/s x 0-1 mm, beta = 45 deg, settle 3 s,
// window 2 s, early decisions as `wheelset map`) on the scalar path, with its integrator
// statistics. The cost of a run is its trial steps (accepted + rejected), on the scalar path
// and in the lanes alike, so the table splits the map's steps by how the runs ended:
//   derailed / blown up, decayed and decaying (early decisions of docs/model.md §20), decided hunting,
//   hunting over the whole window, and not hunting over the whole window (slow decay near v_cr
//   or a forced response that has not settled to the decayed rule's step)
// with the flange-contact share and a histogram of run lengths in rotation periods.
//   bench_map_profile [N_SPEEDS N_GPES THREADS [runs.csv]]   (default 32 32 2)
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/integrate/dispatch.hpp"

namespace {

using namespace wheelset;

enum class RunEnd { derailed, decayed, decaying, hunting_decided, hunting_whole, slow_whole, count };

const char* to_string(RunEnd e) {
  switch (e) {
    case RunEnd::derailed: return "derailed/blow-up";
    case RunEnd::decayed: return "decayed (early)";
    case RunEnd::decaying: return "decaying (early)";
    case RunEnd::hunting_decided: return "hunting (early)";
    case RunEnd::hunting_whole: return "hunting (whole window)";
    case RunEnd::slow_whole: return "not hunting (whole window)";
    case RunEnd::count: break;
  }
  return "";
}

struct RunRecord {
  double speed = 0.0, gpe = 0.0;  // [m/s], [m]
  bool from_rest = true;
  RunEnd end = RunEnd::slow_whole;
  long steps = 0, rejected = 0, events = 0;
  double t_end = 0.0, periods = 0.0;  // [s], [rotation periods]
  double flange_contact_fraction = 0.0;  // [-]
  bool wheel_lift = false;
  double spread_early = 0.0, spread_late = 0.0, max_y_early = 0.0, max_y_late = 0.0;  // [m]
};

RunRecord profile_run(const Parameters& p, double speed, bool from_rest, const AttractorOptions& o) {
  const Model m = make_model(p, speed);
  WheelsetSystem sys(m);
  AttractorObserver observer(m, o);
  const State x0 = from_rest ? rest_state() : hunting_state(p);
  State x = x0;
  const auto st = integrate::integrate_with(o.flow, sys, x, 0.0, observer.t_end(),
                                            [&](const auto& step) { return observer.on_step(step); });
  const AttractorResult r = observer.finish(x0, x, st);
  RunRecord rec;
  rec.speed = speed;
  rec.gpe = p.e_L;
  rec.from_rest = from_rest;
  rec.steps = st.accepted + st.rejected;
  rec.rejected = st.rejected;
  rec.events = st.events;
  rec.t_end = st.t;
  rec.periods = st.t / rotation_period(m);
  rec.flange_contact_fraction = r.envelope.flange_contact_fraction;
  rec.wheel_lift = r.envelope.wheel_lift;
  rec.spread_early = r.spread_early;
  rec.spread_late = r.spread_late;
  rec.max_y_early = r.max_abs_y_early;
  rec.max_y_late = r.max_abs_y_late;
  if (r.derailed || r.blow_up) rec.end = RunEnd::derailed;
  else if (r.early == EarlyClass::decayed) rec.end = RunEnd::decayed;
  else if (r.early == EarlyClass::decaying) rec.end = RunEnd::decaying;
  else if (r.early != EarlyClass::undecided) rec.end = RunEnd::hunting_decided;
  else rec.end = r.hunting ? RunEnd::hunting_whole : RunEnd::slow_whole;
  return rec;
}

}  // namespace

int main(int argc, char** argv) {
  const int ns = argc > 1 ? std::atoi(argv[1]) : 32, ng = argc > 2 ? std::atoi(argv[2]) : 32;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  AttractorOptions o;
  o.settle = 3.0;
  o.window = 2.0;
  o.early_decisions = true;
  std::vector<RunRecord> runs(std::size_t(2 * ns * ng));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < runs.size();) {
      const std::size_t point = k / 2;
      Parameters p;
      p.e_L = p.e_R = ng > 1 ? 1e-3 * double(point % std::size_t(ng)) / (ng - 1) : 0.0;
      p.beta = std::numbers::pi / 4;
      const double v = ns > 1 ? 20.0 + 220.0 * double(point / std::size_t(ng)) / (ns - 1) : 20.0;
      runs[k] = profile_run(p, v, k % 2 == 0, o);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();

  if (argc > 4) {
    std::FILE* f = std::fopen(argv[4], "w");
    std::fprintf(f, "speed,gpe,start,end,steps,rejected,events,t_end,periods,flange_fraction,lift,spread_early,spread_late,max_y_early,max_y_late\n");
    for (const RunRecord& r : runs)
      std::fprintf(f, "%.6g,%.6g,%s,%s,%ld,%ld,%ld,%.6g,%.6g,%.6g,%d,%.3g,%.3g,%.3g,%.3g\n", r.speed, r.gpe,
                   r.from_rest ? "rest" : "hunt", to_string(r.end), r.steps, r.rejected, r.events, r.t_end, r.periods,
                   r.flange_contact_fraction, int(r.wheel_lift), r.spread_early, r.spread_late, r.max_y_early, r.max_y_late);
    std::fclose(f);
  }
  long total = 0;
  for (const RunRecord& r : runs) total += r.steps;
  std::printf("grid %d x %d: %zu runs, %ld trial steps\n", ns, ng, runs.size(), total);
  std::printf("%-27s %6s %6s %7s %12s %7s %10s %9s\n", "how the run ended", "rest", "hunt", "flange", "steps",
              "share", "mean t [s]", "periods");
  constexpr std::array<double, 7> edges{0.5, 1.0, 2.0, 3.0, 4.0, 4.999, 1e9};  // t_end bins [s]
  for (int e = 0; e < int(RunEnd::count); ++e) {
    long n_rest = 0, n_hunt = 0, n_flange = 0, steps = 0;
    double t = 0.0, periods = 0.0;
    std::array<long, edges.size()> hist{};
    for (const RunRecord& r : runs) {
      if (int(r.end) != e) continue;
      (r.from_rest ? n_rest : n_hunt) += 1;
      n_flange += r.flange_contact_fraction > 0.0;
      steps += r.steps;
      t += r.t_end;
      periods += r.periods;
      ++hist[std::size_t(std::lower_bound(edges.begin(), edges.end(), r.t_end) - edges.begin())];
    }
    const long n = n_rest + n_hunt;
    if (n == 0) continue;
    std::printf("%-27s %6ld %6ld %7ld %12ld %6.1f%% %10.2f %9.1f   t_end <=0.5,1,2,3,4,<5,5 s:", to_string(RunEnd(e)),
                n_rest, n_hunt, n_flange, steps, 100.0 * double(steps) / double(total), t / double(n),
                periods / double(n));
    for (long h : hist) std::printf(" %ld", h);
    std::printf("\n");
  }
  return 0;
}
