#include "wheelset/figures/plot_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/poincare.hpp"
#include "wheelset/analysis/psd.hpp"
#include "wheelset/results/atomic_file.hpp"
#include "wheelset/results/analysis_csv.hpp"
#include "wheelset/results/bifurcation_csv.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/floquet_csv.hpp"
#include "wheelset/results/json_file.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"
#include "wheelset/results/wear_csv.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset::io {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double rad2deg = 180.0 / std::numbers::pi;
constexpr std::size_t max_plot_rows = 20000;  // time series are thinned to this many rows

// Colours (colour-blind safe Tableau/Okabe-Ito picks), used consistently: L / up / no GPE
// blue, R / down / GPE orange.
const char* c_blue = "'#1f77b4'";
const char* c_orange = "'#ff7f0e'";
const char* c_green = "'#2ca02c'";
const char* c_red = "'#d62728'";
const char* c_grey = "'#7f7f7f'";

// One column of typed rows: f(row) of each.
template <class Row, class F>
std::vector<double> pick(const std::vector<Row>& rows, F f) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const Row& r : rows) v.push_back(static_cast<double>(std::invoke(f, r)));
  return v;
}

std::string first_line(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') return line;
  return {};
}

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

json read_json(const fs::path& path) { return read_json_file(path.string()); }

double jnum(const json& j, const char* key, double fallback = nan) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<double>();
}

std::string fmtg(double v, int digits = 4) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The scenario of a result: speed [m/s], e_L, e_R [m], beta [rad] from its summary.json.
struct Info {
  bool have = false;
  std::string name;
  double speed = nan, e_L = 0.0, e_R = 0.0, beta = 0.0;
  Parameters p;
};

Info read_info(const fs::path& summary) {
  Info i;
  std::error_code ec;
  if (!fs::exists(summary, ec)) return i;
  try {
    const json j = read_json(summary);
    i.speed = jnum(j, "speed");
    if (j.contains("scenario") && j["scenario"].contains("name") && j["scenario"]["name"].is_string())
      i.name = j["scenario"]["name"].get<std::string>();
    if (j.contains("parameters")) {
      i.p = parameters_from_json(j["parameters"]);
      i.e_L = i.p.e_L;
      i.e_R = i.p.e_R;
      i.beta = i.p.beta;
    }
    i.have = true;
  } catch (const std::exception&) {
    i.have = false;
  }
  return i;
}

std::string title_of(const Info& i, const std::string& what) {
  if (!i.have) return what;
  std::string t = what + ": " + scenario_label(i.speed, i.e_L, i.e_R, i.beta);
  if (!i.name.empty() && i.name != "default") t += " (" + i.name + ")";
  return t;
}

// Builds and renders figures of one result directory, collecting errors.
class Plotter {
 public:
  Plotter(const fs::path& result_dir, const PlotOptions& o, PlotResult& out)
      : dir_(result_dir), fig_(result_dir / "figures"), o_(o), out_(out) {}

  const fs::path& fig_dir() const { return fig_; }

  void ensure_dir() {
    if (!made_) {
      prepare_output_directory(fig_.string());
      made_ = true;
    }
  }

  void add(Figure f, const std::vector<FigureData>& data) {
    try {
      ensure_dir();
      std::vector<std::string> files;
      for (const FigureData& d : data) {
        write_figure_data(fig_.string(), d);
        files.push_back(d.file);
      }
      if (o_.on_figure) o_.on_figure((fig_ / f.name).string());
      out_.figures.push_back(render_and_record(f, files, fig_.string(), false, o_.render));
    } catch (const FigureError& e) {
      if (std::string(e.what()).find("gnuplot not found") != std::string::npos) throw;
      out_.errors.push_back(e.what());
    } catch (const std::exception& e) {
      out_.errors.push_back((fig_ / f.name).string() + ": " + e.what());
    }
  }

  void error(const std::string& what) { out_.errors.push_back(what); }
  // nothing to draw is a result, not a failure (e.g. no Poincare point of a motion at rest)
  void note(const std::string& what) { out_.notes.push_back((dir_ / "figures").string() + ": " + what); }

 private:
  fs::path dir_, fig_;
  const PlotOptions& o_;
  PlotResult& out_;
  bool made_ = false;
};

FigureSeries data_series(const std::string& file, const std::string& using_spec, const std::string& style,
                         const std::string& title) {
  return FigureSeries{file, using_spec, style, title};
}

std::string col(const std::string& name) { return "\"" + name + "\""; }
// A using-column that is NaN unless column `flag` equals `value`.
std::string where(const std::string& value_col, const std::string& flag_col, double value) {
  return "(column(\"" + flag_col + "\") == " + fmtg(value, 17) + " ? column(\"" + value_col + "\") : NaN)";
}

std::string vline(double x, const std::string& label) {
  return "set arrow from " + fmtg(x, 8) + ", graph 0 to " + fmtg(x, 8) + ", graph 1 nohead dt 2 lw 1.5 lc rgb " +
         std::string(c_grey) + "; set label " + gnuplot_quote(label) + " at " + fmtg(x, 8) +
         ", graph 0.03 left rotate by 90 offset -0.7,0 textcolor rgb " + c_grey;
}

std::size_t stride_for(std::size_t n) { return n > max_plot_rows ? (n + max_plot_rows - 1) / max_plot_rows : 1; }

// ---------------------------------------------------------------- run / analyze

void plot_psd_figure(Plotter& P, const std::string& title, const std::vector<double>& f,
                     const std::vector<std::pair<std::string, std::vector<double>>>& spectra,
                     const std::string& note) {
  // spectra: (signal column name in the CSV, density); units chosen from the name
  FigureData d{"psd.csv", {"Welch PSD (Hann, 50 % overlap, one-sided, density): MODEL.md section 10", note},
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
    p.series.push_back(data_series("psd.csv", col("frequency_Hz") + ":" + col(c), "lines lw 1.5 lc rgb " + std::string(c_blue), ""));
    fig.panels.push_back(p);
    names += (names.empty() ? "" : ", ") + what;
  }
  if (fig.panels.empty()) {
    P.note("psd: every spectrum is zero; nothing to draw on a log scale; figure left out");
    return;
  }
  if (fig.panels.size() == 1) fig.panels[0].title.clear(), fig.title += " - PSD of " + names;
  fig.height = 300 + 260 * static_cast<int>(fig.panels.size());
  fig.caption = "Power spectral density (Welch) of " + names + " on a logarithmic scale. " + note;
  P.add(fig, {d});
}

void plot_phase(Plotter& P, const std::string& title, const std::vector<double>& t, const std::vector<double>& y,
                const std::vector<double>& ydot) {
  FigureData d{"phase_portrait.csv", {"phase portrait of the lateral motion (SI values scaled to mm)"},
               {"t_s", "y_mm", "ydot_mm_s", "start"}, {}};
  const std::size_t s = stride_for(t.size());
  for (std::size_t i = 0; i < t.size(); i += s) d.rows.push_back({t[i], y[i] * 1e3, ydot[i] * 1e3, i == 0 ? 1.0 : 0.0});
  Figure fig{"phase_portrait", "phase_portrait", title + " - phase portrait", "", {}, 800, 700};
  FigurePanel p;
  p.x = {"lateral displacement y [mm]"};
  p.y = {"lateral velocity dy/dt [mm/s]"};
  p.series.push_back(data_series("phase_portrait.csv", col("y_mm") + ":" + col("ydot_mm_s"),
                                 "lines lw 1 lc rgb " + std::string(c_blue), "trajectory"));
  p.series.push_back(data_series("phase_portrait.csv", where("y_mm", "start", 1) + ":" + col("ydot_mm_s"),
                                 "points pt 7 ps 1.5 lc rgb " + std::string(c_red), "start"));
  fig.panels.push_back(p);
  fig.caption = "Phase portrait of the lateral motion (y, dy/dt) from t = " + fmtg(t.front()) + " s to " +
                fmtg(t.back()) + " s; the red dot marks the start.";
  P.add(fig, {d});
}

void plot_poincare(Plotter& P, const std::string& title, const std::vector<double>& t, const std::vector<double>& y,
                   const std::vector<double>& ydot, bool forced) {
  if (t.empty()) {
    P.note("poincare: no section points (the motion has come to rest); figure left out");
    return;
  }
  FigureData d{"poincare.csv",
               {forced ? "stroboscopic section at the rotation period (MODEL.md section 10)"
                       : "section ydot = 0, y > 0 (maxima of y; MODEL.md section 10)"},
               {"t_s", "y_mm", "ydot_mm_s"},
               {}};
  for (std::size_t i = 0; i < t.size(); ++i) d.rows.push_back({t[i], y[i] * 1e3, ydot[i] * 1e3});
  Figure fig{"poincare", "poincare", title + " - Poincare section", "", {}, 800, 700};
  FigurePanel p;
  p.x = {"lateral displacement y [mm]"};
  p.y = {"lateral velocity dy/dt [mm/s]"};
  p.settings.push_back("set cblabel \"time t [s]\"");
  p.series.push_back(data_series("poincare.csv", col("y_mm") + ":" + col("ydot_mm_s") + ":" + col("t_s"),
                                 "points pt 7 ps 0.8 lc palette", "section points (colour: time)"));
  fig.panels.push_back(p);
  fig.caption = std::string("Poincare section, ") +
                (forced ? "stroboscopic at the wheel rotation period (forced system, e != 0)"
                        : "on the plane dy/dt = 0 with y > 0 (autonomous system, e = 0)") +
                ": " + std::to_string(t.size()) +
                " points. A single point is a periodic response, a closed curve quasi-periodic motion.";
  P.add(fig, {d});
}

void plot_run(Plotter& P, const fs::path& dir) {
  const Info info = read_info(dir / "summary.json");
  const std::string title = title_of(info, "run");
  const TimeseriesTable c = read_timeseries_csv((dir / "timeseries.csv").string());
  const auto t = c.column("t"), y = c.column("y"), psi = c.column("psi"), ydot = c.column("ydot");
  if (t.size() < 2) {
    P.error((dir / "timeseries.csv").string() + ": fewer than 2 rows; nothing to plot");
    return;
  }
  {
    FigureData d{"time_series.csv", {"columns from timeseries.csv scaled to the units in their names"},
                 {"t_s", "y_mm", "psi_mrad", "x_mm", "YQ_L", "YQ_R", "yddot_m_s2"}, {}};
    const auto x = c.column("x"), yql = c.column("YQ_L"), yqr = c.column("YQ_R"), ydd = c.column("yddot");
    const std::size_t s = stride_for(t.size());
    if (s > 1) d.comments.push_back("thinned: every " + std::to_string(s) + "th row of timeseries.csv");
    for (std::size_t i = 0; i < t.size(); i += s)
      d.rows.push_back({t[i], y[i] * 1e3, psi[i] * 1e3, x[i] * 1e3, yql[i], yqr[i], ydd[i]});
    Figure fig{"time_series", "time_series", title, "", {}, 1000, 900};
    const double delta_mm = info.have ? info.p.delta * 1e3 : nan;
    FigurePanel a;
    a.title = "lateral displacement";
    a.x = {"time t [s]"};
    a.y = {"y [mm]"};
    a.series.push_back(data_series("time_series.csv", col("t_s") + ":" + col("y_mm"), "lines lw 1.2 lc rgb " + std::string(c_blue), "y"));
    if (std::isfinite(delta_mm)) {
      a.series.push_back({"", fmtg(delta_mm), "lines dt 2 lc rgb " + std::string(c_grey), "flange clearance +/-" + fmtg(delta_mm) + " mm"});
      a.series.push_back({"", fmtg(-delta_mm), "lines dt 2 lc rgb " + std::string(c_grey), ""});
    }
    FigurePanel b;
    b.title = "yaw angle and longitudinal displacement";
    b.x = {"time t [s]"};
    b.y = {"psi [mrad], x [mm]"};
    b.series.push_back(data_series("time_series.csv", col("t_s") + ":" + col("psi_mrad"), "lines lw 1.2 lc rgb " + std::string(c_orange), "psi [mrad]"));
    b.series.push_back(data_series("time_series.csv", col("t_s") + ":" + col("x_mm"), "lines lw 1.2 lc rgb " + std::string(c_green), "x [mm]"));
    FigurePanel q;
    q.title = "derailment quotient";
    q.x = {"time t [s]"};
    q.y = {"Y/Q [-]"};
    q.series.push_back(data_series("time_series.csv", col("t_s") + ":" + col("YQ_L"), "lines lc rgb " + std::string(c_blue), "left wheel"));
    q.series.push_back(data_series("time_series.csv", col("t_s") + ":" + col("YQ_R"), "lines lc rgb " + std::string(c_orange), "right wheel"));
    fig.panels = {a, b, q};
    fig.caption = "Time series of the run: lateral displacement y (flange clearance dashed), yaw angle and "
                  "longitudinal displacement, and the derailment quotients Y/Q of both wheels.";
    P.add(fig, {d});
  }
  plot_phase(P, title, t, y, ydot);
  // Poincare section from the saved samples (linear interpolation, analysis/poincare.hpp)
  std::vector<State> xs(t.size());
  for (int k = 0; k < state_size; ++k) {
    const auto& v = c.column(state_names[static_cast<std::size_t>(k)]);
    for (std::size_t i = 0; i < t.size(); ++i) xs[i][k] = v[i];
  }
  const bool forced = info.e_L != 0.0 || info.e_R != 0.0;
  const double t_from = t.front() + 0.2 * (t.back() - t.front());  // skip the first 20 % (transient)
  std::vector<SectionPoint> sec;
  if (forced && info.have && info.speed > 0.0)
    sec = stroboscopic_section(t, xs, rotation_period(make_model(info.p, info.speed)), t_from);
  else
    sec = plane_section(t, xs, t_from);
  std::vector<double> st, sy, sv;
  for (const auto& q : sec) st.push_back(q.t), sy.push_back(q.x[Y]), sv.push_back(q.x[YDOT]);
  plot_poincare(P, title, st, sy, sv, forced);
  // PSD of y and of the lateral acceleration over the same part
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < t_from) ++i0;
  const std::size_t n = t.size() - i0;
  if (n >= 16) {
    const double dt = (t.back() - t[i0]) / double(n - 1);
    int nper = 8;
    while (nper * 2 <= static_cast<int>(n / 4) && nper < 4096) nper *= 2;
    WelchOptions wo;
    wo.fs = 1.0 / dt;
    wo.nperseg = nper;
    const auto& ydd = c.column("yddot");
    const Spectrum sy_ = welch_psd(std::vector<double>(y.begin() + static_cast<long>(i0), y.end()), wo);
    const Spectrum sa = welch_psd(std::vector<double>(ydd.begin() + static_cast<long>(i0), ydd.end()), wo);
    plot_psd_figure(P, title, sy_.frequency, {{"psd_y", sy_.density}, {"psd_yddot", sa.density}},
                    "From t = " + fmtg(t[i0]) + " s (first 20 % skipped), " + std::to_string(nper) +
                        " samples per segment, resolution " + fmtg(wo.fs / nper) + " Hz.");
  }
}

void plot_analyze(Plotter& P, const fs::path& dir) {
  Info info = read_info(dir / ".." / "summary.json");
  const std::string title = title_of(info, "analyze");
  if (fs::exists(dir / "psd.csv")) {
    const PsdTable c = read_psd_csv((dir / "psd.csv").string());
    if (!c.density.empty()) plot_psd_figure(P, title, c.frequency_hz, c.density, "Computed by wheelset analyze.");
  }
  if (fs::exists(dir / "phase_portrait.csv")) {
    const PhasePortrait c = read_phase_portrait_csv((dir / "phase_portrait.csv").string());
    if (c.t.size() >= 2)
      plot_phase(P, title, c.t, pick(c.x, [](const State& x) { return x[Y]; }),
                 pick(c.x, [](const State& x) { return x[YDOT]; }));
  }
  if (fs::exists(dir / "poincare.csv") && starts_with(first_line(dir / "poincare.csv"), "section,t")) {
    const RunSections c = read_run_sections_csv((dir / "poincare.csv").string());
    plot_poincare(P, title, pick(c.points, &SectionPoint::t),
                  pick(c.points, [](const SectionPoint& q) { return q.x[Y]; }),
                  pick(c.points, [](const SectionPoint& q) { return q.x[YDOT]; }), c.kind == SectionKind::Stroboscopic);
  }
}

// ---------------------------------------------------------------- stability

void plot_stability(Plotter& P, const fs::path& dir) {
  const Info info = read_info(dir / "summary.json");
  double v_cr = nan, v_cr_e = nan;
  try {
    const json j = read_json(dir / "summary.json");
    v_cr = jnum(j, "v_cr");
    if (j.contains("forced")) v_cr_e = jnum(j["forced"], "v_cr");
  } catch (const std::exception&) {
  }
  Info lin = info;
  lin.e_L = lin.e_R = 0.0;  // the root locus is that of the centred wheelset, e = 0
  const std::string title = title_of(lin, "linear stability");
  std::vector<double> v, mode, re, im;  // one entry per speed and mode, as in eigen.csv
  for (const RootLocusPoint& pt : read_eigen_csv((dir / "eigen.csv").string()))
    for (std::size_t k = 0; k < pt.modes.size(); ++k) {
      v.push_back(pt.speed), mode.push_back(double(k));
      re.push_back(pt.modes[k].lambda.real()), im.push_back(pt.modes[k].lambda.imag());
    }
  {
    FigureData d{"root_locus.csv", {"eigenvalues of the Jacobian at the centred equilibrium, e = 0 (MODEL.md section 10)"},
                 {"speed_m_s", "mode", "re_1_s", "im_1_s"}, {}};
    for (std::size_t i = 0; i < v.size(); ++i) d.rows.push_back({v[i], mode[i], re[i], im[i]});
    Figure fig{"root_locus", "root_locus", title + " - root locus", "", {}, 1000, 700};
    FigurePanel p;
    p.x = {"real part Re(lambda) [1/s]"};
    p.y = {"imaginary part Im(lambda) [1/s]"};
    p.settings = {"set cblabel \"speed v [m/s]\"", "set arrow from 0, graph 0 to 0, graph 1 nohead lw 1.5 lc rgb " + std::string(c_red)};
    p.series.push_back(data_series("root_locus.csv", col("re_1_s") + ":" + col("im_1_s") + ":" + col("speed_m_s"),
                                   "points pt 7 ps 0.7 lc palette", "eigenvalues (colour: speed)"));
    fig.panels.push_back(p);
    fig.caption = "Root locus: the eigenvalues of the linearised wheelset (e = 0) for speeds from " + fmtg(v.front()) +
                  " to " + fmtg(v.back()) + " m/s, coloured by speed; the red line is the imaginary axis" +
                  (std::isfinite(v_cr) ? ", crossed at v_cr = " + fmtg(v_cr, 5) + " m/s." : ".");
    P.add(fig, {d});
  }
  {
    std::map<double, double> mx;
    for (std::size_t i = 0; i < v.size(); ++i) {
      auto it = mx.find(v[i]);
      if (it == mx.end() || re[i] > it->second) mx[v[i]] = re[i];
    }
    FigureData d{"max_real_part.csv", {"largest real part of the eigenvalues per speed"}, {"speed_m_s", "max_re_1_s"}, {}};
    for (const auto& [s, r] : mx) d.rows.push_back({s, r});
    Figure fig{"max_real_part", "max_real_part", title + " - largest real part", "", {}, 1000, 560};
    FigurePanel p;
    p.x = {"speed v [m/s]"};
    p.y = {"largest real part max Re(lambda) [1/s]"};
    p.settings = {"set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb " + std::string(c_red)};
    if (std::isfinite(v_cr)) p.settings.push_back(vline(v_cr, "v_cr = " + fmtg(v_cr, 5) + " m/s"));
    p.series.push_back(data_series("max_real_part.csv", col("speed_m_s") + ":" + col("max_re_1_s"),
                                   "linespoints pt 7 ps 0.6 lw 1.5 lc rgb " + std::string(c_blue), "max Re(lambda)"));
    fig.panels.push_back(p);
    fig.caption = "Largest real part of the eigenvalues against speed: the centred wheelset is linearly stable "
                  "where it is negative" +
                  (std::isfinite(v_cr) ? std::string("; it crosses zero at v_cr = ") + fmtg(v_cr, 5) + " m/s (dashed)."
                                       : std::string("."));
    P.add(fig, {d});
  }
  if (fs::exists(dir / "floquet.csv")) {
    const std::vector<ForcedScanPoint> f = read_floquet_csv((dir / "floquet.csv").string());
    FigureData d{"floquet.csv", {"largest Floquet multiplier modulus of the forced periodic response"},
                 {"speed_m_s", "max_modulus", "converged"}, {}};
    const auto s = pick(f, &ForcedScanPoint::speed), m = pick(f, &ForcedScanPoint::max_modulus),
               cv = pick(f, &ForcedScanPoint::converged);
    for (std::size_t i = 0; i < s.size(); ++i) d.rows.push_back({s[i], cv[i] > 0.5 ? m[i] : nan, cv[i]});
    Figure fig{"floquet", "floquet", title_of(info, "forced response stability"), "", {}, 1000, 560};
    FigurePanel p;
    p.x = {"speed v [m/s]"};
    p.y = {"largest Floquet multiplier |mu| [-]"};
    p.settings = {"set arrow from graph 0, first 1 to graph 1, first 1 nohead lc rgb " + std::string(c_red)};
    if (std::isfinite(v_cr_e)) p.settings.push_back(vline(v_cr_e, "v_cr(e) = " + fmtg(v_cr_e, 5) + " m/s"));
    p.series.push_back(data_series("floquet.csv", col("speed_m_s") + ":" + col("max_modulus"),
                                   "linespoints pt 7 ps 0.6 lw 1.5 lc rgb " + std::string(c_blue), "max |mu|"));
    fig.panels.push_back(p);
    fig.caption = "Largest Floquet multiplier of the periodic forced response against speed; it is stable below 1 "
                  "(red line).";
    P.add(fig, {d});
  }
  if (fs::exists(dir / "branch.csv")) {
    const std::vector<BranchPoint> b = read_branch_csv((dir / "branch.csv").string());
    if (!b.empty()) {
      const auto s = pick(b, &BranchPoint::speed), a = pick(b, &BranchPoint::amplitude), st = pick(b, &BranchPoint::stable);
      FigureData d{"branch.csv", {"continuation branch of the hunting limit cycle, e = 0; NaN splits stable/unstable"},
                   {"speed_m_s", "stable_mm", "unstable_mm"}, {}};
      for (std::size_t i = 0; i < s.size(); ++i) {
        // a point where stability changes belongs to both parts, so the lines join
        const bool change = (i > 0 && st[i - 1] != st[i]) || (i + 1 < s.size() && st[i + 1] != st[i]);
        d.rows.push_back({s[i], st[i] > 0.5 || change ? a[i] * 1e3 : nan, st[i] < 0.5 || change ? a[i] * 1e3 : nan});
      }
      Figure fig{"branch", "branch", title + " - hunting limit cycle", "", {}, 1000, 600};
      FigurePanel p;
      p.x = {"speed v [m/s]"};
      p.y = {"limit cycle amplitude max y [mm]"};
      p.series.push_back(data_series("branch.csv", col("speed_m_s") + ":" + col("stable_mm"),
                                     "lines lw 2.5 lc rgb " + std::string(c_blue), "stable cycle"));
      p.series.push_back(data_series("branch.csv", col("speed_m_s") + ":" + col("unstable_mm"),
                                     "lines lw 2 dt 2 lc rgb " + std::string(c_red), "unstable cycle"));
      fig.panels.push_back(p);
      fig.caption = "Continuation of the hunting limit cycle from the Hopf point: amplitude against speed, stable "
                    "(solid) and unstable (dashed) parts.";
      P.add(fig, {d});
    }
  }
}

}  // namespace

// ---------------------------------------------------------------- bifurcation

std::string vertical_marker(double x, const std::string& label) { return vline(x, label); }

void add_bifurcation_series(FigurePanel& p, const std::string& file_prefix, const std::string& legend_suffix,
                            bool with_branch) {
  const std::string ext = file_prefix + "_extrema.csv", sec = file_prefix + "_sections.csv",
                    br = file_prefix + "_branch.csv";
  p.series.push_back(data_series(sec, col("speed_m_s") + ":" + col("y_up_mm"), "points pt 7 ps 0.3 lc rgb " + std::string(c_blue), ""));
  p.series.push_back(data_series(sec, col("speed_m_s") + ":" + col("y_down_mm"), "points pt 7 ps 0.3 lc rgb " + std::string(c_orange), ""));
  p.series.push_back(data_series(ext, col("speed_m_s") + ":" + col("up_max_y_mm"), "points pt 7 ps 1.1 lc rgb " + std::string(c_blue),
                                 "sweep up, max |y|" + legend_suffix));
  p.series.push_back(data_series(ext, col("speed_m_s") + ":" + col("down_max_y_mm"), "points pt 6 ps 1.6 lw 1.5 lc rgb " + std::string(c_orange),
                                 "sweep down, max |y|" + legend_suffix));
  if (with_branch) {
    p.series.push_back(data_series(br, col("speed_m_s") + ":" + col("stable_mm"), "lines lw 2.5 lc rgb " + std::string(c_green),
                                   "stable limit cycle (continuation)"));
    p.series.push_back(data_series(br, col("speed_m_s") + ":" + col("unstable_mm"), "lines lw 2 dt 2 lc rgb " + std::string(c_red),
                                   "unstable limit cycle (continuation)"));
  }
}

// Writes <prefix>_extrema.csv, <prefix>_sections.csv [, <prefix>_branch.csv] from a
// bifurcation result directory; returns the data tables and whether there is a branch.
std::vector<FigureData> bifurcation_figure_data(const std::string& result_dir, const std::string& prefix,
                                                bool& with_branch) {
  const fs::path dir(result_dir);
  const std::vector<SweepRow> c = read_bifurcation_csv((dir / "bifurcation.csv").string());
  const auto s = pick(c, &SweepRow::speed), a = pick(c, &SweepRow::max_abs_y);
  std::vector<std::string> dirn;
  for (const SweepRow& r : c) dirn.push_back(r.down ? "down" : "up");
  FigureData ext{prefix + "_extrema.csv", {"max |y| of the attractor reached at each speed, by sweep direction"},
                 {"speed_m_s", "up_max_y_mm", "down_max_y_mm"}, {}};
  for (std::size_t i = 0; i < s.size(); ++i)
    ext.rows.push_back({s[i], dirn[i] == "up" ? a[i] * 1e3 : nan, dirn[i] == "down" ? a[i] * 1e3 : nan});
  FigureData sec{prefix + "_sections.csv", {"lateral displacement y of the Poincare section points, by sweep direction"},
                 {"speed_m_s", "y_up_mm", "y_down_mm"}, {}};
  if (fs::exists(dir / "poincare.csv")) {
    if (starts_with(first_line(dir / "poincare.csv"), "direction,")) {
      // at most 200 points per speed and direction keep the file small
      std::map<std::pair<bool, double>, int> count;
      for (const SweepSectionRow& q : read_sweep_sections_csv((dir / "poincare.csv").string())) {
        if (++count[{q.down, q.speed}] > 200) continue;
        const double y = q.point.x[Y] * 1e3;
        sec.rows.push_back({q.speed, q.down ? nan : y, q.down ? y : nan});
      }
    }
  }
  if (sec.rows.empty()) sec.rows.push_back({nan, nan, nan});
  std::vector<FigureData> out{ext, sec};
  with_branch = false;
  if (fs::exists(dir / "branch.csv")) {
    const std::vector<BranchPoint> b = read_branch_csv((dir / "branch.csv").string());
    if (!b.empty()) {
      const auto bs = pick(b, &BranchPoint::speed), ba = pick(b, &BranchPoint::amplitude),
                 st = pick(b, &BranchPoint::stable);
      FigureData br{prefix + "_branch.csv", {"continuation branch of the hunting cycle; NaN splits stable/unstable"},
                    {"speed_m_s", "stable_mm", "unstable_mm"}, {}};
      for (std::size_t i = 0; i < bs.size(); ++i) {
        const bool change = (i > 0 && st[i - 1] != st[i]) || (i + 1 < bs.size() && st[i + 1] != st[i]);
        br.rows.push_back({bs[i], st[i] > 0.5 || change ? ba[i] * 1e3 : nan, st[i] < 0.5 || change ? ba[i] * 1e3 : nan});
      }
      // a branch that is all stable or all unstable still needs both columns to hold a number somewhere
      out.push_back(br);
      with_branch = true;
    }
  }
  return out;
}

namespace {

// Dashed speed markers listed in a result's summary.json as "marks": [{"speed", "label"}]
// (the paper study adds v_cr and v_lim to its map and bifurcation results).
std::vector<std::string> speed_marks(const fs::path& summary) {
  std::vector<std::string> v;
  try {
    for (const SpeedMark& m : read_speed_marks(read_json(summary))) v.push_back(vline(m.speed, m.label));
  } catch (const std::exception&) {
  }
  return v;
}

void plot_bifurcation(Plotter& P, const fs::path& dir) {
  const Info info = read_info(dir / "summary.json");
  Info ttl = info;
  std::string section = "Poincare";
  try {
    const json j = read_json(dir / "summary.json");
    if (j.contains("section") && j["section"].is_string()) section = j["section"].get<std::string>();
    // bifurcation's summary.json holds no parameters; the scenario file may be alongside
  } catch (const std::exception&) {
  }
  bool br = false;
  auto data = bifurcation_figure_data(dir.string(), "bifurcation", br);
  Figure fig{"bifurcation", "bifurcation", title_of(ttl, "bifurcation diagram"), "", {}, 1000, 650};
  FigurePanel p;
  p.x = {"speed v [m/s]"};
  p.y = {"lateral displacement y [mm]"};
  p.settings = speed_marks(dir / "summary.json");
  p.settings.insert(p.settings.begin(), "set key top left opaque box");
  add_bifurcation_series(p, "bifurcation", "", br);
  fig.panels.push_back(p);
  fig.caption = "Bifurcation diagram: max |y| of the attractor at each speed for the sweep up from rest (filled, blue) "
                "and down from a hunting state (open, orange), with the Poincare section points (" + section +
                ", small dots)" + (br ? " and the continuation branch, stable solid, unstable dashed." : ".");
  P.add(fig, data);
}

// ---------------------------------------------------------------- map

struct MapClass {
  const char* name;
  const char* colour;
  const char* legend;
};
const MapClass map_classes[] = {
    {"stable", "'#2ca02c'", "stable (no flange contact)"},
    {"forced_flange", "'#ffbf00'", "forced response with flange contact"},
    {"bistable", "'#1f77b4'", "bistable (hunting from a disturbed state)"},
    {"hunting", "'#d62728'", "hunting from rest"},
    {"derailed", "'#000000'", "derailed / blow-up"},
};

// Writes the map figure of map.csv + gpe_limit.csv in dir; extra settings (v_cr lines) may be added.
void plot_map(Plotter& P, const fs::path& dir, const std::vector<std::string>& extra = {}) {
  const std::vector<MapPoint> c = read_map_csv((dir / "map.csv").string());
  const auto s = pick(c, &MapPoint::speed), g = pick(c, &MapPoint::gpe), beta = pick(c, &MapPoint::beta);
  std::vector<std::string> cls;
  for (const MapPoint& q : c) cls.push_back(q.cls);
  const auto fy = pick(c, &MapPoint::flag_YQ), fs_ = pick(c, &MapPoint::flag_SumY), fl = pick(c, &MapPoint::flag_lift);
  std::vector<double> us(s), ug(g);
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());
  std::sort(ug.begin(), ug.end());
  ug.erase(std::unique(ug.begin(), ug.end()), ug.end());
  // half cell widths: half the distance to the neighbours (any grid spacing)
  auto half = [](const std::vector<double>& u, double x) {
    const auto it = std::lower_bound(u.begin(), u.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - u.begin());
    if (u.size() < 2) return 0.5;
    const double lo = k > 0 ? x - u[k - 1] : u[1] - u[0];
    const double hi = k + 1 < u.size() ? u[k + 1] - x : u[k] - u[k - 1];
    return 0.5 * std::min(lo, hi);
  };
  FigureData d{"stability_map.csv", {"class codes: 0 stable, 1 forced_flange, 2 bistable, 3 hunting, 4 derailed; "
                                     "flag: Y/Q > 0.8, SumY > 10 kN + 2 N0/3 or wheel lift (MODEL.md section 10)"},
               {"speed_m_s", "gpe_mm", "half_dv", "half_de", "class", "flag"}, {}};
  std::vector<bool> present(5, false);
  for (std::size_t i = 0; i < s.size(); ++i) {
    int k = 4;
    for (int m = 0; m < 5; ++m)
      if (cls[i] == map_classes[m].name) k = m;
    present[static_cast<std::size_t>(k)] = true;
    const bool flag = fy[i] > 0.5 || fs_[i] > 0.5 || fl[i] > 0.5;
    d.rows.push_back({s[i], g[i] * 1e3, half(us, s[i]), half(ug, g[i]) * 1e3, double(k), flag ? 1.0 : 0.0});
  }
  FigureData lim{"stability_map_gpe_limit.csv", {"largest admissible GPE per speed (gpe_limit.csv); NaN: none admissible"},
                 {"speed_m_s", "gpe_limit_mm"}, {}};
  if (fs::exists(dir / "gpe_limit.csv")) {
    const std::vector<GpeLimit> l = read_gpe_limit_csv((dir / "gpe_limit.csv").string());
    const auto ls = pick(l, &GpeLimit::speed), lg = pick(l, &GpeLimit::gpe_limit), any = pick(l, &GpeLimit::any);
    for (std::size_t i = 0; i < ls.size(); ++i) lim.rows.push_back({ls[i], any[i] > 0.5 ? lg[i] * 1e3 : nan});
  }
  if (lim.rows.empty()) lim.rows.push_back({nan, nan});
  const double b = beta.empty() ? 0.0 : beta.front();
  Figure fig{"stability_map", "stability_map",
             "stability map over speed and GPE (e_L = e_R), beta = " + fmtg(b * rad2deg) + " deg", "", {}, 1100, 700};
  FigurePanel p;
  p.x = {"speed v [m/s]"};
  p.y = {"gravity point eccentricity e [mm]"};
  p.settings = {"set key outside right top vertical opaque box", "unset grid"};
  if (!us.empty() && !ug.empty()) {
    p.x.min = us.front() - half(us, us.front()), p.x.max = us.back() + half(us, us.back());
    p.y.min = (ug.front() - half(ug, ug.front())) * 1e3, p.y.max = (ug.back() + half(ug, ug.back())) * 1e3;
  }
  for (const std::string& e : extra) p.settings.push_back(e);
  for (const std::string& e : speed_marks(dir / "summary.json")) p.settings.push_back(e);
  for (int m = 0; m < 5; ++m) {
    if (!present[static_cast<std::size_t>(m)]) continue;
    p.series.push_back(data_series("stability_map.csv",
                                   col("speed_m_s") + ":" + where("gpe_mm", "class", m) + ":" + col("half_dv") + ":" +
                                       col("half_de"),
                                   std::string("boxxyerror fs solid 0.85 noborder lc rgb ") + map_classes[m].colour,
                                   map_classes[m].legend));
  }
  p.series.push_back(data_series("stability_map.csv", col("speed_m_s") + ":" + where("gpe_mm", "flag", 1),
                                 "points pt 2 ps 0.8 lc rgb '#000000'", "safety flag (Y/Q, SumY or lift)"));
  p.series.push_back(data_series("stability_map_gpe_limit.csv", col("speed_m_s") + ":" + col("gpe_limit_mm"),
                                 "linespoints pt 5 ps 0.8 lw 2.5 lc rgb '#000000'", "GPE limit (largest admissible e)"));
  fig.panels.push_back(p);
  fig.caption = "Stability map: each cell is one (speed, GPE) point classified from a run from rest and one from a "
                "hunting state; crosses mark safety-limit flags; the black line is the GPE limit, the largest "
                "eccentricity with no instability, no flange contact and no flag at that speed.";
  P.add(fig, {d, lim});
}

// ---------------------------------------------------------------- wear

struct WorkUnit {
  double scale;
  const char* name;
};
WorkUnit work_unit(double max_abs) {
  if (max_abs >= 1.0) return {1.0, "J"};
  if (max_abs >= 1e-3) return {1e3, "mJ"};
  return {1e6, "uJ"};
}

void plot_wear(Plotter& P, const fs::path& dir) {
  const Info info = read_info(dir / "summary.json");
  const std::string title = title_of(info, "wear");
  if (fs::exists(dir / "frictional_work.csv")) {
    const std::vector<FrictionalWorkRow> c = read_frictional_work_csv((dir / "frictional_work.csv").string());
    if (!c.empty()) {
      using W = FrictionalWorkRow;
      const auto seg = pick(c, &W::segment), sig = pick(c, &W::sigma_deg), wl = pick(c, &W::W_L), wr = pick(c, &W::W_R),
                 step = pick(c, &W::step), dist = pick(c, &W::distance_km);
      double mx = 0.0;
      for (std::size_t i = 0; i < wl.size(); ++i) mx = std::max({mx, std::abs(wl[i]), std::abs(wr[i])});
      const WorkUnit u = work_unit(mx);
      std::vector<double> steps(step);
      std::sort(steps.begin(), steps.end());
      steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
      FigureData d{"frictional_work.csv", {std::string("frictional work per segment per revolution [") + u.name +
                                           "], averaged over n_rev revolutions (MODEL.md section 8, paper eqs. 20-22)"},
                   {"segment", "sigma_deg", "W_L", "W_R", "step", "distance_km"}, {}};
      for (std::size_t i = 0; i < seg.size(); ++i)
        d.rows.push_back({seg[i], sig[i], wl[i] * u.scale, wr[i] * u.scale, step[i], dist[i]});
      const int n_seg = static_cast<int>(*std::max_element(seg.begin(), seg.end())) + 1;
      Figure bars{"work_bars", "work_bars", title + " - frictional work per segment", "", {}, 1100,
                  300 + 300 * static_cast<int>(steps.size())};
      Figure polar{"work_polar", "work_polar", title, "", {}, 800, 920};
      FigureData closed{"work_polar.csv", {std::string("as frictional_work.csv, first step, closed (360 deg repeats 0) [") + u.name + "]"},
                        {"sigma_deg", "W_L", "W_R"}, {}};
      for (double stp : steps) {
        double dk = 0.0;
        for (std::size_t i = 0; i < seg.size(); ++i)
          if (step[i] == stp) dk = dist[i];
        FigurePanel p;
        p.title = "wear step " + fmtg(stp) + " (simulated at " + fmtg(dk) + " km)";
        p.x = {"segment k (" + std::to_string(n_seg) + " around the circumference) [-]", false, -0.5, n_seg - 0.5};
        p.y = {std::string("frictional work per revolution [") + u.name + "]", false, 0.0};
        p.settings = {"set boxwidth 0.4", "set style fill solid 0.8 noborder"};
        p.series.push_back(data_series("frictional_work.csv",
                                       "(column(\"segment\") - 0.2):" + where("W_L", "step", stp), "boxes lc rgb " + std::string(c_blue), "left wheel"));
        p.series.push_back(data_series("frictional_work.csv",
                                       "(column(\"segment\") + 0.2):" + where("W_R", "step", stp), "boxes lc rgb " + std::string(c_orange), "right wheel"));
        bars.panels.push_back(p);
      }
      for (std::size_t i = 0; i < seg.size(); ++i)
        if (step[i] == steps.front()) closed.rows.push_back({sig[i], wl[i] * u.scale, wr[i] * u.scale});
      if (!closed.rows.empty()) {
        auto first = closed.rows.front();
        first[0] += 360.0;
        closed.rows.push_back(first);
      }
      bars.caption = "Frictional work per segment per wheel revolution (paper Fig. 8), left and right wheel side by "
                     "side, for the first" + std::string(steps.size() > 1 ? " and the last" : "") + " wear step.";
      P.add(bars, {d});
      FigurePanel q;
      q.title = "frictional work per revolution around the wheel (first wear step)";
      q.polar = true;
      double wmax = 0.0;
      for (const auto& r : closed.rows) wmax = std::max({wmax, r[1], r[2]});
      q.y = {std::string("[") + u.name + "]", false, 0.0, wmax > 0.0 ? 1.1 * wmax : 1.0};
      q.settings = {"set key below horizontal maxcols 2"};
      q.series.push_back(data_series("work_polar.csv", col("sigma_deg") + ":" + col("W_L"), "linespoints pt 7 ps 0.5 lw 2 lc rgb " + std::string(c_blue), std::string("left wheel [") + u.name + "]"));
      q.series.push_back(data_series("work_polar.csv", col("sigma_deg") + ":" + col("W_R"), "linespoints pt 7 ps 0.5 lw 2 dt 2 lc rgb " + std::string(c_orange), std::string("right wheel [") + u.name + "]"));
      polar.panels.push_back(q);
      polar.caption = std::string("The same frictional work per revolution (first wear step) in polar form: angle = "
                                  "wheel-fixed angle sigma of the segment [deg], radius = work [") + u.name + "].";
      P.add(polar, {closed});
    }
  }
  if (fs::exists(dir / "profiles.csv")) {
    const std::vector<ProfileRow> c = read_profiles_csv((dir / "profiles.csv").string());
    const auto sig = pick(c, &ProfileRow::sigma_deg), rl = pick(c, &ProfileRow::R_L), rr = pick(c, &ProfileRow::R_R);
    std::vector<double> il, ir;
    if (fs::exists(dir / "profile_snapshots.csv")) {
      const std::vector<ProfileRow> s = read_profile_snapshots_csv((dir / "profile_snapshots.csv").string());
      const auto d0 = pick(s, &ProfileRow::distance_km), a = pick(s, &ProfileRow::R_L), b = pick(s, &ProfileRow::R_R);
      for (std::size_t i = 0; i < d0.size(); ++i)
        if (d0[i] == 0.0) il.push_back(a[i]), ir.push_back(b[i]);
    }
    if (il.size() != sig.size()) il.clear(), ir.clear();
    double mean = 0.0;
    for (std::size_t i = 0; i < rl.size(); ++i) mean += 0.5 * (rl[i] + rr[i]);
    mean /= double(std::max<std::size_t>(1, rl.size()));
    double dev = 0.0;
    for (std::size_t i = 0; i < rl.size(); ++i) dev = std::max({dev, std::abs(rl[i] - mean), std::abs(rr[i] - mean)});
    for (std::size_t i = 0; i < il.size(); ++i) dev = std::max({dev, std::abs(il[i] - mean), std::abs(ir[i] - mean)});
    if (!(dev > 0.0)) dev = 1e-6;  // round wheels: any scale shows a circle
    // plotted radius 1 + (R - mean)/unit with max deviation at 0.3 (ring spacing 0.1 = unit/10 ...)
    const double unit = dev / 0.3;                 // radius deviation [m] per plotted 1.0
    const double magnification = 1.0 / unit * mean;  // deviation magnified this much against the mean radius
    FigureData d{"egg.csv",
                 {"plotted radius rho = 1 + (R - R_mean)/" + fmtg(unit, 6) + " m; R_mean = " + fmtg(mean, 10) +
                      " m (final mean of both wheels); radius deviation magnified " + fmtg(magnification, 3) + " times",
                  "columns R_* in m, rho_* plotted, closed (360 deg repeats 0)"},
                 {"sigma_deg", "R_L_m", "R_R_m", "rho_L", "rho_R", "rho_L0", "rho_R0"}, {}};
    for (std::size_t i = 0; i <= sig.size(); ++i) {
      const std::size_t k = i % sig.size();
      d.rows.push_back({sig[k] + (i == sig.size() ? 360.0 : 0.0), rl[k], rr[k], 1.0 + (rl[k] - mean) / unit,
                        1.0 + (rr[k] - mean) / unit, il.empty() ? nan : 1.0 + (il[k] - mean) / unit,
                        ir.empty() ? nan : 1.0 + (ir[k] - mean) / unit});
    }
    const double tick = 0.1 * unit * 1e6;  // [um] per 0.1 of plotted radius
    char magbuf[32];
    std::snprintf(magbuf, sizeof magbuf, "%.0f", magnification);
    const std::string mag = magnification >= 1000.0 ? std::string(magbuf) : fmtg(magnification, 3);
    Figure fig{"egg", "egg", title, "", {}, 850, 980};
    FigurePanel p;
    p.title = "worn wheel radius around the circumference, deviation magnified";
    p.polar = true;
    p.y = {"", false, 0.0, 1.45};
    p.settings = {"set rtics (\"" + fmtg(-3 * tick, 3) + " um\" 0.7, \"mean\" 1.0, \"+" + fmtg(3 * tick, 3) + " um\" 1.3)",
                  "set key below horizontal maxcols 2",
                  "set label 1 " + gnuplot_quote("radius deviation magnified " + mag +
                                                 "x: one grid ring = " + fmtg(3 * tick, 3) + " um; mean radius " +
                                                 fmtg(mean * 1e3, 7) + " mm") +
                      " at screen 0.02, screen 0.015 left"};
    p.series.push_back({"", "1", "lines dt 3 lw 1 lc rgb " + std::string(c_grey), "mean radius (circle)"});
    if (!il.empty()) {
      p.series.push_back(data_series("egg.csv", col("sigma_deg") + ":" + col("rho_L0"), "lines lw 1 lc rgb " + std::string(c_green), "left wheel, initial"));
    }
    p.series.push_back(data_series("egg.csv", col("sigma_deg") + ":" + col("rho_L"), "linespoints pt 7 ps 0.4 lw 2 lc rgb " + std::string(c_blue), "left wheel, worn"));
    p.series.push_back(data_series("egg.csv", col("sigma_deg") + ":" + col("rho_R"), "lines lw 2 dt 2 lc rgb " + std::string(c_orange), "right wheel, worn"));
    fig.panels.push_back(p);
    fig.caption = "Worn wheel radius around the circumference in polar form (paper Fig. 9b): the deviation from the "
                  "mean radius " + fmtg(mean * 1e3, 7) + " mm is magnified " + mag +
                  " times (one grid ring = " + fmtg(3 * tick, 3) + " um) so that the out-of-roundness is visible.";
    P.add(fig, {d});
  }
  if (fs::exists(dir / "wear_history.csv")) {
    const std::vector<WearHistoryRow> c = read_wear_history_csv((dir / "wear_history.csv").string());
    if (!c.empty()) {
      FigureData d{"harmonics.csv", {"out-of-roundness harmonic amplitudes [um] (order 1 eccentricity, 2 ovality)"},
                   {"distance_km", "revolutions", "oor_pp_L_um", "oor_pp_R_um"}, {}};
      for (int n = 1; n <= 8; ++n) d.columns.push_back("H" + std::to_string(n) + "_L_um");
      for (int n = 1; n <= 8; ++n) d.columns.push_back("H" + std::to_string(n) + "_R_um");
      using H = WearHistoryRow;
      std::vector<std::vector<double>> cols = {pick(c, &H::distance_km), pick(c, &H::revolutions),
                                               pick(c, [](const H& h) { return h.oor_pp[0]; }),
                                               pick(c, [](const H& h) { return h.oor_pp[1]; })};
      for (std::size_t j = 0; j < 2; ++j)
        for (std::size_t n = 0; n < 8; ++n) cols.push_back(pick(c, [&](const H& h) { return h.harmonic[j][n]; }));
      for (std::size_t i = 0; i < c.size(); ++i) {
        std::vector<double> r;
        for (std::size_t k = 0; k < cols.size(); ++k) r.push_back(cols[k][i] * (k < 2 ? 1.0 : 1e6));
        d.rows.push_back(r);
      }
      Figure fig{"harmonics", "harmonics", title + " - out-of-roundness harmonics", "", {}, 1000, 900};
      const char* side[2] = {"L", "R"};
      const char* side_name[2] = {"left wheel", "right wheel"};
      const char* colours[8] = {"'#1f77b4'", "'#ff7f0e'", "'#2ca02c'", "'#d62728'",
                                "'#9467bd'", "'#8c564b'", "'#e377c2'", "'#7f7f7f'"};
      for (int j = 0; j < 2; ++j) {
        FigurePanel p;
        p.title = side_name[j];
        p.x = {"distance [km]"};
        p.y = {"harmonic amplitude [um]"};
        p.settings = {"set key top left opaque box"};
        for (int n = 1; n <= 8; ++n)
          p.series.push_back(data_series("harmonics.csv", col("distance_km") + ":" + col("H" + std::to_string(n) + "_" + side[j] + "_um"),
                                         std::string("linespoints pt 7 ps 0.5 lw ") + (n == 2 ? "3" : "1.5") + " lc rgb " + colours[n - 1],
                                         "order " + std::to_string(n) + (n == 1 ? " (eccentricity)" : n == 2 ? " (ovality)" : "")));
        p.series.push_back(data_series("harmonics.csv", col("distance_km") + ":" + col(std::string("oor_pp_") + side[j] + "_um"),
                                       "lines dt 2 lw 1.5 lc rgb '#000000'", "peak-to-peak out-of-roundness"));
        fig.panels.push_back(p);
      }
      fig.caption = "Harmonic amplitudes of the radius deviation (orders 1 to 8) and the peak-to-peak out-of-roundness "
                    "against distance, for both wheels; order 2 is the ovality of the egg form.";
      P.add(fig, {d});

      FigureData w{"wear_load.csv", {"frictional work per revolution summed over the segments [J], per wear step"},
                   {"revolutions_1e6", "distance_km", "work_per_rev_L_J", "work_per_rev_R_J", "worn_mass_L_g", "worn_mass_R_g"}, {}};
      const auto rev = pick(c, &H::revolutions), dist = pick(c, &H::distance_km),
                 wl = pick(c, [](const H& h) { return h.work_per_rev[0]; }),
                 wr = pick(c, [](const H& h) { return h.work_per_rev[1]; }),
                 ml = pick(c, [](const H& h) { return h.worn_mass[0]; }),
                 mr = pick(c, [](const H& h) { return h.worn_mass[1]; });
      for (std::size_t i = 0; i < rev.size(); ++i) w.rows.push_back({rev[i] * 1e-6, dist[i], wl[i], wr[i], ml[i] * 1e3, mr[i] * 1e3});
      Figure wf{"wear_load", "wear_load", title + " - wear load", "", {}, 1000, 800};
      FigurePanel a;
      a.title = "frictional work per revolution (wear load)";
      a.x = {"wheel revolutions [million]"};
      a.y = {"frictional work per revolution [J]"};
      a.series.push_back(data_series("wear_load.csv", col("revolutions_1e6") + ":" + col("work_per_rev_L_J"), "linespoints pt 7 ps 0.5 lw 2 lc rgb " + std::string(c_blue), "left wheel"));
      a.series.push_back(data_series("wear_load.csv", col("revolutions_1e6") + ":" + col("work_per_rev_R_J"), "linespoints pt 6 ps 0.7 lw 1.5 dt 2 lc rgb " + std::string(c_orange), "right wheel"));
      FigurePanel b;
      b.title = "worn mass";
      b.x = {"wheel revolutions [million]"};
      b.y = {"worn mass [g]"};
      b.series.push_back(data_series("wear_load.csv", col("revolutions_1e6") + ":" + col("worn_mass_L_g"), "lines lw 2 lc rgb " + std::string(c_blue), "left wheel"));
      b.series.push_back(data_series("wear_load.csv", col("revolutions_1e6") + ":" + col("worn_mass_R_g"), "lines lw 1.5 dt 2 lc rgb " + std::string(c_orange), "right wheel"));
      wf.panels = {a, b};
      wf.caption = "Wear load (paper Fig. 9a): the frictional work per wheel revolution at each wear step and the "
                   "accumulated worn mass against the number of revolutions.";
      P.add(wf, {w});
    }
  }
}

bool skip_dir(const fs::path& p) {
  const std::string n = p.filename().string();
  return n == "figures" || n == "checkpoint" || (!n.empty() && n[0] == '.');
}

void plot_one(const fs::path& dir, const PlotOptions& o, PlotResult& out) {
  Plotter P(dir, o, out);
  auto exists = [&](const char* f) {
    std::error_code ec;
    return fs::is_regular_file(dir / f, ec);
  };
  bool any = false;
  auto guard = [&](const char* what, auto&& fn) {
    any = true;
    try {
      fn();
    } catch (const FigureError& e) {
      if (std::string(e.what()).find("gnuplot not found") != std::string::npos) throw;
      out.errors.push_back(dir.string() + ": " + what + ": " + e.what());
    } catch (const std::exception& e) {
      out.errors.push_back(dir.string() + ": " + what + ": " + e.what());
    }
  };
  if (exists("timeseries.csv")) guard("run", [&] { plot_run(P, dir); });
  if (exists("analysis.json")) guard("analyze", [&] { plot_analyze(P, dir); });
  if (exists("eigen.csv")) guard("stability", [&] { plot_stability(P, dir); });
  if (exists("bifurcation.csv")) guard("bifurcation", [&] { plot_bifurcation(P, dir); });
  if (exists("map.csv")) guard("map", [&] { plot_map(P, dir); });
  if (exists("frictional_work.csv") || exists("wear_history.csv")) guard("wear", [&] { plot_wear(P, dir); });
  // composite figures (drawn from several results) are re-rendered from their saved script
  const fs::path fig = dir / "figures";
  for (PlottedFigure f : read_manifest(fig.string())) {
    if (!f.composite) continue;
    any = true;
    guard("composite figure", [&] {
      if (o.on_figure) o.on_figure((fig / f.name).string());
      // no panels: re-run the saved script as it is (the user may have restyled it)
      const Figure stub{f.name, f.kind, f.title, f.caption, {}, 0, 0};
      out.figures.push_back(render_and_record(stub, f.data, fig.string(), true, o.render));
    });
  }
  if (any) out.result_dirs.push_back(dir.string());
}

void walk(const fs::path& dir, const PlotOptions& o, PlotResult& out, int depth) {
  plot_one(dir, o, out);
  if (!o.recursive || depth > 8) return;
  std::vector<fs::path> subs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory(ec) && !e.is_symlink(ec) && !skip_dir(e.path())) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  for (const auto& s : subs) walk(s, o, out, depth + 1);
}

}  // namespace

std::string scenario_label(double speed, double e_L, double e_R, double beta) {
  std::string s = std::isfinite(speed) ? "v = " + fmtg(speed, 5) + " m/s, " : std::string();
  if (e_L == e_R)
    s += "e_L = e_R = " + fmtg(e_L * 1e3, 4) + " mm";
  else
    s += "e_L = " + fmtg(e_L * 1e3, 4) + " mm, e_R = " + fmtg(e_R * 1e3, 4) + " mm";
  if (e_L != 0.0 || e_R != 0.0) s += ", beta = " + fmtg(beta * rad2deg, 4) + " deg";
  return s;
}

std::vector<PlottedFigure> read_manifest(const std::string& fig_dir) {
  std::vector<PlottedFigure> v;
  const fs::path p = fs::path(fig_dir) / "figures.json";
  std::error_code ec;
  if (!fs::exists(p, ec)) return v;
  json j;
  try {
    j = read_json(p);
  } catch (const std::exception&) {
    return v;
  }
  if (!j.contains("figures") || !j["figures"].is_array()) return v;
  for (const json& e : j["figures"]) {
    PlottedFigure f;
    f.kind = e.value("kind", "");
    f.name = e.value("name", "");
    f.title = e.value("title", "");
    f.caption = e.value("caption", "");
    f.composite = e.value("composite", false);
    f.dir = fig_dir;
    if (e.contains("data") && e["data"].is_array())
      for (const json& d : e["data"]) f.data.push_back(d.get<std::string>());
    if (!f.name.empty()) v.push_back(f);
  }
  return v;
}

void write_manifest(const std::string& fig_dir, const std::vector<PlottedFigure>& figures) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["about"] = "figures of the results in the parent directory; re-render with `wheelset plot DIR` or `gnuplot NAME.gp`";
  j["figures"] = nlohmann::ordered_json::array();
  for (const PlottedFigure& f : figures)
    j["figures"].push_back({{"kind", f.kind},
                            {"name", f.name},
                            {"title", f.title},
                            {"caption", f.caption},
                            {"png", f.name + ".png"},
                            {"svg", f.name + ".svg"},
                            {"script", f.name + ".gp"},
                            {"data", f.data},
                            {"composite", f.composite}});
  write_file_atomically((fs::path(fig_dir) / "figures.json").string(), j.dump(2) + "\n");
}

PlottedFigure render_and_record(const Figure& f, const std::vector<std::string>& data, const std::string& fig_dir,
                                bool composite, const RenderOptions& o) {
  PlottedFigure pf{f.kind, f.name, f.title, f.caption, fig_dir, data, composite};
  if (f.panels.empty())
    run_gnuplot_script(fig_dir, f.name, o);  // a saved (composite) figure: its script as it is
  else
    render_figure(f, fig_dir, o);
  auto all = read_manifest(fig_dir);
  bool replaced = false;
  for (auto& e : all)
    if (e.name == pf.name) e = pf, replaced = true;
  if (!replaced) all.push_back(pf);
  write_manifest(fig_dir, all);
  return pf;
}

PlotResult plot_directory(const std::string& dir, const PlotOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FigureError(dir + ": not a directory");
  find_gnuplot(o.render);  // a missing gnuplot is one clear error, before anything is written
  PlotResult out;
  walk(fs::path(dir), o, out, 0);
  return out;
}

}  // namespace wheelset::io
