// `wheelset run [SCENARIO.toml] --out DIR`: one time-domain simulation.
#include <numbers>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ignored_keys.hpp"
#include "plot_after.hpp"  // --plot (docs/figures.md)
#include "interrupt.hpp"
#include "progress_bar.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/results/irregularity_psd_csv.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/track_statistics_json.hpp"
#include "wheelset/results/vehicle_track_statistics.hpp"
#include "wheelset/study/timeseries_run.hpp"
#include "wheelset/study/vehicle_run.hpp"
#include "wheelset/results/vehicle_run.hpp"

namespace wheelset::app {

namespace {

struct RunOptions {
  std::string scenario;
  std::string out = "out/run";
  bool quiet = false;
  bool no_progress = false;
  bool plot = false;  // --plot (docs/figures.md)
};

// A bogie's or a car's run (docs/model.md §29.5): timeseries.csv with every body's columns,
// summary.json with each body's quantities and the worst wheel's.
int run_vehicle_command(const RunOptions& o, const Scenario& s) {
  const std::string csv_path = (std::filesystem::path(o.out) / "timeseries.csv").string();
  const std::string json_path = (std::filesystem::path(o.out) / "summary.json").string();
  VehicleRunSummary r;
  install_interrupt_handler();
  try {
    ProgressBar bar("run", !o.no_progress && stderr_is_terminal());
    r = study::run_vehicle_to_timeseries(s, csv_path, [&](double f) {
      bar.update(f, "t = " + std::to_string(f * s.duration).substr(0, 6) + " s");
      return !interrupted();
    });
    bar.finish();
    nlohmann::ordered_json doc = results::vehicle_summary_document(s, r);
    if (s.parameters.irregularity.active()) {
      // the realisation every wheelset ran on, each at its own distance, and each wheelset's
      // track statistics from its columns of the file just written (docs/model.md §29.12)
      results::write_irregularity_files(o.out, s.parameters.irregularity);
      const io::CsvTable rows = io::read_csv(csv_path);
      doc["track"] = results::vehicle_track_statistics_json(s.parameters.irregularity, s.parameters.vehicle.vehicle, s.speed,
                                                            [&rows](const std::string& c) { return rows.numbers(c); });
    }
    io::write_file_atomically(json_path, doc.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    std::remove(json_path.c_str());
    return exit_computation_failed;
  }
  if (!o.quiet) {
    std::printf("wheelset run: %s (%s, v = %g m/s)\n", s.name.c_str(), std::string(to_string(s.parameters.vehicle.vehicle)).c_str(),
                s.speed);
    std::printf("  status        %s at t = %g s\n", to_string(r.status), r.t_end);
    for (std::size_t i = 0; i < r.wheelset.size(); ++i)
      std::printf("  wheelset%zu     max |y| %.4g mm, max |Y/Q| %.4g\n", i + 1, r.wheelset[i].max_abs_y * 1e3,
                  r.wheelset[i].max_YQ);
    for (const BodyEnvelope& b : r.bodies)
      std::printf("  %-13s max |y| %.4g mm, max |psi| %.4g mrad, max |phi| %.4g mrad\n", b.name.c_str(), b.max_y * 1e3,
                  b.max_psi * 1e3, b.max_phi * 1e3);
    std::printf("  wrote         %s (%ld rows), %s\n", csv_path.c_str(), r.samples, json_path.c_str());
  }
  if (r.status == RunStatus::Interrupted) return exit_interrupted;
  return exit_ok;
}

int run_command(const RunOptions& o) {
  Scenario s;
  try {
    s = o.scenario.empty() ? default_scenario() : input::load_scenario(o.scenario);
    if (o.scenario.empty()) validate(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  try {
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  warn_ignored_keys(s, "run", {{{"wear.*"}, "only `wheelset wear` reads [wear]"}, geometry_keys_ignored(s)});
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset) return run_vehicle_command(o, s);
  const std::string csv_path = (std::filesystem::path(o.out) / "timeseries.csv").string();
  const std::string json_path = (std::filesystem::path(o.out) / "summary.json").string();
  RunSummary r;
  SafetySeries safety;  // the rows' safety quantities, for the track statistics (docs/model.md §28.6)
  const bool irregular = s.parameters.irregularity.active();
  install_interrupt_handler();
  try {
    ProgressBar bar("run", !o.no_progress && stderr_is_terminal());
    r = study::run_to_timeseries(s, csv_path, [&](double f) {
      bar.update(f, "t = " + std::to_string(f * s.duration).substr(0, 6) + " s");
      return !interrupted();
    }, irregular ? &safety : nullptr);
    bar.finish();
    if (!irregular) {
      io::write_file_atomically(json_path, results::summary_json(s, r));
    } else {
      // the realisation the run used, its PSD (§28.9) and the statistics on it (docs/model.md §28.6)
      const IrregularitySettings& track = s.parameters.irregularity;
      results::write_irregularity_files(o.out, track);
      nlohmann::ordered_json doc = results::run_summary_document(s, r);
      doc["track"] = results::track_statistics_json(track, track_statistics(safety));
      io::write_file_atomically(json_path, doc.dump(2) + "\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    std::remove(json_path.c_str());
    return exit_computation_failed;
  }
  if (!o.quiet) {
    const Parameters& p = s.parameters;
    std::printf("wheelset run: %s (v = %g m/s, e_L = %g mm, e_R = %g mm, beta = %g deg)\n", s.name.c_str(),
                s.speed, p.e_L * 1e3, p.e_R * 1e3, p.beta * 180.0 / std::numbers::pi);
    std::printf("  status        %s at t = %g s\n", to_string(r.status), r.t_end);
    std::printf("  max |y|       %.4g mm (flange clearance %.4g mm), flange contact %.3g %% of the time\n",
                r.envelope.max_abs_y * 1e3, p.delta * 1e3, 100.0 * r.envelope.flange_contact_fraction);
    std::printf("  max |Y/Q|     %.4g    max |SumY| %.4g kN    wheel lift: %s\n", r.envelope.max_YQ,
                r.envelope.max_SumY * 1e-3, r.envelope.wheel_lift ? "yes" : "no");
    std::printf("  integrator    %s, %ld steps (%ld rejected, %ld flange events), %.3g s wall\n",
                to_string(s.integrator.method), r.steps, r.rejected_steps, r.flange_events, r.wall_time_s);
    std::printf("  wrote         %s (%ld rows), %s\n", csv_path.c_str(), r.samples, json_path.c_str());
  }
  if (r.status == RunStatus::Interrupted) {
    std::fprintf(stderr, "wheelset: interrupted at t = %g s of %g s; kept %ld complete rows in %s\n", r.status_time,
                 s.duration, r.samples, o.out.c_str());
    return exit_interrupted;
  }
  return exit_ok;
}

}  // namespace

void register_run(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Simulate one scenario in time; writes DIR/timeseries.csv (SI units, one row per output\n"
      "interval) and DIR/summary.json (results, statistics, resolved parameters).\n"
      "Without SCENARIO the built-in default runs: v = 25 m/s, e = 0.2 mm on both wheels,\n"
      "beta = 45 deg, y(0) = 1 mm, 5 s, Dormand-Prince 5(4). Derailment (|y| beyond\n"
      "run.derail_limit), wheel lift and numerical blow-up are reported results (exit 0);\n"
      "bad input exits 2 with a one-line message and writes nothing.");
  run->add_option("scenario", opts->scenario, "Scenario file (TOML); see examples/ and docs/scenario.md");
  run->add_option("--out,-o", opts->out, "Output directory (created if missing)")->capture_default_str();
  run->add_flag("--quiet,-q", opts->quiet, "Do not print the summary");
  run->add_flag("--no-progress", opts->no_progress, "Never show the progress bar");
  add_plot_flag(run, opts->plot);  // --plot (docs/figures.md)
  run_command_with_figures(run, opts->plot, opts->quiet, [opts] { return run_command(*opts); },
                           [opts] { return std::string(opts->out); });
}

}  // namespace wheelset::app
