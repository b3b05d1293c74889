// `wheelset life SCENARIO --gpe A:B:n --beta A:B:n`: the distance to the first reprofiling
// limit over the GPE (e_L = e_R) and the phase beta at the scenario's speed: how many km a
// GPE tolerance costs (docs/model.md §19, docs/wear.md); on a bogie or a car every wheelset at
// the point's GPE and phase, the life the first wheel's to reach a limit (§29.15).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "commands.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "wheelset/config/vehicle_wear.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/life_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "wheelset/wear/life_map.hpp"

namespace wheelset::app {

namespace {

struct LifeCliOptions {
  std::string scenario;
  std::string out = "out/life";
  std::string gpe, beta;
  int threads = 0;  // 0: all cores
  bool quiet = false, no_progress = false, log_progress = false;
  bool plot = false;  // --plot (docs/figures.md)
  bool scalar = false;  // --scalar: no SIMD lanes (docs/performance.md)
  bool exact = false;   // --exact: the scenario's [wear] loop, not the life map's (docs/wear.md §8)
};

int life_command(const LifeCliOptions& o) {
  Scenario s;
  wear::LifeMapOptions lo;
  bool life_loop = false;
  try {
    s = input::load_scenario(o.scenario);
    validate_for_life(s);
    life_loop = use_life_wear_loop(s, o.exact);
    lo.gpes = input::parse_gpe_count_range(o.gpe, s.parameters.m_w, "--gpe");
    for (double g : lo.gpes)
      if (!(g >= 0.0)) throw std::invalid_argument("--gpe: every value must be >= 0");
    lo.betas = input::parse_count_range(o.beta, "angle", "--beta");
    if (o.threads < 0) throw std::invalid_argument("--threads: must be >= 0");
    lo.simd_lanes = !o.scalar;
    lo.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  // the map is the distance to the first limit: the limits are always on, no cycles
  if (s.wear.reprofile && !o.quiet)
    std::fprintf(stderr, "wheelset life: %s: ignoring [wear] reprofile (the map is the distance to the first limit)\n",
                 s.source.c_str());
  if (!s.wear.limits.enabled && !o.quiet)
    std::fprintf(stderr, "wheelset life: %s: ignoring [wear] limits = false (the map is the distance to the limits)\n",
                 s.source.c_str());
  install_interrupt_handler();
  lo.stop = &interrupt_flag();
  const auto dir = std::filesystem::path(o.out);
  try {
    ProgressBar bar("life", !o.no_progress && stderr_is_terminal());
    std::mutex mtx;
    std::vector<wear::LifePoint> points = wear::life_map(s, lo, [&](std::size_t done, std::size_t total) {
      std::lock_guard<std::mutex> lock(mtx);
      const std::string what = std::to_string(done) + "/" + std::to_string(total) + " points";
      bar.update(double(done) / double(total), what);
      if (o.log_progress) std::fprintf(stderr, "life: %s\n", what.c_str());
    });
    bar.finish();
    const std::size_t total = points.size();
    std::erase_if(points, [](const wear::LifePoint& q) { return !q.done; });
    const Vehicle vehicle = s.parameters.vehicle.vehicle;
    results::write_life_csv((dir / "life.csv").string(), points, vehicle != Vehicle::wheelset);
    const bool stopped = points.size() < total;
    results::write_life_summary_json((dir / "summary.json").string(),
                                {s.source, s.name, {stopped, "points", points.size(), total, ""}, s.speed, lo.gpes,
                                 lo.betas, s.wear.limits, s.wear.distance, points, vehicle, s.wear, life_loop});
    if (stopped) {
      std::fprintf(stderr, "wheelset: interrupted after %zu of %zu points; wrote the finished ones to %s\n",
                   points.size(), total, o.out.c_str());
      return exit_interrupted;
    }
    if (!o.quiet)
      std::printf("wheelset life: %zu points (%zu GPEs x %zu phases, v = %g m/s) on %d threads\n  wrote %s/life.csv\n",
                  points.size(), lo.gpes.size(), lo.betas.size(), s.speed, lo.threads, o.out.c_str());
    if (!o.quiet && life_loop)
      std::printf("  wear loop: the life map's, the Newton start with n_rev = 1 (docs/wear.md §8; --exact: "
                  "the scenario's)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: life: %s\n", e.what());
    return exit_computation_failed;
  }
  return exit_ok;
}

}  // namespace

void register_life(CLI::App& app) {
  auto o = std::make_shared<LifeCliOptions>();
  CLI::App* c = app.add_subcommand(
      "life",
      "Distance to the first reprofiling limit over the GPE (e_L = e_R) and the phase beta at the\n"
      "scenario's speed (docs/model.md §19, docs/wear.md): each point is a wear run of the scenario\n"
      "to its limit, its validity guard or [wear] distance. Writes DIR/life.csv. Results do not\n"
      "depend on --threads. On a bogie or a car every wheelset carries the point's GPE and phase and\n"
      "the life is the first wheel's to reach a limit (life.csv's limit_wheelset; docs/model.md §29.15).");
  c->add_option("scenario", o->scenario, "Scenario file (TOML) with its [wear] settings")->required()->check(CLI::ExistingFile);
  c->add_option("--gpe", o->gpe, "GPEs A:B:n (m, or with a unit: \"0 mm:0.5 mm:11\"; unbalances U = m_w e: \"0 g m:250 g m:11\")")->required();
  c->add_option("--beta", o->beta, "Phases A:B:n, with their unit: \"0 deg:180 deg:7\"")->required();
  c->add_option("--threads,-j", o->threads, "Worker threads (0: all cores)")->capture_default_str();
  c->add_option("--out,-o", o->out, "Output directory")->capture_default_str();
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  c->add_flag("--no-progress", o->no_progress, "Never show the progress bar");
  c->add_flag("--log-progress", o->log_progress, "One line per finished point on stderr");
  c->add_flag("--scalar", o->scalar,
              "Run the points one by one on the scalar path instead of their wear steps in SIMD lanes (the same life.csv)");
  c->add_flag("--exact", o->exact,
              "Run the scenario's [wear] loop as it is (resettle 10 + n_rev 5 by default) instead of the life map's "
              "Newton start with n_rev = 1 (docs/wear.md §8 gives the difference)");
  add_plot_flag(c, o->plot);  // --plot (docs/figures.md)
  run_command_with_figures(c, o->plot, o->quiet, [o] { return life_command(*o); },
                           [o] { return std::string(o->out); });
}

}  // namespace wheelset::app
