// `wheelset stability SCENARIO --speeds A:B:n`: linear stability of the centred wheelset
// (root locus, v_cr, hunting frequency, critical mode), the forced response's Floquet
// multipliers and v_cr(e) when the scenario has a GPE, optionally the nonlinear critical
// speed v_lim by continuation and by a speed ramp, and parameter studies.
// docs/model.md §10; docs/stability.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ignored_keys.hpp"
#include "interrupt.hpp"
#include "plot_after.hpp"
#include "progress_bar.hpp"
#include "stability_cli.hpp"
#include "wheelset/analysis/continuation.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/shooting.hpp"
#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/results/atomic_file.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/floquet_csv.hpp"
#include "wheelset/results/json_file.hpp"
#include "wheelset/results/parameter_study_csv.hpp"
#include "wheelset/results/parameters_json.hpp"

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
  bool quiet = false, no_progress = false, log_progress = false;
  bool plot = false;  // --plot (docs/figures.md)
};

using json = nlohmann::ordered_json;

json complex_json(std::complex<double> z) { return json::array({z.real(), z.imag()}); }

json mode_json(const Eigenmode& m) {
  json j;
  j["eigenvalue"] = complex_json(m.lambda);
  j["frequency_hz"] = m.frequency_hz;
  j["damping_ratio"] = m.damping_ratio;
  json shape;
  for (int i = 0; i < state_size; ++i)
    shape[std::string(state_names[i])] = {{"amplitude", std::abs(m.shape[i])},
                                          {"phase_deg", std::arg(m.shape[i]) * 180.0 / std::numbers::pi}};
  j["shape_relative_to_y"] = shape;
  return j;
}

json floquet_json(const FloquetMultipliers& f) {
  json mu = json::array();
  for (const auto& z : f.mu) mu.push_back(complex_json(z));
  return {{"multipliers", mu}, {"max_modulus", f.max_modulus}, {"stable", f.stable()}};
}

// Continuation from the Hopf point and ramp-down: v_lim two ways.
struct Nonlinear {
  ContinuationResult cont;
  RampResult ramp;
};

// Both end early once the interrupt flag is set; the caller then discards the result.
Nonlinear nonlinear_speed(const Parameters& p, const LinearCriticalSpeed& lin, double v_top) {
  Nonlinear n;
  ContinuationOptions co;
  co.v_max = v_top;
  co.stop = &interrupt_flag();
  n.cont = continue_hunting_cycle(p, lin, co);
  RampOptions ro;
  ro.tol = 0.02;
  ro.attractor.stop = &interrupt_flag();
  if (!interrupted()) n.ramp = ramp_down(without_eccentricity(p), lin.v_cr + 5.0, ro);
  return n;
}

json nonlinear_json(const Nonlinear& n) {
  json j;
  const ContinuationResult& c = n.cont;
  json events = json::array();
  for (const auto& e : c.events)
    events.push_back({{"type", e.type}, {"speed", e.speed}, {"amplitude", e.amplitude}, {"after_point", e.index}});
  j["continuation"] = {{"ok", c.ok},
                       {"message", c.message},
                       {"hopf_speed", c.v_hopf},
                       {"criticality", c.criticality},
                       {"points", c.branch.size()},
                       {"fold_found", c.fold_found},
                       {"v_fold", c.fold_found ? json(c.v_fold) : json(nullptr)},
                       {"fold_amplitude", c.fold_found ? json(c.fold_amplitude) : json(nullptr)},
                       {"v_lim", c.v_lim},
                       {"events", events}};
  json pts = json::array();
  for (const auto& q : n.ramp.points)
    pts.push_back({{"speed", q.speed}, {"max_abs_y", q.amplitude}, {"limit_amplitude", q.limit_amplitude},
                   {"persists", q.persists}});
  j["ramp"] = {{"found", n.ramp.found},
               {"message", n.ramp.message},
               {"v_lim", n.ramp.found ? json(n.ramp.v_lim) : json(nullptr)},
               {"v_persist", n.ramp.v_persist},
               {"v_died", n.ramp.v_died},
               {"points", pts}};
  j["v_lim_continuation"] = c.v_lim;
  j["v_lim_ramp"] = n.ramp.found ? json(n.ramp.v_lim) : json(nullptr);
  j["hopf"] = c.criticality;
  return j;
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
  in.s = load_scenario(o.scenario);
  in.speeds = parse_count_range(o.speeds, "speed", "--speeds");
  require_positive(in.speeds, "--speeds");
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
    in.param_values = parse_count_range(o.param.substr(eq + 1), std::string(info.dimension).c_str(), "--param");
    for (double v : in.param_values) {
      const std::string why = check_parameter(info, v);
      if (!why.empty()) throw std::invalid_argument("--param: " + in.param_name + " = " + fmt(v) + ": " + why);
    }
    return in;
  }
  throw std::invalid_argument("--param: unknown parameter '" + in.param_name + "'");
}

int stability_command(const StabilityOptions& o) {
  StabilityInput in;
  try {
    in = parse_stability_input(o);
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  const Scenario& s = in.s;
  const std::vector<double>& speeds = in.speeds;
  const std::string& param_name = in.param_name;
  const std::vector<double>& param_values = in.param_values;
  const double vcr_min = in.vcr_min, vcr_max = in.vcr_max, tol = in.tol;
  warn_ignored_keys(s, "stability",
                    keys_ignored_by_grid_commands("--speeds", "the analyses set their own durations",
                                                  "the analyses start from the centred wheelset"));
  warn_ignored_keys(s, "stability", {{{"integrator.*", "run.derail_limit"},
                                      "the analyses use their own tolerances and limits, docs/stability.md"}});
  install_interrupt_handler();
  std::string stopped_in;  // the stage running when the interrupt came; empty: none
  auto check_stop = [&](const char* stage) {
    if (stopped_in.empty() && interrupted()) stopped_in = stage;
    return !stopped_in.empty();
  };
  const Parameters& p = s.parameters;
  const auto dir = std::filesystem::path(o.out);
  try {
    // 1. root locus and v_cr (e = 0)
    const auto locus = root_locus(p, speeds);
    const LinearCriticalSpeed lin = linear_critical_speed(p, vcr_min, vcr_max, 400, tol);
    json j;
    j["wheelset_version"] = WHEELSET_VERSION;
    j["scenario"] = {{"source", s.source}, {"name", s.name}};
    j["linear"] = {{"found", lin.found},
                   {"search_range", {vcr_min, vcr_max}},
                   {"tolerance", tol},
                   {"unstable_at_range_start", lin.unstable_at_v_lo}};
    j["v_cr"] = lin.found ? json(lin.v_cr) : json(nullptr);
    j["hunting_frequency_hz"] = lin.found ? json(lin.frequency_hz) : json(nullptr);
    if (lin.found) {
      j["linear"]["dRe_dv"] = lin.dRe_dv;
      j["linear"]["critical_mode"] = mode_json(lin.mode);
    }
    // 2. forced response (e != 0): Floquet multipliers over the speeds and v_cr(e)
    ForcedCriticalSpeed fc;
    const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
    if (forced) {
      ShootingOptions so;
      const double tol_f = std::max(tol, 0.01);
      fc = forced_critical_speed(p, speeds.front(), speeds.back(), static_cast<int>(speeds.size()), tol_f, so);
      j["forced"] = {{"e_L", p.e_L},
                     {"e_R", p.e_R},
                     {"beta", p.beta},
                     {"found", fc.found},
                     {"unstable_at_range_start", fc.unstable_at_v_lo},
                     {"search_range", {speeds.front(), speeds.back()}},
                     {"tolerance", tol_f},
                     {"v_cr", fc.found ? json(fc.v_cr) : json(nullptr)}};
      if (fc.found) j["forced"]["floquet_at_v_cr"] = floquet_json(fc.at_v_cr.floquet);
    }
    check_stop("forced response");
    // 3. nonlinear critical speed (e = 0)
    Nonlinear nl;
    const bool with_nonlinear = o.nonlinear && lin.found && stopped_in.empty();
    if (with_nonlinear) {
      nl = nonlinear_speed(p, lin, std::max(speeds.back(), lin.v_cr + 50.0));
      if (!check_stop("nonlinear critical speed")) j["nonlinear"] = nonlinear_json(nl);
    }
    // 7. parameter study
    std::vector<io::ParameterStudyRow> study;
    std::size_t param_values_done = 0;
    if (!param_values.empty() && stopped_in.empty()) {
      ProgressBar bar("stability --param", !o.no_progress && stderr_is_terminal());
      for (std::size_t i = 0; i < param_values.size() && !check_stop("parameter study"); ++i) {
        Parameters q = p;
        set_parameter(q, param_name, param_values[i]);
        const LinearCriticalSpeed lq = linear_critical_speed(q, vcr_min, vcr_max, 400, tol);
        io::ParameterStudyRow row{param_values[i]};
        if (lq.found) row.v_cr = lq.v_cr, row.hunting_frequency_hz = lq.frequency_hz;
        if (o.nonlinear && lq.found) {
          const Nonlinear nq = nonlinear_speed(q, lq, lq.v_cr + 50.0);
          if (check_stop("parameter study")) break;  // this row is unfinished
          row.v_lim_continuation = nq.cont.v_lim;
          row.criticality = nq.cont.criticality;
          if (nq.ramp.found) row.v_lim_ramp = nq.ramp.v_lim;
        }
        study.push_back(row);
        param_values_done = i + 1;
        bar.update(double(i + 1) / double(param_values.size()), param_name + " = " + fmt(param_values[i]));
        if (o.log_progress)
          std::fprintf(stderr, "stability: %zu/%zu values of %s\n", i + 1, param_values.size(), param_name.c_str());
      }
      bar.finish();
      j["parameter_study"] = {{"parameter", param_name}, {"values", param_values.size()}, {"file", "param_study.csv"}};
    }
    j["speeds"] = {{"from", speeds.front()}, {"to", speeds.back()}, {"count", speeds.size()}};
    j["parameters"] = io::parameters_json(p);
    j["units"] = "SI (m, s, kg, N, rad); eigenvalues [1/s]";
    j["status"] = stopped_in.empty() ? "complete" : "interrupted";
    if (!stopped_in.empty()) {
      j["interrupted"] = {{"stage", stopped_in}};
      if (!param_values.empty()) {
        j["interrupted"]["param_values_done"] = param_values_done;
        j["interrupted"]["param_values_total"] = param_values.size();
      }
    }
    // write everything at the end, each file atomically
    io::write_eigen_csv((dir / "eigen.csv").string(), locus);
    if (forced) io::write_floquet_csv((dir / "floquet.csv").string(), fc.scan);
    if (with_nonlinear && j.contains("nonlinear")) io::write_branch_csv((dir / "branch.csv").string(), nl.cont.branch);
    if (!study.empty())
      io::write_parameter_study_csv((dir / "param_study.csv").string(), param_name, o.nonlinear, study);
    io::write_json_file((dir / "summary.json").string(), j);
    if (!stopped_in.empty()) {
      std::fprintf(stderr, "wheelset: interrupted in the %s; wrote what was finished to %s\n", stopped_in.c_str(),
                   o.out.c_str());
      return exit_interrupted;
    }
    if (!o.quiet) {
      std::printf("wheelset stability: %s\n", s.name.c_str());
      if (lin.found)
        std::printf("  linear critical speed v_cr = %.4f m/s (%.2f km/h), hunting frequency %.4f Hz\n", lin.v_cr,
                    lin.v_cr * 3.6, lin.frequency_hz);
      else
        std::printf("  no linear critical speed in [%g, %g] m/s\n", vcr_min, vcr_max);
      if (j.contains("forced") && j["forced"]["found"].get<bool>())
        std::printf("  forced response (e_L = %g mm, e_R = %g mm): v_cr(e) = %.3f m/s\n", p.e_L * 1e3, p.e_R * 1e3,
                    j["forced"]["v_cr"].get<double>());
      if (o.nonlinear && lin.found) {
        std::printf("  Hopf bifurcation: %s; v_lim by continuation %.4f m/s", nl.cont.criticality.c_str(), nl.cont.v_lim);
        if (nl.ramp.found) std::printf(", by ramp-down %.4f m/s", nl.ramp.v_lim);
        std::printf("\n");
      }
      std::printf("  wrote %s\n", (dir / "summary.json").string().c_str());
    }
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
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  c->add_flag("--no-progress", o->no_progress, "Never show the progress bar");
  add_plot_flag(c, o->plot);  // --plot (docs/figures.md)
  c->callback([o]() {
    int code = o->plot ? plot_preflight() : 0;  // no gnuplot: say so before computing
    if (code == 0) code = stability_command(*o);
    if (code == 0 && o->plot) code = plot_after(o->out, o->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace wheelset::app
