// `wheelset wear SCENARIO.toml --out DIR` / `wheelset wear --resume DIR`: the
// wear-dynamics loop of docs/model.md §8 (docs/wear.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "vehicle_wear_run.hpp"
#include "wheelset/config/vehicle_wear.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/config/scenario.hpp"
#include "wheelset/wear/profile_analysis.hpp"
#include "wheelset/io/text_file.hpp"
#include "wheelset/study/vehicle_wear_run.hpp"
#include "wheelset/study/wear_run.hpp"

namespace wheelset::app {

namespace {

struct WearOptions {
  std::string scenario;
  std::string out;
  std::string resume;
  bool quiet = false;
  bool no_progress = false;
  bool log_progress = false;  // --log-progress: a line per profile snapshot on stderr
  bool plot = false;  // --plot (docs/figures.md)
};

// A bogie's or a car's wear run or resume (docs/model.md §29.14, docs/wear.md §5a): its exit
// code, or nothing when the scenario or the checkpoint is the single wheelset's.
std::optional<int> vehicle_wear_command(const WearOptions& o) {
  if (o.resume.empty()) {
    // a bogie or a car runs the vehicle's own loop (docs/model.md §29.14)
    Scenario s;
    std::string text;  // the scenario file's text, kept for --resume
    const std::string out = o.out.empty() ? std::string("out/wear") : o.out;
    try {
      s = input::load_scenario(o.scenario);
      if (s.parameters.vehicle.vehicle != Vehicle::wheelset) {
        validate_for_vehicle_wear(s);
        if (o.plot) throw std::invalid_argument("--plot: no figures are drawn for a bogie's or a car's wear (docs/model.md §29.14)");
        study::check_fresh_vehicle_wear_directory(out);
        io::prepare_output_directory(out);
        text = io::read_text_file(o.scenario);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "wheelset: error: %s\n", e.what());
      return exit_input_error;
    }
    if (s.parameters.vehicle.vehicle != Vehicle::wheelset) {
      install_interrupt_handler();
      try {
        return run_vehicle_wear(s, text, out, o.quiet);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "wheelset: error: wear: %s\n", e.what());
        return exit_computation_failed;
      }
    }
  }
  if (!o.resume.empty() && study::holds_vehicle_wear_checkpoint(o.resume)) {
    install_interrupt_handler();
    try {
      return resume_vehicle_wear(o.resume, o.quiet);
    } catch (const ScenarioError& e) {
      std::fprintf(stderr, "wheelset: error: %s\n", e.what());
      return exit_input_error;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "wheelset: error: wear: %s\n", e.what());
      return exit_computation_failed;
    }
  }
  return std::nullopt;
}

int wear_command(const WearOptions& o) {
  if (o.resume.empty() == o.scenario.empty()) {
    std::fprintf(stderr, "wheelset: error: wear: give either SCENARIO (with --out DIR) or --resume DIR\n");
    return exit_input_error;
  }
  if (!o.resume.empty() && !o.out.empty() && o.out != o.resume) {
    std::fprintf(stderr, "wheelset: error: wear: --resume continues in its own directory; drop --out\n");
    return exit_input_error;
  }
  if (const std::optional<int> code = vehicle_wear_command(o)) return *code;
  study::WearRunOptions ro;
  ro.resume = !o.resume.empty();
  ro.scenario = o.scenario;
  ro.out_dir = ro.resume ? o.resume : (o.out.empty() ? std::string("out/wear") : o.out);
  ProgressBar bar("wear", !o.no_progress && !o.quiet && stderr_is_terminal());
  const auto wall0 = std::chrono::steady_clock::now();
  long steps_done = 0;       // wear steps of this session
  double oor = 0.0;          // larger OOR of the two wheels after the last step [m]
  long snapshots_seen = -1;  // for --log-progress: one line per profile snapshot
  bool new_snapshot = false;
  ro.on_step = [&](const wear::WearState& st) {
    ++steps_done;
    oor = std::max(wear::analyse_profile(st.radius[0]).oor_pp, wear::analyse_profile(st.radius[1]).oor_pp);
    new_snapshot = st.snapshots != snapshots_seen;
    snapshots_seen = st.snapshots;
  };
  ro.progress = [&](double d, double total) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    char detail[128];
    std::snprintf(detail, sizeof detail, "%.0f / %.0f km, OOR %.4g um, %.3g steps/s", d / 1000.0, total / 1000.0,
                  oor * 1e6, el > 0.0 ? static_cast<double>(steps_done) / el : 0.0);
    bar.update(d / total, detail);
    if (o.log_progress && new_snapshot) std::fprintf(stderr, "wear: %s\n", detail);
    return !interrupted();
  };
  install_interrupt_handler();
  study::WearRunReport r;
  try {
    r = study::run_wear(ro);
  } catch (const ScenarioError& e) {
    bar.finish();
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  } catch (const std::exception& e) {
    bar.finish();
    std::fprintf(stderr, "wheelset: error: wear: %s\n", e.what());
    return exit_computation_failed;
  }
  bar.finish();
  if (r.interrupted) {
    std::fprintf(stderr, "wheelset: interrupted after wear step %ld (%.6g km); continue with: wheelset wear --resume %s\n",
                 r.steps, r.distance / 1000.0, ro.out_dir.c_str());
    return exit_interrupted;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.quiet) {
    const wear::WearState& st = r.state;
    std::printf("wheelset wear: %s%s\n", r.scenario_name.c_str(),
                r.resumed_from_step >= 0 ? (" (resumed after step " + std::to_string(r.resumed_from_step) + ")").c_str()
                                         : "");
    std::printf("  status        %s, %.6g km in %ld wear steps (%.6g revolutions)\n", wear::to_string(r.status),
                st.distance / 1000.0, st.step, st.revolutions);
    std::printf("  end           %s: %s\n", wear::to_string(st.end), wear::describe(st.end));
    const char* side[2] = {"L", "R"};
    for (int j = 0; j < 2; ++j) {
      const wear::ProfileStats a = wear::analyse_profile(st.radius[static_cast<std::size_t>(j)]);
      std::printf("  wheel %s       worn %.4g g, mean radius %.7g m, OOR %.4g um, H1..H4 %.3g %.3g %.3g %.3g um\n",
                  side[j], st.worn_mass[j] * 1e3, a.mean, a.oor_pp * 1e6, a.amplitude[1] * 1e6,
                  a.amplitude[2] * 1e6, a.amplitude[3] * 1e6, a.amplitude[4] * 1e6);
    }
    if (!st.reprofilings.empty())
      std::printf("  reprofiled    %zu times, every %.6g km on average, %.4g g / %.4g g machined (L/R)\n",
                  st.reprofilings.size(), st.reprofilings.back().distance / 1000.0 / double(st.reprofilings.size()),
                  st.machined_mass[0] * 1e3, st.machined_mass[1] * 1e3);
    std::printf("  integrator    %ld steps, %ld rhs evaluations over %ld simulated revolutions; %.3g s wall",
                st.stats.steps, st.stats.rhs_evaluations, st.stats.revolutions, wall);
    if (st.distance > 0.0 && r.steps_this_session > 0) std::printf(" this session");
    std::printf("\n  wrote         %s/{wear_history.csv, profiles.csv, profile_snapshots.csv, frictional_work.csv, growth.csv,%s summary.json}\n",
                ro.out_dir.c_str(), std::filesystem::exists(std::filesystem::path(ro.out_dir) / "reprofiling.csv") ? " reprofiling.csv," : "");
  }
  return exit_ok;
}

}  // namespace

void register_wear(CLI::App& app) {
  auto opts = std::make_shared<WearOptions>();
  CLI::App* cmd = app.add_subcommand(
      "wear",
      "Circumferential wear of both wheels and its feedback on the dynamics (docs/model.md §8):\n"
      "simulate with frozen radius profiles, average the frictional work per segment over\n"
      "[wear] n_rev revolutions, wear the profiles by an adaptive step (largest depth per step\n"
      "[wear] max_depth_per_step), repeat to [wear] distance. Writes DIR/wear_history.csv,\n"
      "profiles.csv, profile_snapshots.csv, frictional_work.csv and summary.json; every wear step\n"
      "is checkpointed atomically in DIR/checkpoint, so a killed run continues with --resume DIR\n"
      "and ends with the same files bit for bit. On a bogie or a car: vehicle_wear_history.csv,\n"
      "vehicle_profiles.csv, vehicle_frictional_work.csv and summary.json, each wheel's columns named\n"
      "wheelsetK., checkpointed as well (docs/model.md §29.14, docs/wear.md §5a). See docs/wear.md.");
  cmd->add_option("scenario", opts->scenario, "Scenario file (TOML) with a [wear] section; see examples/wear_*.toml")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", opts->out, "Output directory (created if missing; default out/wear)");
  cmd->add_option("--resume", opts->resume,
                  "Continue the run checkpointed in this output directory (no SCENARIO; the copy kept there is used)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--quiet,-q", opts->quiet, "Print nothing on success (no summary, no progress bar)");
  cmd->add_flag("--no-progress", opts->no_progress, "Never show the progress bar (distance, OOR, steps/s, time left)");
  cmd->add_flag("--log-progress", opts->log_progress,
                "Print a line per profile snapshot on stderr (distance, OOR, steps/s; for logs)");
  add_plot_flag(cmd, opts->plot);  // --plot (docs/figures.md)
  run_command_with_figures(cmd, opts->plot, opts->quiet, [opts] { return wear_command(*opts); },
                           [opts] { return std::string(opts->resume.empty() ? (opts->out.empty() ? std::string("out/wear") : opts->out) : opts->resume); });
}

}  // namespace wheelset::app
