// `wheelset bifurcation SCENARIO --speeds A:B:step --direction up|down|both`: brute-force
// bifurcation diagram (each speed continues from the previous speed's end state) plus, for
// e = 0, the continuation branch of the hunting cycle with its stable and unstable parts.
// MODEL.md section 10; docs/stability.md lists the columns.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ignored_keys.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/analysis/continuation.hpp"
#include "wheelset/results/atomic_file.hpp"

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
  bool plot = false;  // --plot (issue: figures; docs/figures.md)
};

int bifurcation_command(const BifurcationOptions& o) {
  Scenario s;
  std::vector<double> speeds;
  double settle = 0.0, window = 0.0, y0 = -1.0;
  try {
    s = load_scenario(o.scenario);
    speeds = parse_step_range(o.speeds, "speed", "--speeds");
    require_positive(speeds, "--speeds");
    if (o.direction != "up" && o.direction != "down" && o.direction != "both")
      throw std::invalid_argument("--direction: must be up, down or both");
    parse_run_windows(o.settle, o.window, settle, window);
    if (!o.y0.empty()) y0 = parse_value(o.y0, "length", "--hunting-y0");
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  const Parameters& p = s.parameters;
  const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
  AttractorOptions ao;
  ao.flow.rtol = s.integrator.rtol;
  ao.flow.atol = s.integrator.atol;
  ao.flow.max_step = s.integrator.max_step;
  ao.settle = settle;
  ao.window = window;
  ao.derail_limit = s.derail_limit;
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
    std::string diag =
        "direction,speed,max_abs_y,flange_fraction,hunting,section_points,max_YQ,max_SumY,lift,derailed\n";
    std::string sec = "direction,speed,section,t";
    for (int k = 0; k < state_size; ++k) (sec += ',') += state_names[k];
    sec += "\n";
    for (const SweepPoint& sp : all) {
      const AttractorResult& a = sp.attractor;
      const char* d = sp.down ? "down" : "up";
      const auto& pts = sp.section(forced);
      diag += std::string(d) + cf(sp.speed) + cf(a.max_abs_y) + cf(a.flange_fraction) + "," +
              (a.hunting ? "1" : "0") + "," + std::to_string(pts.size()) + cf(a.max_YQ) + "," +
              fmt(a.max_SumY) + "," + (a.wheel_lift ? "1" : "0") + "," + (a.derailed ? "1" : "0") + "\n";
      for (const SectionPoint& q : pts) {
        sec += std::string(d) + cf(sp.speed) + "," + (forced ? "stroboscopic" : "ydot0") + cf(q.t);
        for (int k = 0; k < state_size; ++k) sec += cf(q.x[k]);
        sec += "\n";
      }
    }
    nlohmann::ordered_json j;
    j["wheelset_version"] = WHEELSET_VERSION;
    j["scenario"] = {{"source", s.source}, {"name", s.name}};
    j["status"] = stopped ? "interrupted" : "complete";
    if (stopped) j["interrupted"] = {{"speeds_done", all.size()}, {"speeds_total", total}};
    j["section"] = forced ? "stroboscopic at the rotation period" : "ydot = 0, y > 0";
    j["settle"] = settle;
    j["window"] = window;
    std::string branch;
    if (!forced && !o.no_branch && !stopped) {
      const LinearCriticalSpeed lin = linear_critical_speed(p, 1.0, std::max(1000.0, speeds.back()), 400, 1e-4);
      if (lin.found) {
        ContinuationOptions co;
        co.v_max = std::max(speeds.back(), lin.v_cr + 10.0);
        co.stop = &interrupt_flag();
        const ContinuationResult c = continue_hunting_cycle(p, lin, co);
        if (interrupted()) {
          stopped = true;
          j["status"] = "interrupted";
          j["interrupted"] = {{"speeds_done", all.size()}, {"speeds_total", total}, {"stage", "continuation branch"}};
        }
        branch = "index,speed,period,amplitude,stable,max_multiplier,bifurcation\n";
        for (std::size_t i = 0; i < c.branch.size(); ++i) {
          const BranchPoint& b = c.branch[i];
          branch += std::to_string(i) + cf(b.speed) + cf(b.period) + cf(b.amplitude) + "," +
                    (b.stable ? "1" : "0") + cf(b.floquet.max_modulus) + "," +
                    (b.bifurcation.empty() ? "none" : b.bifurcation) + "\n";
        }
        j["branch"] = {{"hopf_speed", c.v_hopf}, {"criticality", c.criticality}, {"v_lim", c.v_lim},
                       {"fold_found", c.fold_found}, {"points", c.branch.size()}, {"message", c.message}};
      }
    }
    io::write_file_atomically((dir / "bifurcation.csv").string(), diag);
    io::write_file_atomically((dir / "poincare.csv").string(), sec);
    if (!branch.empty() && !stopped) io::write_file_atomically((dir / "branch.csv").string(), branch);
    io::write_file_atomically((dir / "summary.json").string(), j.dump(2) + "\n");
    if (stopped) {
      std::fprintf(stderr, "wheelset: interrupted after %zu of %zu speeds; wrote the finished ones to %s\n",
                   all.size(), total, o.out.c_str());
      return exit_interrupted;
    }
    if (!o.quiet)
      std::printf("wheelset bifurcation: %zu runs; wrote %s/{bifurcation,poincare%s}.csv\n", all.size(),
                  o.out.c_str(), branch.empty() ? "" : ",branch");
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
      "Bifurcation diagram over speed (MODEL.md section 10, docs/stability.md): per speed the max |y|\n"
      "and the Poincare section points of the attractor reached from the previous speed's end state\n"
      "(up: from rest, re-seeded with the 1 um rest offset once the motion has decayed below it;\n"
      "down: from a hunting state). Writes DIR/bifurcation.csv, DIR/poincare.csv and,\n"
      "for e = 0, DIR/branch.csv (continuation of the hunting cycle, stable and unstable parts).");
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
  add_plot_flag(c, o->plot);  // --plot (issue: figures; docs/figures.md)
  c->callback([o]() {
    int code = o->plot ? plot_preflight() : 0;  // no gnuplot: say so before computing
    if (code == 0) code = bifurcation_command(*o);
    if (code == 0 && o->plot) code = plot_after(o->out, o->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace wheelset::app
