// Figures of a run (timeseries.csv + summary.json, on an irregular track irregularity_psd.csv)
// and of its signal analysis (analyze:
// psd.csv, phase_portrait.csv, poincare.csv, lyapunov.csv). Only what the files hold is drawn: the
// spectra and Poincare sections are computed by `wheelset analyze`, never here.

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/results/analysis_csv.hpp"
#include "wheelset/results/irregularity_psd_csv.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/results/timeseries_csv.hpp"

namespace wheelset::figures::plot {

namespace {

// spectra: (signal column name in the CSV, density); units chosen from the name
void plot_psd_figure(Plotter& plotter, const std::string& title, const std::vector<double>& f,
                     const std::vector<std::pair<std::string, std::vector<double>>>& spectra,
                     const std::string& note) {
  FigureData d{"psd.csv", {"Welch PSD (Hann, 50 % overlap, one-sided, density): docs/model.md §10.5", note},
               {"frequency_Hz"}, {}};
  for (const auto& s : spectra) d.columns.push_back(s.first);
  for (std::size_t i = 1; i < f.size(); ++i) {  // DC excluded: a log axis
    std::vector<double> r{f[i]};
    for (const auto& s : spectra) r.push_back(s.second[i] > 0.0 ? s.second[i] : nan);
    d.rows.push_back(r);
  }
  Figure fig{"psd", "psd", title, "", {}, 1000, 300 + 260 * static_cast<int>(spectra.size())};
  std::string names;
  for (std::size_t k = 0; k < spectra.size(); ++k) {
    const std::string& c = spectra[k].first;
    bool any = false;
    for (double v : spectra[k].second) any = any || v > 0.0;
    if (!any) continue;
    std::string unit = "[m^2/Hz]", what = c;
    if (c == "psd_y") unit = "[m^2/Hz]", what = "lateral displacement y";
    else if (c == "psd_yddot") unit = "[(m/s^2)^2/Hz]", what = "lateral acceleration";
    else if (c == "psd_psi") unit = "[rad^2/Hz]", what = "yaw angle psi";
    else if (c == "psd_x") unit = "[m^2/Hz]", what = "longitudinal displacement x";
    FigurePanel p;
    p.title = "PSD of " + what;
    p.x = {"frequency [Hz]", false};
    p.y = {"PSD " + unit, true};
    p.series.push_back(data_series("psd.csv", col("frequency_Hz") + ":" + col(c), "lines lw 1.5 lc rgb " + c_blue, ""));
    fig.panels.push_back(p);
    names += (names.empty() ? "" : ", ") + what;
  }
  if (fig.panels.empty()) {
    plotter.note("psd: every spectrum is zero; nothing to draw on a log scale; figure left out");
    return;
  }
  if (fig.panels.size() == 1) fig.panels[0].title.clear(), fig.title += " - PSD of " + names;
  fig.height = 300 + 260 * static_cast<int>(fig.panels.size());
  fig.caption = "Power spectral density (Welch) of " + names + " on a logarithmic scale. " + note;
  plotter.add(fig, {d});
}

void plot_phase(Plotter& plotter, const std::string& title, const std::vector<double>& t, const std::vector<double>& y,
                const std::vector<double>& ydot) {
  FigureData d{"phase_portrait.csv", {"phase portrait of the lateral motion (SI values scaled to mm)"},
               {"t_s", "y_mm", "ydot_mm_s", "start"}, {}};
  const std::size_t s = stride_for(t.size());
  for (std::size_t i = 0; i < t.size(); i += s) d.rows.push_back({t[i], y[i] * 1e3, ydot[i] * 1e3, i == 0 ? 1.0 : 0.0});
  Figure fig{"phase_portrait", "phase_portrait", title + " - phase portrait", "", {}, 800, 700};
  FigurePanel p = panel("", "lateral displacement y [mm]", "lateral velocity dy/dt [mm/s]");
  p.series.push_back(xy_series("phase_portrait.csv", "y_mm", "ydot_mm_s",
                                 "lines lw 1 lc rgb " + c_blue, "trajectory"));
  p.series.push_back(data_series("phase_portrait.csv", where("y_mm", "start", 1) + ":" + col("ydot_mm_s"),
                                 "points pt 7 ps 1.5 lc rgb " + c_red, "start"));
  fig.panels.push_back(p);
  fig.caption = "Phase portrait of the lateral motion (y, dy/dt) from t = " + fmtg(t.front()) + " s to " +
                fmtg(t.back()) + " s; the red dot marks the start.";
  plotter.add(fig, {d});
}

void plot_poincare(Plotter& plotter, const std::string& title, const results::RunSections& sections) {
  if (sections.points.empty()) {
    plotter.note("poincare: no section points (the motion has come to rest); figure left out");
    return;
  }
  const bool forced = sections.kind == results::SectionKind::Stroboscopic;
  FigureData d{"poincare.csv",
               {forced ? "stroboscopic section at the rotation period (docs/model.md §10.5)"
                       : "section ydot = 0, y > 0 (maxima of y; docs/model.md §10.5)"},
               {"t_s", "y_mm", "ydot_mm_s"},
               {}};
  for (const SectionPoint& q : sections.points) d.rows.push_back({q.t, q.x[Y] * 1e3, q.x[YDOT] * 1e3});
  Figure fig{"poincare", "poincare", title + " - Poincare section", "", {}, 800, 700};
  FigurePanel p = panel("", "lateral displacement y [mm]", "lateral velocity dy/dt [mm/s]");
  p.settings.push_back("set cblabel \"time t [s]\"");
  p.series.push_back(data_series("poincare.csv", col("y_mm") + ":" + col("ydot_mm_s") + ":" + col("t_s"),
                                 "points pt 7 ps 0.8 lc palette", "section points (colour: time)"));
  fig.panels.push_back(p);
  fig.caption = std::string("Poincare section, ") +
                (forced ? "stroboscopic at the wheel rotation period (forced system, e != 0)"
                        : "on the plane dy/dt = 0 with y > 0 (autonomous system, e = 0)") +
                ": " + std::to_string(sections.points.size()) +
                " points. A single point is a periodic response, a closed curve quasi-periodic motion.";
  plotter.add(fig, {d});
}

void plot_time_series(Plotter& plotter, const std::string& title, const ScenarioInfo& info, const results::TimeseriesTable& c) {
  const auto &t = c.column("t"), &y = c.column("y"), &psi = c.column("psi"), &x = c.column("x");
  const auto &yql = c.column("YQ_L"), &yqr = c.column("YQ_R"), &ydd = c.column("yddot");
  FigureData d{"time_series.csv", {"columns from timeseries.csv scaled to the units in their names"},
               {"t_s", "y_mm", "psi_mrad", "x_mm", "YQ_L", "YQ_R", "yddot_m_s2"}, {}};
  const std::size_t s = stride_for(t.size());
  if (s > 1) d.comments.push_back("thinned: every " + std::to_string(s) + "th row of timeseries.csv");
  for (std::size_t i = 0; i < t.size(); i += s)
    d.rows.push_back({t[i], y[i] * 1e3, psi[i] * 1e3, x[i] * 1e3, yql[i], yqr[i], ydd[i]});
  Figure fig{"time_series", "time_series", title, "", {}, 1000, 900};
  const double delta_mm = info.have ? info.p.delta * 1e3 : nan;
  FigurePanel a = panel("lateral displacement", "time t [s]", "y [mm]");
  a.series.push_back(xy_series("time_series.csv", "t_s", "y_mm", "lines lw 1.2 lc rgb " + c_blue, "y"));
  if (std::isfinite(delta_mm)) {
    a.series.push_back({"", fmtg(delta_mm), "lines dt 2 lc rgb " + c_grey, "flange clearance +/-" + fmtg(delta_mm) + " mm"});
    a.series.push_back({"", fmtg(-delta_mm), "lines dt 2 lc rgb " + c_grey, ""});
  }
  FigurePanel b = panel("yaw angle and longitudinal displacement", "time t [s]", "psi [mrad], x [mm]");
  b.series.push_back(xy_series("time_series.csv", "t_s", "psi_mrad", "lines lw 1.2 lc rgb " + c_orange, "psi [mrad]"));
  b.series.push_back(xy_series("time_series.csv", "t_s", "x_mm", "lines lw 1.2 lc rgb " + c_green, "x [mm]"));
  FigurePanel q = panel("derailment quotient", "time t [s]", "Y/Q [-]");
  q.series.push_back(xy_series("time_series.csv", "t_s", "YQ_L", "lines lc rgb " + c_blue, "left wheel"));
  q.series.push_back(xy_series("time_series.csv", "t_s", "YQ_R", "lines lc rgb " + c_orange, "right wheel"));
  fig.panels = {a, b, q};
  fig.caption = "Time series of the run: lateral displacement y (flange clearance dashed), yaw angle and "
                "longitudinal displacement, and the derailment quotients Y/Q of both wheels.";
  plotter.add(fig, {d});
}

// The Welch PSD of each component of the run's track beside its target spectrum
// (irregularity_psd.csv, docs/model.md §28.9), on log axes over Omega, with the wavelength
// band of the realisation marked.
void plot_irregularity_psd(Plotter& plotter, const std::string& title, const ScenarioInfo& info,
                           const IrregularityPsd& psd) {
  FigureData d{"irregularity_psd_plot.csv",
               {"irregularity_psd.csv: Welch PSD and target spectrum, m^2/(rad/m), over Omega [rad/m] (docs/model.md "
                "§28.9); zeros as nan for the log axis"},
               {"Omega"}, {}};
  for (int c = 0; c < irregularity_components; ++c) {
    d.columns.push_back(std::string(irregularity_component_names[c]) + "_psd");
    d.columns.push_back(std::string(irregularity_component_names[c]) + "_target");
  }
  for (std::size_t k = 0; k < psd.Omega.size(); ++k) {
    std::vector<double> r{psd.Omega[k]};
    for (int c = 0; c < irregularity_components; ++c) {
      r.push_back(psd.estimated[c][k] > 0.0 ? psd.estimated[c][k] : nan);
      r.push_back(psd.target[c][k] > 0.0 ? psd.target[c][k] : nan);
    }
    d.rows.push_back(r);
  }
  const char* what[irregularity_components] = {"alignment", "level", "cross level (height difference of the rails)",
                                               "gauge deviation"};
  Figure fig{"irregularity_psd", "irregularity_psd", title + " - track irregularities", "", {}, 1000, 1200};
  const IrregularitySettings& track = info.p.irregularity;
  const bool band = info.have && track.spectrum != IrregularitySpectrum::sinusoid;
  // the components' panels, each drawn when its estimate is not zero everywhere
  for (int c = 0; c < irregularity_components; ++c) {
    const std::string name(irregularity_component_names[c]);
    double largest = 0.0;
    for (double v : psd.estimated[c]) largest = std::max(largest, v);
    if (!(largest > 0.0)) continue;  // a component that is zero: nothing on a log axis
    FigurePanel p;
    p.title = what[c];
    p.x = {"spatial angular frequency Omega [rad/m]", true};
    // eight decades below the largest value: the band-limited track's leakage outside the
    // band (down to rounding, 1e-30) would flatten the band itself
    p.y = {"PSD [m^2/(rad/m)]", true, 1e-8 * largest};
    if (band)
      for (double wavelength : {track.wavelength_min, track.wavelength_max})
        p.settings.push_back("set arrow from " + fmtg(2.0 * std::numbers::pi / wavelength, 8) +
                             ", graph 0 to " + fmtg(2.0 * std::numbers::pi / wavelength, 8) +
                             ", graph 1 nohead dt 2 lc rgb " + c_grey);
    p.series.push_back(data_series(d.file, col("Omega") + ":" + col(name + "_psd"), "lines lw 1.2 lc rgb " + c_blue,
                                   "Welch estimate"));
    bool has_target = false;
    for (double v : psd.target[c]) has_target = has_target || v > 0.0;
    if (has_target)
      p.series.push_back(data_series(d.file, col("Omega") + ":" + col(name + "_target"),
                                     "lines lw 2 dt 2 lc rgb " + c_orange, "target spectrum"));
    fig.panels.push_back(p);
  }
  if (fig.panels.empty()) {
    plotter.note("irregularity_psd: every component of the track is zero; figure left out");
    return;
  }
  fig.height = 300 + 260 * static_cast<int>(fig.panels.size());
  fig.caption = "Welch PSD (Hann, 50 % overlap) of each component of the realisation in irregularity.csv, beside the "
                "spectrum it was generated from (docs/model.md §28.1; none for a measured track or the sinusoid)" +
                std::string(band ? "; the dashed grey lines bound the wavelength band " + fmtg(track.wavelength_min) +
                                       " - " + fmtg(track.wavelength_max) + " m"
                                 : "") +
                ".";
  plotter.add(fig, {d});
}

}  // namespace

void plot_run(Plotter& plotter, const fs::path& dir) {
  const ScenarioInfo info = read_scenario_info(dir / "summary.json");
  const std::string title = title_of(info, "run");
  const results::TimeseriesTable c = results::read_timeseries_csv((dir / "timeseries.csv").string());
  const auto &t = c.column("t"), &y = c.column("y"), &ydot = c.column("ydot");
  if (t.size() < 2) {
    plotter.error((dir / "timeseries.csv").string() + ": fewer than 2 rows; nothing to plot");
    return;
  }
  plot_time_series(plotter, title, info, c);
  plot_phase(plotter, title, t, y, ydot);
  if (file_present(dir / "irregularity_psd.csv"))
    plot_irregularity_psd(plotter, title, info, results::read_irregularity_psd_csv((dir / "irregularity_psd.csv").string()));
  if (!file_present(dir / "analysis" / "analysis.json"))
    plotter.note("poincare, psd: computed by `wheelset analyze " + dir.string() + "` (figures in its analysis/)");
}

// The running estimate of the largest exponent (lyapunov.csv) and the spectrum at the end
// of the averaging (analysis.json, "lyapunov"), docs/stability.md §6.
void plot_lyapunov(Plotter& plotter, const std::string& title, const fs::path& dir) {
  const std::vector<std::pair<double, double>> history = results::read_lyapunov_csv((dir / "lyapunov.csv").string());
  if (history.size() < 2) return;
  FigureData h{"lyapunov_history.csv", {"running estimate of the largest Lyapunov exponent [1/s], as lyapunov.csv"},
               {"t_s", "largest_1_s"}, {}};
  for (const auto& [t, l] : history) h.rows.push_back({t, l});
  Figure fig{"lyapunov", "lyapunov", title + " - Lyapunov exponents", "", {}, 1000, 820};
  FigurePanel a = panel("largest exponent over the averaging time", "time t [s]", "largest Lyapunov exponent [1/s]");
  a.settings = {"set key top right opaque box", "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 3 lc rgb " + c_grey};
  a.series.push_back(xy_series("lyapunov_history.csv", "t_s", "largest_1_s", "lines lw 2 lc rgb " + c_blue, "running estimate"));
  fig.panels.push_back(a);
  std::vector<FigureData> data{h};
  const nlohmann::json j = read_optional_json_object(dir / "analysis.json");
  std::string motion;
  if (j.is_object() && j.contains("lyapunov") && j["lyapunov"].is_object() && j["lyapunov"].contains("spectrum") &&
      j["lyapunov"]["spectrum"].is_array()) {
    FigureData sp{"lyapunov_spectrum.csv", {"Lyapunov spectrum at the end of the averaging [1/s], as analysis.json"},
                  {"index", "exponent_1_s"}, {}};
    const nlohmann::json& e = j["lyapunov"]["spectrum"];
    for (std::size_t k = 0; k < e.size(); ++k)
      if (e[k].is_number()) sp.rows.push_back({double(k + 1), e[k].get<double>()});
    if (j["lyapunov"].contains("motion") && j["lyapunov"]["motion"].is_string()) motion = j["lyapunov"]["motion"].get<std::string>();
    FigurePanel b = panel("spectrum" + (motion.empty() ? std::string() : " (motion: " + motion + ")"),
                          "exponent index (decreasing) [-]", "Lyapunov exponent [1/s]");
    b.x.min = 0.5;
    b.x.max = double(sp.rows.size()) + 0.5;
    b.settings = {"unset key", "set boxwidth 0.6", "set style fill solid 0.8 noborder", "set xtics 1",
                  "set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb " + c_grey};
    b.series.push_back(xy_series("lyapunov_spectrum.csv", "index", "exponent_1_s", "boxes lc rgb " + c_orange, ""));
    fig.panels.push_back(b);
    data.push_back(sp);
  }
  fig.caption = "Lyapunov exponents of the motion from the run's final state (Benettin's method with QR "
                "re-orthonormalisation, docs/stability.md §6): the running estimate of the largest exponent over the "
                "averaging time and, below, the whole spectrum at its end. A positive largest exponent means chaos; "
                "zero (to its convergence) a periodic motion.";
  plotter.add(fig, data);
}

void plot_analyze(Plotter& plotter, const fs::path& dir) {
  const ScenarioInfo info = read_scenario_info(dir / ".." / "summary.json");
  const std::string title = title_of(info, "analyze");
  if (file_present(dir / "psd.csv")) {
    const results::PsdTable c = results::read_psd_csv((dir / "psd.csv").string());
    if (!c.density.empty()) plot_psd_figure(plotter, title, c.frequency_hz, c.density, "Computed by wheelset analyze.");
  }
  if (file_present(dir / "phase_portrait.csv")) {
    const results::PhasePortrait c = results::read_phase_portrait_csv((dir / "phase_portrait.csv").string());
    if (c.t.size() >= 2)
      plot_phase(plotter, title, c.t, pick(c.x, [](const State& x) { return x[Y]; }),
                 pick(c.x, [](const State& x) { return x[YDOT]; }));
  }
  if (file_present(dir / "poincare.csv") && !results::is_sweep_sections_csv((dir / "poincare.csv").string()))
    plot_poincare(plotter, title, results::read_run_sections_csv((dir / "poincare.csv").string()));
  if (file_present(dir / "lyapunov.csv")) plot_lyapunov(plotter, title, dir);
}

}  // namespace wheelset::figures::plot
