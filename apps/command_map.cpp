// `wheelset map SCENARIO --speeds A:B:n --gpe A:B:n [--beta DEG]`: stability map over speed and
// GPE (e_L = e_R = gpe), each point classified from rest and from a hunting state, with the
// safety flags; and the GPE limit per speed. MODEL.md section 10; docs/stability.md.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "commands.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "wheelset/analysis/stability_map.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/results/atomic_file.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"

namespace wheelset::app {

namespace {

struct MapCliOptions {
  std::string scenario;
  std::string out = "out/map";
  std::string speeds, gpe;
  std::string beta;           // empty: the scenario's beta
  int threads = 0;            // 0: all cores
  double settle = 3.0, window = 2.0;  // [s]
  double y0 = -1.0;
  bool quiet = false, no_progress = false;
  bool plot = false;  // --plot (issue: figures; docs/figures.md)
};

int map_command(const MapCliOptions& o) {
  Scenario s;
  MapOptions mo;
  try {
    s = load_scenario(o.scenario);
    mo.speeds = parse_count_range(o.speeds, "speed", "--speeds");
    require_positive(mo.speeds, "--speeds");
    mo.gpes = parse_count_range(o.gpe, "length", "--gpe");
    for (double g : mo.gpes)
      if (!(g >= 0.0)) throw std::invalid_argument("--gpe: every value must be >= 0");
    mo.beta = o.beta.empty() ? s.parameters.beta : parse_degrees(o.beta, "--beta");
    if (o.threads < 0) throw std::invalid_argument("--threads: must be >= 0");
    if (!(o.settle >= 0.0) || !(o.window > 0.0)) throw std::invalid_argument("--settle/--window: must be >= 0 / > 0");
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  mo.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  mo.attractor.flow.rtol = s.integrator.rtol;
  mo.attractor.flow.atol = s.integrator.atol;
  mo.attractor.flow.max_step = s.integrator.max_step;
  mo.attractor.settle = o.settle;
  mo.attractor.window = o.window;
  mo.attractor.derail_limit = s.derail_limit;
  mo.hunting_y0 = o.y0;
  const auto dir = std::filesystem::path(o.out);
  try {
    ProgressBar bar("map", !o.no_progress && stderr_is_terminal());
    std::mutex mtx;
    const auto map = stability_map(s.parameters, mo, [&](std::size_t done, std::size_t total) {
      std::lock_guard<std::mutex> lock(mtx);
      bar.update(double(done) / double(total), std::to_string(done) + "/" + std::to_string(total) + " points");
    });
    bar.finish();
    const auto limits = gpe_limits(map, mo);
    io::write_map_csv((dir / "map.csv").string(), map);
    io::write_gpe_limit_csv((dir / "gpe_limit.csv").string(), limits);
    io::write_map_summary_json((dir / "summary.json").string(),
                               {s.source, s.name, mo, sumy_limit(s.parameters), mo.threads, limits, std::nullopt});
    if (!o.quiet) {
      std::printf("wheelset map: %zu points (%zu speeds x %zu GPEs, beta = %g deg) on %d threads\n", map.size(),
                  mo.speeds.size(), mo.gpes.size(), mo.beta * 180.0 / 3.14159265358979323846, mo.threads);
      for (const GpeLimit& g : limits) {
        if (g.any)
          std::printf("  v = %8.3f m/s: GPE limit %.4g mm (next %s)\n", g.speed, g.gpe_limit * 1e3, g.limited_by.c_str());
        else
          std::printf("  v = %8.3f m/s: no admissible GPE (%s)\n", g.speed, g.limited_by.c_str());
      }
      std::printf("  wrote %s/{map.csv,gpe_limit.csv,summary.json}\n", o.out.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  return exit_ok;
}

}  // namespace

void register_map(CLI::App& app) {
  auto o = std::make_shared<MapCliOptions>();
  CLI::App* c = app.add_subcommand(
      "map",
      "Stability map over speed and GPE (e_L = e_R = GPE) at a phase angle beta (MODEL.md section 10,\n"
      "docs/stability.md). Each point is run from rest and from a hunting state and classified\n"
      "stable / forced_flange / bistable / hunting / derailed, with the flags Y/Q > 0.8,\n"
      "SumY > 10 kN + 2 N0/3 and wheel lift. Writes DIR/map.csv, DIR/gpe_limit.csv (per speed the\n"
      "largest admissible GPE) and DIR/summary.json. Results do not depend on --threads.");
  c->add_option("scenario", o->scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  c->add_option("--speeds", o->speeds, "Speeds A:B:n (m/s, or with a unit)")->required();
  c->add_option("--gpe", o->gpe, "GPEs A:B:n (m, or with a unit: \"0 mm:0.5 mm:11\")")->required();
  c->add_option("--beta", o->beta, "Phase angle between the GPEs [deg] (default: the scenario's)");
  c->add_option("--threads,-j", o->threads, "Worker threads (0: all cores)")->capture_default_str();
  c->add_option("--settle", o->settle, "Settling time per run [s]")->capture_default_str();
  c->add_option("--window", o->window, "Observation window per run [s]")->capture_default_str();
  c->add_option("--hunting-y0", o->y0, "Lateral offset of the hunting start state [m] (default: delta)");
  c->add_option("--out,-o", o->out, "Output directory")->capture_default_str();
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  c->add_flag("--no-progress", o->no_progress, "Never show the progress bar");
  add_plot_flag(c, o->plot);  // --plot (issue: figures; docs/figures.md)
  c->callback([o]() {
    int code = o->plot ? plot_preflight() : 0;  // no gnuplot: say so before computing
    if (code == 0) code = map_command(*o);
    if (code == 0 && o->plot) code = plot_after(o->out, o->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace wheelset::app
