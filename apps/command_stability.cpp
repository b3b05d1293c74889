// `wheelset stability SCENARIO --speeds A:B:n`: linear stability of the centred wheelset
// (root locus, v_cr, hunting frequency, critical mode), the forced response's Floquet
// multipliers and v_cr(e) when the scenario has a GPE, optionally the nonlinear critical
// speed v_lim by continuation and by a speed ramp, and parameter studies.
// docs/model.md §10; docs/stability.md.
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <thread>

#include "commands.hpp"
#include "ignored_keys.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "sweep_runs.hpp"
#include "wheelset/sweeps/parameter_study.hpp"
#include "wheelset/study/sweep_run.hpp"
#include "wheelset/analysis/continuation.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/results/vehicle_run.hpp"
#include "wheelset/analysis/shooting.hpp"
#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/floquet_csv.hpp"
#include "wheelset/results/parameter_study_csv.hpp"
#include "wheelset/results/stability_summary_json.hpp"

namespace wheelset::app {

namespace {

struct StabilityOptions {
  std::string scenario;
  std::string out = "out/stability";
  std::string speeds = "5:300:60";
  std::string vcr_min = "1 m/s", vcr_max = "1000 m/s";  // v_cr search range
  std::string tol = "0.001 m/s";                        // v_cr bisection tolerance
  bool nonlinear = false;
  std::string param;                        // NAME=A:B:n
  int threads = 0;                          // of the parameter study; 0: all cores
  bool scalar = false;                      // --scalar: the study's flow maps not in SIMD lanes
  bool quiet = false, no_progress = false, log_progress = false;
  bool plot = false;  // --plot (docs/figures.md)
};

using Nonlinear = NonlinearCriticalSpeed;

// Ends early once the interrupt flag is set; the caller then discards the result.
Nonlinear nonlinear_speed(const Parameters& p, const LinearCriticalSpeed& lin, double v_top) {
  return nonlinear_critical_speed(p, lin, v_top, &interrupt_flag());
}

// The command line and the scenario as values; throws std::invalid_argument or
// ScenarioError naming the option or key.
struct StabilityInput {
  Scenario s;
  std::vector<double> speeds;
  double vcr_min = 0.0, vcr_max = 0.0, tol = 0.0;  // v_cr search range and tolerance [m/s]
  std::string param_name;
  std::vector<double> param_values;
};

StabilityInput parse_stability_input(const StabilityOptions& o) {
  StabilityInput in;
  in.s = input::load_scenario(o.scenario);
  in.speeds = input::parse_count_range(o.speeds, "speed", "--speeds");
  input::require_positive(in.speeds, "--speeds");
  in.vcr_min = parse_value(o.vcr_min, "speed", "--vcr-min");
  in.vcr_max = parse_value(o.vcr_max, "speed", "--vcr-max");
  in.tol = parse_value(o.tol, "speed", "--tol");
  if (!(in.vcr_min > 0.0)) throw std::invalid_argument("--vcr-min: must be > 0");
  if (!(in.vcr_max > in.vcr_min)) throw std::invalid_argument("--vcr-max: must be larger than --vcr-min");
  if (!(in.tol > 0.0)) throw std::invalid_argument("--tol: must be > 0");
  if (o.param.empty()) return in;
  const auto eq = o.param.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--param: expected NAME=A:B:n");
  in.param_name = o.param.substr(0, eq);
  for (const auto& info : parameter_table()) {
    if (info.name != in.param_name) continue;
    in.param_values = input::parse_count_range(o.param.substr(eq + 1), std::string(info.dimension).c_str(), "--param");
    for (double v : in.param_values) {
      const std::string why = check_parameter(info, v);
      if (!why.empty()) throw std::invalid_argument("--param: " + in.param_name + " = " + fmt(v) + ": " + why);
      // the value must also keep the rules between parameters (a / b inside Kalker's table)
      Parameters p = in.s.parameters;
      set_parameter(p, in.param_name, v);
      try {
        validate_relations(p);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("--param: " + in.param_name + " = " + fmt(v) + ": " + e.what());
      }
    }
    return in;
  }
  throw std::invalid_argument("--param: unknown parameter '" + in.param_name + "'");
}

// The parameter study (--param): v_cr and, with --nonlinear, v_lim for each value, on the
// sweeps' point distributor (threads, MPI ranks: docs/scaling.md). The values finished
// before an interrupt are kept, in the order of the values.
std::vector<results::ParameterStudyRow> parameter_study(const StabilityOptions& o, const StabilityInput& in) {
  std::vector<Parameters> ps(in.param_values.size(), in.s.parameters);
  for (std::size_t i = 0; i < ps.size(); ++i) set_parameter(ps[i], in.param_name, in.param_values[i]);
  sweeps::ParameterStudyOptions po;
  po.vcr_min = in.vcr_min, po.vcr_max = in.vcr_max, po.tol = in.tol, po.nonlinear = o.nonlinear;
  po.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  po.stop = &interrupt_flag();
  study::PointDistributor& where = point_distributor();
  po.simd_lanes = !o.scalar && where.processes() == 1;
  ProgressBar bar("stability --param", !o.no_progress && stderr_is_terminal());
  std::mutex mtx;
  study::SweepRunner<sweeps::ParameterStudyPoint> runner(where, sweeps::parameter_study_threads(ps, po), po.stop,
                                                         nullptr, false);
  const auto records = wheelset::sweeps::parameter_study(ps, in.param_values, po, [&](std::size_t done, std::size_t total) {
    std::lock_guard<std::mutex> lock(mtx);
    bar.update(double(done) / double(total), std::to_string(done) + "/" + std::to_string(total) + " values");
    if (o.log_progress) std::fprintf(stderr, "stability: %zu/%zu values of %s\n", done, total, in.param_name.c_str());
  }, &runner);
  bar.finish();
  std::vector<results::ParameterStudyRow> study;
  for (const auto& r : records)
    if (r) study.push_back(*r);
  return study;
}

void print_stability_summary(const results::StabilitySummary& r, const std::filesystem::path& dir) {
  std::printf("wheelset stability: %s\n", r.name.c_str());
  const LinearCriticalSpeed& lin = r.linear;
  if (lin.found)
    std::printf("  linear critical speed v_cr = %.4f m/s (%.2f km/h), hunting frequency %.4f Hz\n", lin.v_cr,
                lin.v_cr * 3.6, lin.frequency_hz);
  else
    std::printf("  no linear critical speed in [%g, %g] m/s\n", r.vcr_min, r.vcr_max);
  if (r.forced && r.forced->result.found)
    std::printf("  forced response (e_L = %g mm, e_R = %g mm): v_cr(e) = %.3f m/s\n", r.parameters.e_L * 1e3,
                r.parameters.e_R * 1e3, r.forced->result.v_cr);
  if (r.nonlinear) {
    const Nonlinear& nl = *r.nonlinear;
    std::printf("  Hopf bifurcation: %s; v_lim by continuation %.4f m/s", to_string(nl.continuation.criticality),
                nl.continuation.v_lim);
    if (nl.ramp.found) std::printf(", by ramp-down %.4f m/s", nl.ramp.v_lim);
    std::printf("\n");
  }
  if (r.vertical) {
    for (const VerticalMode& m : r.vertical->modes)
      std::printf("  vertical mode %.2f Hz, damping ratio %.3f\n", m.frequency_hz, m.damping_ratio);
    for (const ModeCrossing& c : r.vertical->crossings)
      std::printf("  rotation harmonic %d meets the %.2f Hz mode at %.2f m/s\n", c.harmonic,
                  r.vertical->modes[c.mode].frequency_hz, c.speed);
  }
  std::printf("  wrote %s\n", (dir / "summary.json").string().c_str());
}

// The bogie and the car (docs/model.md §29.6): eigenvalues over the speeds (eigen.csv),
// v_cr, the hunting frequency and the mode's shape per body (summary.json).
int vehicle_stability_command(const StabilityOptions& o, const StabilityInput& in) {
  const Scenario& s = in.s;
  const auto dir = std::filesystem::path(o.out);
  VehicleCriticalSpeed c;
  std::optional<VerticalModes> vertical;
  try {
    std::vector<results::VehicleSpeedEigenvalues> eigen;
    for (double v : in.speeds) eigen.push_back({v, vehicle_eigenvalues(s.parameters, s.parameters.vehicle, v)});
    results::write_vehicle_eigen_csv((dir / "eigen.csv").string(), eigen);
    c = vehicle_linear_critical_speed(s.parameters, s.parameters.vehicle, in.vcr_min, in.vcr_max, 200, in.tol);
    // on the track model, as for the single wheelset's `stability`, the lateral eigenvalues are
    // the rigid model's and the vertical modes each wheelset's own, the single wheelset's
    // (docs/model.md §17.4, §29.16)
    if (s.parameters.vertical.model == VerticalModel::Track) vertical = vertical_modes(s.parameters, 4, in.speeds.back());
    io::write_file_atomically(
        (dir / "summary.json").string(),
        results::vehicle_stability_document(s, c, in.vcr_min, in.vcr_max, vertical ? &*vertical : nullptr).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_computation_failed;
  }
  if (!o.quiet) {
    std::printf("wheelset stability: %s (%s)\n", s.name.c_str(), std::string(to_string(s.parameters.vehicle.vehicle)).c_str());
    if (c.found)
      std::printf("  v_cr %.6g m/s, hunting %.4g Hz, moves most: %s\n", c.v_cr, c.frequency_hz, c.moves_most.c_str());
    else
      std::printf("  no linear critical speed in [%g, %g] m/s\n", in.vcr_min, in.vcr_max);
    if (vertical)
      for (const VerticalMode& m : vertical->modes)
        std::printf("  vertical mode %.2f Hz, damping ratio %.3f (every wheelset)\n", m.frequency_hz, m.damping_ratio);
    std::printf("  wrote %s, %s\n", (dir / "eigen.csv").string().c_str(), (dir / "summary.json").string().c_str());
  }
  return exit_ok;
}

int stability_command(const StabilityOptions& o) {
  StabilityInput in;
  try {
    in = parse_stability_input(o);
    if (o.threads < 0) throw std::invalid_argument("--threads: must be >= 0");
    const std::size_t processes = static_cast<std::size_t>(point_distributor().processes());
    if (!in.param_values.empty() && processes > in.param_values.size())
      throw std::invalid_argument("mpirun: " + std::to_string(processes) + " ranks for " +
                                  std::to_string(in.param_values.size()) + " values of --param; use at most " +
                                  std::to_string(in.param_values.size()) + " ranks");
    // the bogie and the car have their linear analysis only (docs/model.md §29.6)
    if (in.s.parameters.vehicle.vehicle != Vehicle::wheelset && (o.nonlinear || !in.param_values.empty()))
      throw std::invalid_argument(std::string(o.nonlinear ? "--nonlinear" : "--param") +
                                  ": not built for a bogie or a car (model.vehicle)");
    if (point_distributor().writes()) io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  const Scenario& s = in.s;
  const std::vector<double>& speeds = in.speeds;
  warn_ignored_keys(s, "stability",
                    keys_ignored_by_grid_commands("--speeds", "the analyses set their own durations",
                                                  "the analyses start from the centred wheelset"));
  warn_ignored_keys(s, "stability", {{{"integrator.*", "run.derail_limit"},
                                      "the analyses use their own tolerances and limits, docs/stability.md"},
                                     geometry_keys_ignored(s)});
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset) return vehicle_stability_command(o, in);
  install_interrupt_handler();
  results::StabilitySummary r{s.source, s.name, {}, in.vcr_min, in.vcr_max, in.tol, std::nullopt, std::nullopt,
                         "", 0, 0, speeds.front(), speeds.back(), speeds.size(), s.parameters, "", std::nullopt};
  auto check_stop = [&](const char* stage) {
    if (r.stopped_in.empty() && interrupted()) r.stopped_in = stage;
    return !r.stopped_in.empty();
  };
  const Parameters& p = s.parameters;
  const auto dir = std::filesystem::path(o.out);
  try {
    // 1. root locus and v_cr (e = 0); under mpirun on rank 0 alone, the others only take
    // part in the parameter study
    const bool writer = point_distributor().writes();
    const auto locus = writer ? root_locus(p, speeds) : std::vector<RootLocusPoint>{};
    if (writer) r.linear = linear_critical_speed(p, in.vcr_min, in.vcr_max, 400, in.tol);
    // the vertical resonances and the speeds where harmonics 1-4 of the rotation meet them
    if (writer && p.vertical.model == VerticalModel::Track) r.vertical = vertical_modes(p, 4, speeds.back());
    // 2. forced response (e != 0): Floquet multipliers over the speeds and v_cr(e)
    if (writer && (p.e_L != 0.0 || p.e_R != 0.0)) {
      const double tol_f = std::max(in.tol, 0.01);
      r.forced = results::ForcedStability{
          forced_critical_speed(p, speeds.front(), speeds.back(), static_cast<int>(speeds.size()), tol_f, {}),
          speeds.front(), speeds.back(), tol_f};
    }
    check_stop("forced response");
    // 3. nonlinear critical speed (e = 0)
    if (writer && o.nonlinear && r.linear.found && r.stopped_in.empty()) {
      Nonlinear nl = nonlinear_speed(p, r.linear, std::max(speeds.back(), r.linear.v_cr + 50.0));
      if (!check_stop("nonlinear critical speed")) r.nonlinear = std::move(nl);
    }
    // 4. parameter study
    std::vector<results::ParameterStudyRow> study;
    // every rank takes part in the study or none (a collective decision: rank 0 may have
    // been interrupted in an earlier stage)
    if (!in.param_values.empty() && point_distributor().all_ok(r.stopped_in.empty())) {
      study = parameter_study(o, in);
      r.study_parameter = in.param_name;
      r.study_values = in.param_values.size();
      r.study_values_done = study.size();
      if (study.size() < in.param_values.size()) check_stop("parameter study");
    }
    if (!writer) return exit_ok;
    // write everything at the end, each file atomically
    results::write_eigen_csv((dir / "eigen.csv").string(), locus);
    if (r.forced) results::write_floquet_csv((dir / "floquet.csv").string(), r.forced->result.scan);
    if (r.nonlinear) results::write_branch_csv((dir / "branch.csv").string(), r.nonlinear->continuation.branch);
    if (!study.empty())
      results::write_parameter_study_csv((dir / "param_study.csv").string(), in.param_name, o.nonlinear, study);
    results::write_stability_summary_json((dir / "summary.json").string(), r);
    if (!r.stopped_in.empty()) {
      std::fprintf(stderr, "wheelset: interrupted in the %s; wrote what was finished to %s\n", r.stopped_in.c_str(),
                   o.out.c_str());
      return exit_interrupted;
    }
    if (!o.quiet) print_stability_summary(r, dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: stability: %s\n", e.what());
    return exit_computation_failed;
  }
  return exit_ok;
}

}  // namespace

void register_stability(CLI::App& app) {
  auto o = std::make_shared<StabilityOptions>();
  CLI::App* c = app.add_subcommand(
      "stability",
      "Linear and nonlinear stability (docs/model.md §10, docs/stability.md). Writes DIR/eigen.csv\n"
      "(root locus of the centred wheelset with e = 0: speed, mode, re, im, frequency_hz,\n"
      "damping_ratio) and DIR/summary.json (v_cr, hunting_frequency_hz, critical mode). With a GPE\n"
      "in the scenario also DIR/floquet.csv and v_cr(e) of the forced response; with --nonlinear\n"
      "the nonlinear critical speed by continuation (DIR/branch.csv) and by ramp-down; with\n"
      "--param NAME=A:B:n a parameter study (DIR/param_study.csv).");
  c->add_option("scenario", o->scenario, "Scenario file (TOML): parameters and integrator settings")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--speeds", o->speeds, "Root-locus speeds A:B:n (m/s, or with a unit)")->capture_default_str();
  c->add_option("--out,-o", o->out, "Output directory")->capture_default_str();
  c->add_option("--vcr-min", o->vcr_min, "Lower end of the v_cr search (m/s, or \"150 km/h\")")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_option("--vcr-max", o->vcr_max, "Upper end of the v_cr search (m/s, or with a unit)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_option("--tol", o->tol, "v_cr bisection tolerance (m/s, or with a unit)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_flag("--log-progress", o->log_progress, "Print a line per finished --param value on stderr (for logs)");
  c->add_flag("--nonlinear", o->nonlinear, "Also compute v_lim (continuation and ramp-down, e = 0)");
  c->add_option("--param", o->param,
                "Parameter study NAME=A:B:n, e.g. s_y=1e5:4e6:20 or \"beta=0 deg:180 deg:7\" (an angle needs its unit)");
  c->add_option("--threads,-j", o->threads,
                "Cores of the parameter study: its worker threads, or in SIMD lanes the drivers of its flow maps "
                "(0: all cores; under mpirun, per rank)")->capture_default_str();
  c->add_flag("--scalar", o->scalar,
              "Run the parameter study's flow maps on the scalar path instead of in SIMD lanes (the same "
              "param_study.csv)");
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  c->add_flag("--no-progress", o->no_progress, "Never show the progress bar");
  add_plot_flag(c, o->plot);  // --plot (docs/figures.md)
  run_command_with_figures(c, o->plot, o->quiet, [o] { return stability_command(*o); },
                           [o] { return std::string(o->out); });
}

}  // namespace wheelset::app
