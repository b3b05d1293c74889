// `wheelset bifurcation SCENARIO --speeds A:B:step --direction up|down|both`: brute-force
// bifurcation diagram (each speed continues from the previous speed's end state) plus, for
// e = 0, the continuation branch of the hunting cycle with its stable and unstable parts.
// docs/model.md §10; docs/stability.md lists the columns.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ignored_keys.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "vehicle_bifurcation_run.hpp"
#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/analysis/continuation.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/bifurcation_csv.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"

namespace wheelset::app {

namespace {

struct BifurcationOptions {
  std::string scenario;
  std::string out = "out/bifurcation";
  std::string speeds;
  std::string direction = "both";
  std::string settle = "5 s", window = "2 s";
  std::string y0;  // empty: delta
  bool no_branch = false;
  bool quiet = false, no_progress = false, log_progress = false;
  bool plot = false;  // --plot (docs/figures.md)
};

int bifurcation_command(const BifurcationOptions& o) {
  Scenario s;
  std::vector<double> speeds;
  double settle = 0.0, window = 0.0, y0 = -1.0;
  try {
    s = input::load_scenario(o.scenario);
    speeds = input::parse_step_range(o.speeds, "speed", "--speeds");
    input::require_positive(speeds, "--speeds");
    if (o.direction != "up" && o.direction != "down" && o.direction != "both")
      throw std::invalid_argument("--direction: must be up, down or both");
    parse_run_windows(o.settle, o.window, settle, window);
    if (!o.y0.empty()) y0 = parse_value(o.y0, "length", "--hunting-y0");
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset) {  // a bogie or a car: docs/model.md §29.13
    // the continuation state is the rigid model's (docs/model.md §29.16), as one wheelset's
    if (s.parameters.vertical.model == VerticalModel::Track)
      warn_ignored_keys(s, "bifurcation",
                        {{{"model.vertical", "vertical.*"},
                          "the speeds continue the rigid vertical model of docs/model.md §5 (§29.16)"}});
    VehicleBifurcationRequest r;
    r.speeds = speeds;
    r.direction = o.direction;
    r.attractor = attractor_options(s, settle, window);
    r.y0 = y0;
    r.ramp = !o.no_branch;
    install_interrupt_handler();
    try {
      return run_vehicle_bifurcation(s, r, o.out, o.quiet);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "wheelset: error: bifurcation: %s\n", e.what());
      return exit_computation_failed;
    }
  }
  const Parameters& p = s.parameters;
  const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
  AttractorOptions ao = attractor_options(s, settle, window);
  warn_keys_ignored_by_attractor_runs(s, "bifurcation", "each speed runs --settle + --window",
                                      "the sweeps start from rest and from --hunting-y0");
  install_interrupt_handler();
  ao.stop = &interrupt_flag();
  const auto dir = std::filesystem::path(o.out);
  try {
    std::vector<SweepPoint> all;
    const std::size_t total = speeds.size() * (o.direction == "both" ? 2 : 1);
    ProgressBar bar("bifurcation", !o.no_progress && stderr_is_terminal());
    std::size_t done = 0;
    auto prog = [&](std::size_t) {
      bar.update(double(++done) / double(total));
      if (o.log_progress) std::fprintf(stderr, "bifurcation: %zu/%zu speeds\n", done, total);
    };
    if (o.direction != "down") {
      auto up = speed_sweep(p, speeds, false, rest_state(), ao, prog, true);
      all.insert(all.end(), up.begin(), up.end());
    }
    if (o.direction != "up" && !interrupted()) {
      std::vector<double> rev(speeds.rbegin(), speeds.rend());
      auto down = speed_sweep(p, rev, true, hunting_state(p, y0), ao, prog);
      all.insert(all.end(), down.begin(), down.end());
    }
    bar.finish();
    bool stopped = interrupted();  // read at fixed points, so that files and summary agree
    results::SweepProgress progress{stopped, "speeds", all.size(), total, ""};
    ContinuationResult c;
    bool branch = false;  // continued (a file, even if the branch has no point)
    if (!forced && !o.no_branch && !stopped) {
      const LinearCriticalSpeed lin = linear_critical_speed(p, 1.0, std::max(1000.0, speeds.back()), 400, 1e-4);
      if (lin.found) {
        ContinuationOptions co;
        co.v_max = std::max(speeds.back(), lin.v_cr + 10.0);
        co.stop = &interrupt_flag();
        c = continue_hunting_cycle(p, lin, co);
        branch = true;
        if (interrupted()) {
          stopped = true;
          progress = {true, "speeds", all.size(), total, "continuation branch"};
        }
      }
    }
    results::write_bifurcation_csv((dir / "bifurcation.csv").string(), all, forced);
    results::write_sweep_sections_csv((dir / "poincare.csv").string(), all, forced);
    if (branch && !stopped) results::write_branch_csv((dir / "branch.csv").string(), c.branch);
    results::SweepSummary summary{s.source, s.name, progress, forced, settle, window, std::nullopt, std::nullopt, std::nullopt};
    if (branch) summary.branch = c;
    results::write_sweep_summary_json((dir / "summary.json").string(), summary);
    if (stopped) {
      std::fprintf(stderr, "wheelset: interrupted after %zu of %zu speeds; wrote the finished ones to %s\n",
                   all.size(), total, o.out.c_str());
      return exit_interrupted;
    }
    if (!o.quiet)
      std::printf("wheelset bifurcation: %zu runs; wrote %s/{bifurcation,poincare%s}.csv\n", all.size(),
                  o.out.c_str(), branch ? ",branch" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: bifurcation: %s\n", e.what());
    return exit_computation_failed;
  }
  return exit_ok;
}

}  // namespace

void register_bifurcation(CLI::App& app) {
  auto o = std::make_shared<BifurcationOptions>();
  CLI::App* c = app.add_subcommand(
      "bifurcation",
      "Bifurcation diagram over speed (docs/model.md §10, docs/stability.md): per speed the max |y|\n"
      "and the Poincare section points of the attractor reached from the previous speed's end state\n"
      "(up: from rest, re-seeded with the 1 um rest offset once the motion has decayed below it;\n"
      "down: from a hunting state). Writes DIR/bifurcation.csv, DIR/poincare.csv and,\n"
      "for e = 0, DIR/branch.csv (continuation of the hunting cycle, stable and unstable parts).\n"
      "On a bogie or a car ([model] vehicle): DIR/vehicle_bifurcation.csv (each body's amplitudes, the\n"
      "worst wheel) and DIR/summary.json with the linear v_cr and, without GPE, the nonlinear v_lim by\n"
      "the speed ramp (docs/model.md §29.13).");
  c->add_option("scenario", o->scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  c->add_option("--speeds", o->speeds, "Speeds A:B:step (m/s, or with a unit)")->required();
  c->add_option("--direction", o->direction, "up, down or both")->capture_default_str();
  c->add_option("--out,-o", o->out, "Output directory")->capture_default_str();
  c->add_option("--settle", o->settle, "Settling time per speed (s, or with a unit)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_option("--window", o->window, "Observation window per speed (s, or with a unit)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_option("--hunting-y0", o->y0, "Lateral offset of the hunting start state (m, or \"9 mm\"; default: delta)")
      ->type_name("QUANTITY");
  c->add_flag("--log-progress", o->log_progress, "Print a line per finished speed on stderr (for logs)");
  c->add_flag("--no-branch", o->no_branch, "Skip the continuation branch");
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  c->add_flag("--no-progress", o->no_progress, "Never show the progress bar");
  add_plot_flag(c, o->plot);  // --plot (docs/figures.md)
  run_command_with_figures(c, o->plot, o->quiet, [o] { return bifurcation_command(*o); },
                           [o] { return std::string(o->out); });
}

}  // namespace wheelset::app
