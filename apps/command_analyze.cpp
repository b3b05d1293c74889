// `wheelset analyze DIR`: signal analysis of a run's output (DIR/timeseries.csv and
// DIR/summary.json of `wheelset run`): Welch PSD, Poincare section, phase portrait and, with
// --lyapunov, the Lyapunov exponents (Benettin) from the run's final state, which tell
// periodic, quasi-periodic and chaotic motion apart. MODEL.md section 10; docs/stability.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
#include "wheelset/results/atomic_file.hpp"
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
  bool plot = false;  // --plot (issue: figures; docs/figures.md)
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> cols;
  int index(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Table read_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(path + ": cannot open");
  Table t;
  std::string line;
  if (!std::getline(f, line)) throw std::invalid_argument(path + ": empty file");
  {
    std::stringstream ss(line);
    std::string h;
    while (std::getline(ss, h, ',')) t.header.push_back(h);
  }
  t.cols.assign(t.header.size(), {});
  long row = 1;
  while (std::getline(f, line)) {
    ++row;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::size_t k = 0;
    while (std::getline(ss, cell, ',')) {
      if (k >= t.cols.size()) throw std::invalid_argument(path + ": line " + std::to_string(row) + ": too many fields");
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) throw std::invalid_argument(path + ": line " + std::to_string(row) + ": not a number");
      t.cols[k++].push_back(v);
    }
    if (k != t.cols.size()) throw std::invalid_argument(path + ": line " + std::to_string(row) + ": too few fields");
  }
  return t;
}

int analyze_command(const AnalyzeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir(o.dir);
  const std::string out = o.out.empty() ? (dir / "analysis").string() : o.out;
  Table tab;
  nlohmann::json summary;
  Parameters p;
  double speed = 0.0;
  State x_final = State::Zero();
  std::vector<std::string> columns;
  double from = 0.0, lyap_duration = 0.0;
  try {
    from = parse_value(o.from, "time", "--from");
    lyap_duration = parse_value(o.lyap_duration, "time", "--lyap-duration");
    if (!(lyap_duration > 0.0)) throw std::invalid_argument("--lyap-duration: must be > 0");
    tab = read_csv((dir / "timeseries.csv").string());
    {
      std::ifstream f(dir / "summary.json");
      if (!f) throw std::invalid_argument((dir / "summary.json").string() + ": cannot open");
      summary = nlohmann::json::parse(f);
    }
    const auto& par = summary.at("parameters");
    for (const ParameterInfo& info : parameter_table())
      if (par.contains(std::string(info.name))) set_parameter(p, info.name, par.at(std::string(info.name)).get<double>());
    validate(p);
    speed = summary.at("speed").get<double>();
    for (int k = 0; k < state_size; ++k) {
      const auto& v = summary.at("final_state").at(std::string(state_names[k]));
      x_final[k] = v.is_null() ? 0.0 : v.get<double>();
    }
    if (tab.index("t") < 0) throw std::invalid_argument("timeseries.csv: no column 't'");
    for (int k = 0; k < state_size; ++k)
      if (tab.index(std::string(state_names[k])) < 0)
        throw std::invalid_argument("timeseries.csv: no column '" + std::string(state_names[k]) + "'");
    std::stringstream ss(o.columns);
    std::string c;
    while (std::getline(ss, c, ','))
      if (!c.empty()) {
        if (tab.index(c) < 0) throw std::invalid_argument("--columns: timeseries.csv has no column '" + c + "'");
        columns.push_back(c);
      }
    if (o.nperseg < 8) throw std::invalid_argument("--nperseg: must be >= 8");
    io::prepare_output_directory(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  try {
    const auto& tcol = tab.cols[tab.index("t")];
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
      const auto& col = tab.cols[tab.index(c)];
      spectra.push_back(welch_psd(std::vector<double>(col.begin() + static_cast<long>(i0), col.end()), wo));
      j["psd"][c] = {{"peak_frequency_hz", peak_frequency(spectra.back())}, {"segments", spectra.back().segments}};
    }
    std::string psd = "frequency_hz";
    for (const auto& c : columns) (psd += ",psd_") += c;
    psd += "\n";
    for (std::size_t b = 0; !spectra.empty() && b < spectra[0].frequency.size(); ++b) {
      psd += fmt(spectra[0].frequency[b]);
      for (const auto& sp : spectra) psd += cf(sp.density[b]);
      psd += "\n";
    }
    // Poincare section and phase portrait
    std::vector<double> tt(tcol.begin() + static_cast<long>(i0), tcol.end());
    std::vector<State> xs(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < state_size; ++k) xs[i][k] = tab.cols[tab.index(std::string(state_names[k]))][i0 + i];
    const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
    const Model m = make_model(p, speed);
    const auto sec = forced ? stroboscopic_section(tt, xs, rotation_period(m), from) : plane_section(tt, xs, from);
    std::string pc = "section,t";
    for (int k = 0; k < state_size; ++k) (pc += ',') += state_names[k];
    pc += "\n";
    for (const auto& q : sec) {
      pc += std::string(forced ? "stroboscopic" : "ydot0") + cf(q.t);
      for (int k = 0; k < state_size; ++k) pc += cf(q.x[k]);
      pc += "\n";
    }
    j["poincare"] = {{"section", forced ? "stroboscopic at the rotation period" : "ydot = 0, y > 0"},
                     {"points", sec.size()},
                     {"spread_y", section_spread_y(sec)}};
    std::string ph = "t,y,ydot,psi,psidot,x,xdot\n";
    for (std::size_t i = 0; i < n; ++i)
      ph += fmt(tt[i]) + cf(xs[i][Y]) + cf(xs[i][YDOT]) + cf(xs[i][PSI]) + "," +
            fmt(xs[i][PSIDOT]) + cf(xs[i][X]) + cf(xs[i][XDOT]) + "\n";
    std::string ly;
    if (o.lyapunov) {
      LyapunovOptions lo;
      lo.duration = lyap_duration;
      lo.transient = 0.0;  // the run's final state is already on its attractor
      const LyapunovResult lr = lyapunov_exponents(m, x_final, lo, forced);
      j["lyapunov"] = {{"ok", lr.ok}, {"spectrum", lr.spectrum}, {"largest", lr.largest}, {"motion", lr.motion},
                       {"duration", lo.duration}, {"zero_tol", lo.zero_tol}};
      ly = "t,largest_exponent\n";
      for (const auto& [t, l] : lr.history) ly += fmt(t) + cf(l) + "\n";
    }
    const fs::path od(out);
    io::write_file_atomically((od / "psd.csv").string(), psd);
    io::write_file_atomically((od / "poincare.csv").string(), pc);
    io::write_file_atomically((od / "phase_portrait.csv").string(), ph);
    if (!ly.empty()) io::write_file_atomically((od / "lyapunov.csv").string(), ly);
    io::write_file_atomically((od / "analysis.json").string(), j.dump(2) + "\n");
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
      "Signal analysis of a `wheelset run` output directory (MODEL.md section 10, docs/stability.md):\n"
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
  add_plot_flag(c, o->plot);  // --plot (issue: figures; docs/figures.md)
  c->callback([o]() {
    int code = o->plot ? plot_preflight() : 0;  // no gnuplot: say so before computing
    if (code == 0) code = analyze_command(*o);
    if (code == 0 && o->plot) code = plot_after((o->out.empty() ? (std::filesystem::path(o->dir) / "analysis").string() : o->out), o->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace wheelset::app
