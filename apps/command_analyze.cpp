// `wheelset analyze DIR`: signal analysis of a run's output (DIR/timeseries.csv and
// DIR/summary.json of `wheelset run`): Welch PSD, Poincare section, phase portrait and, with
// --lyapunov, the Lyapunov exponents (Benettin) from the run's final state, which tell
// periodic, quasi-periodic and chaotic motion apart. docs/model.md §10; docs/stability.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "plot_after.hpp"
#include "stability_cli.hpp"
#include "wheelset/analysis/lyapunov.hpp"
#include "wheelset/analysis/poincare.hpp"
#include "wheelset/analysis/psd.hpp"
#include "wheelset/results/analysis_csv.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::app {

namespace {

struct AnalyzeOptions {
  std::string dir;
  std::string out;            // default DIR/analysis
  std::string from = "0 s";   // analyse t >= from
  int nperseg = 1024;
  std::string columns = "y,psi,x";
  bool lyapunov = false;
  std::string lyap_duration = "50 s";
  bool quiet = false;
  bool plot = false;  // --plot (docs/figures.md)
};

int analyze_command(const AnalyzeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir(o.dir);
  const std::string out = o.out.empty() ? (dir / "analysis").string() : o.out;
  results::TimeseriesTable tab;
  Parameters p;
  double speed = 0.0;
  State x_final = State::Zero();
  std::vector<std::string> columns;
  double from = 0.0, lyap_duration = 0.0;
  try {
    from = parse_value(o.from, "time", "--from");
    lyap_duration = parse_value(o.lyap_duration, "time", "--lyap-duration");
    if (!(lyap_duration > 0.0)) throw std::invalid_argument("--lyap-duration: must be > 0");
    tab = results::read_timeseries_csv((dir / "timeseries.csv").string());
    const results::RunSummaryFile summary = results::read_summary_json((dir / "summary.json").string());
    p = summary.scenario.parameters;
    validate(p);
    speed = summary.scenario.speed;
    // a non-finite final state (a blown-up run) starts the exponents from rest
    for (int k = 0; k < state_size; ++k)
      x_final[k] = std::isfinite(summary.summary.final_state[k]) ? summary.summary.final_state[k] : 0.0;
    std::stringstream ss(o.columns);
    std::string c;
    while (std::getline(ss, c, ','))
      if (!c.empty()) {
        if (!tab.has(c)) throw std::invalid_argument("--columns: timeseries.csv has no column '" + c + "'");
        columns.push_back(c);
      }
    if (o.nperseg < 8) throw std::invalid_argument("--nperseg: must be >= 8");
    io::prepare_output_directory(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  try {
    const auto& tcol = tab.column("t");
    std::size_t i0 = 0;
    while (i0 < tcol.size() && tcol[i0] < from) ++i0;
    const std::size_t n = tcol.size() - i0;
    if (n < 8) throw std::invalid_argument("fewer than 8 samples at t >= --from");
    const double dt = (tcol.back() - tcol[i0]) / double(n - 1);
    for (std::size_t i = i0 + 1; i < tcol.size(); ++i)
      if (std::abs((tcol[i] - tcol[i - 1]) - dt) > 1e-6 * dt)
        throw std::invalid_argument("timeseries.csv: samples are not uniformly spaced at t = " + fmt(tcol[i]));
    // PSD
    WelchOptions wo;
    wo.fs = 1.0 / dt;
    wo.nperseg = o.nperseg;
    nlohmann::ordered_json j;
    j["wheelset_version"] = WHEELSET_VERSION;
    j["run"] = o.dir;
    j["from"] = from;
    j["samples"] = n;
    j["sampling_frequency_hz"] = wo.fs;
    std::vector<Spectrum> spectra;
    for (const auto& c : columns) {
      const auto& col = tab.column(c);
      spectra.push_back(welch_psd(std::vector<double>(col.begin() + static_cast<long>(i0), col.end()), wo));
      j["psd"][c] = {{"peak_frequency_hz", peak_frequency(spectra.back())}, {"segments", spectra.back().segments}};
    }
    results::PsdTable psd;
    if (!spectra.empty()) psd.frequency_hz = spectra[0].frequency;
    for (std::size_t c = 0; c < columns.size(); ++c) psd.density.emplace_back("psd_" + columns[c], spectra[c].density);
    // Poincare section and phase portrait
    std::vector<double> tt(tcol.begin() + static_cast<long>(i0), tcol.end());
    std::vector<State> xs(n);
    for (int k = 0; k < state_size; ++k) {
      const std::vector<double>& v = tab.column(state_names[k]);
      for (std::size_t i = 0; i < n; ++i) xs[i][k] = v[i0 + i];
    }
    const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
    const Model m = make_model(p, speed);
    const auto sec = forced ? stroboscopic_section(tt, xs, rotation_period(m), from) : plane_section(tt, xs, from);
    j["poincare"] = {{"section", forced ? "stroboscopic at the rotation period" : "ydot = 0, y > 0"},
                     {"points", sec.size()},
                     {"spread_y", section_spread_y(sec)}};
    LyapunovResult lr;
    if (o.lyapunov) {
      LyapunovOptions lo;
      lo.duration = lyap_duration;
      lo.transient = 0.0;  // the run's final state is already on its attractor
      lr = lyapunov_exponents(m, x_final, lo, forced);
      j["lyapunov"] = {{"ok", lr.ok}, {"spectrum", lr.spectrum}, {"largest", lr.largest},
                       {"motion", to_string(lr.motion)}, {"duration", lo.duration}, {"zero_tol", lo.zero_tol}};
    }
    const fs::path od(out);
    results::write_psd_csv((od / "psd.csv").string(), psd);
    results::write_run_sections_csv((od / "poincare.csv").string(), {results::section_kind(forced), sec});
    results::write_phase_portrait_csv((od / "phase_portrait.csv").string(), {tt, xs});
    if (o.lyapunov) results::write_lyapunov_csv((od / "lyapunov.csv").string(), lr.history);
    io::write_json_file((od / "analysis.json").string(), j);
    if (!o.quiet) {
      std::printf("wheelset analyze: %s (%zu samples from t = %g s)\n", o.dir.c_str(), n, from);
      for (std::size_t c = 0; c < columns.size(); ++c)
        std::printf("  PSD of %-6s peak at %.4g Hz\n", columns[c].c_str(), peak_frequency(spectra[c]));
      std::printf("  Poincare section: %zu points, spread in y %.3g m\n", sec.size(), section_spread_y(sec));
      if (o.lyapunov)
        std::printf("  largest Lyapunov exponent %.4g 1/s: %s\n", j["lyapunov"]["largest"].get<double>(),
                    j["lyapunov"]["motion"].get<std::string>().c_str());
      std::printf("  wrote %s/\n", out.c_str());
    }
  } catch (const std::invalid_argument& e) {  // the data do not fit the options
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: analyze: %s\n", e.what());
    return exit_computation_failed;
  }
  return exit_ok;
}

}  // namespace

void register_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* c = app.add_subcommand(
      "analyze",
      "Signal analysis of a `wheelset run` output directory (docs/model.md §10, docs/stability.md):\n"
      "Welch PSD (psd.csv), Poincare section (poincare.csv: stroboscopic for e != 0, ydot = 0 for\n"
      "e = 0), phase portrait (phase_portrait.csv) and, with --lyapunov, the Lyapunov exponents from\n"
      "the run's final state (lyapunov.csv). Summary in analysis.json.");
  c->add_option("dir", o->dir, "Output directory of `wheelset run`")->required()->check(CLI::ExistingDirectory);
  c->add_option("--out,-o", o->out, "Where to write (default DIR/analysis)");
  c->add_option("--from", o->from, "Analyse t >= FROM (s, or with a unit: \"1 s\"; skips the transient)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_option("--nperseg", o->nperseg, "Welch segment length [samples]")->capture_default_str();
  c->add_option("--columns", o->columns, "Comma-separated columns for the PSD")->capture_default_str();
  c->add_flag("--lyapunov", o->lyapunov, "Also compute the Lyapunov exponents");
  c->add_option("--lyap-duration", o->lyap_duration, "Averaging time of the exponents (s, or with a unit)")
      ->type_name("QUANTITY")->capture_default_str();
  c->add_flag("--quiet,-q", o->quiet, "Do not print the summary");
  add_plot_flag(c, o->plot);  // --plot (docs/figures.md)
  run_command_with_figures(c, o->plot, o->quiet, [o] { return analyze_command(*o); },
                           [o] { return std::string(o->out.empty() ? (std::filesystem::path(o->dir) / "analysis").string() : o->out); });
}

}  // namespace wheelset::app
