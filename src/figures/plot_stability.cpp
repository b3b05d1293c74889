// Figures of `wheelset stability`: root locus and largest real part against speed
// (eigen.csv), the largest Floquet multiplier of the forced response (floquet.csv) and
// the continued hunting cycle (branch.csv), the parameter study (param_study.csv); v_cr
// from summary.json.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/units/units.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/floquet_csv.hpp"
#include "wheelset/results/parameter_study_csv.hpp"

namespace wheelset::figures::plot {

namespace {

// The eigenvalues of eigen.csv, one entry per speed and mode.
struct Eigenvalues {
  std::vector<double> speed, mode, re, im;
};

void plot_root_locus(Plotter& plotter, const std::string& title, const Eigenvalues& e, double v_cr) {
  FigureData d{"root_locus.csv", {"eigenvalues of the Jacobian at the centred equilibrium, e = 0 (docs/model.md §10.1)"},
               {"speed_m_s", "mode", "re_1_s", "im_1_s"}, {}};
  for (std::size_t i = 0; i < e.speed.size(); ++i) d.rows.push_back({e.speed[i], e.mode[i], e.re[i], e.im[i]});
  Figure fig{"root_locus", "root_locus", title + " - root locus", "", {}, 1000, 700};
  FigurePanel p = panel("", "real part Re(lambda) [1/s]", "imaginary part Im(lambda) [1/s]");
  p.settings = {"set cblabel \"speed v [m/s]\"", "set arrow from 0, graph 0 to 0, graph 1 nohead lw 1.5 lc rgb " + c_red};
  p.series.push_back(data_series("root_locus.csv", col("re_1_s") + ":" + col("im_1_s") + ":" + col("speed_m_s"),
                                 "points pt 7 ps 0.7 lc palette", "eigenvalues (colour: speed)"));
  fig.panels.push_back(p);
  fig.caption = "Root locus: the eigenvalues of the linearised wheelset (e = 0) for speeds from " + fmtg(e.speed.front()) +
                " to " + fmtg(e.speed.back()) + " m/s, coloured by speed; the red line is the imaginary axis" +
                (std::isfinite(v_cr) ? ", crossed at v_cr = " + fmtg(v_cr, 5) + " m/s." : ".");
  plotter.add(fig, {d});
}

void plot_max_real_part(Plotter& plotter, const std::string& title, const Eigenvalues& e, double v_cr) {
  std::map<double, double> mx;
  for (std::size_t i = 0; i < e.speed.size(); ++i) {
    auto it = mx.find(e.speed[i]);
    if (it == mx.end() || e.re[i] > it->second) mx[e.speed[i]] = e.re[i];
  }
  FigureData d{"max_real_part.csv", {"largest real part of the eigenvalues per speed"}, {"speed_m_s", "max_re_1_s"}, {}};
  for (const auto& [s, r] : mx) d.rows.push_back({s, r});
  Figure fig{"max_real_part", "max_real_part", title + " - largest real part", "", {}, 1000, 560};
  FigurePanel p = panel("", "speed v [m/s]", "largest real part max Re(lambda) [1/s]");
  p.settings = {"set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb " + c_red};
  if (std::isfinite(v_cr)) p.settings.push_back(vertical_marker(v_cr, "v_cr = " + fmtg(v_cr, 5) + " m/s"));
  p.series.push_back(xy_series("max_real_part.csv", "speed_m_s", "max_re_1_s",
                                 "linespoints pt 7 ps 0.6 lw 1.5 lc rgb " + c_blue, "max Re(lambda)"));
  fig.panels.push_back(p);
  fig.caption = "Largest real part of the eigenvalues against speed: the centred wheelset is linearly stable "
                "where it is negative" +
                (std::isfinite(v_cr) ? std::string("; it crosses zero at v_cr = ") + fmtg(v_cr, 5) + " m/s (dashed)."
                                     : std::string("."));
  plotter.add(fig, {d});
}

void plot_floquet(Plotter& plotter, const std::string& title, const fs::path& file, double v_cr_e) {
  const std::vector<ForcedScanPoint> f = results::read_floquet_csv(file.string());
  FigureData d{"floquet.csv", {"largest Floquet multiplier modulus of the forced periodic response"},
               {"speed_m_s", "max_modulus", "converged"}, {}};
  const auto s = pick(f, &ForcedScanPoint::speed), m = pick(f, &ForcedScanPoint::max_modulus),
             cv = pick(f, &ForcedScanPoint::converged);
  for (std::size_t i = 0; i < s.size(); ++i) d.rows.push_back({s[i], cv[i] > 0.5 ? m[i] : nan, cv[i]});
  Figure fig{"floquet", "floquet", title, "", {}, 1000, 560};
  FigurePanel p = panel("", "speed v [m/s]", "largest Floquet multiplier |mu| [-]");
  p.settings = {"set arrow from graph 0, first 1 to graph 1, first 1 nohead lc rgb " + c_red};
  if (std::isfinite(v_cr_e)) p.settings.push_back(vertical_marker(v_cr_e, "v_cr(e) = " + fmtg(v_cr_e, 5) + " m/s"));
  p.series.push_back(xy_series("floquet.csv", "speed_m_s", "max_modulus",
                                 "linespoints pt 7 ps 0.6 lw 1.5 lc rgb " + c_blue, "max |mu|"));
  fig.panels.push_back(p);
  fig.caption = "Largest Floquet multiplier of the periodic forced response against speed; it is stable below 1 "
                "(red line).";
  plotter.add(fig, {d});
}

void plot_branch(Plotter& plotter, const std::string& title, const fs::path& file) {
  const std::vector<BranchPoint> b = results::read_branch_csv(file.string());
  if (b.empty()) return;
  const FigureData d =
      branch_figure_data("branch.csv", "continuation branch of the hunting limit cycle, e = 0; NaN splits stable/unstable",
                         pick(b, &BranchPoint::speed), pick(b, &BranchPoint::amplitude), pick(b, &BranchPoint::stable));
  Figure fig{"branch", "branch", title + " - hunting limit cycle", "", {}, 1000, 600};
  FigurePanel p = panel("", "speed v [m/s]", "limit cycle amplitude max y [mm]");
  p.series.push_back(xy_series("branch.csv", "speed_m_s", "stable_mm",
                                 "lines lw 2.5 lc rgb " + c_blue, "stable cycle"));
  p.series.push_back(xy_series("branch.csv", "speed_m_s", "unstable_mm",
                                 "lines lw 2 dt 2 lc rgb " + c_red, "unstable cycle"));
  fig.panels.push_back(p);
  fig.caption = "Continuation of the hunting limit cycle from the Hopf point: amplitude against speed, stable "
                "(solid) and unstable (dashed) parts.";
  plotter.add(fig, {d});
}

// v_cr (and v_lim) and the hunting frequency over the studied parameter (param_study.csv).
void plot_parameter_study(Plotter& plotter, const std::string& title, const fs::path& file) {
  const results::ParameterStudy st = results::read_parameter_study_csv(file.string());
  if (st.rows.empty()) return;
  std::string unit = "SI";
  for (const ParameterInfo& i : parameter_table())
    if (i.name == st.parameter) unit = i.dimension == "dimensionless" ? "-" : units::si_unit(i.dimension);
  FigureData d{"param_study.csv", {"as param_study.csv: v_cr [m/s], hunting frequency [Hz], v_lim [m/s] (nan: none found)"},
               {"value", "v_cr_m_s", "hunting_frequency_hz", "v_lim_continuation_m_s", "v_lim_ramp_m_s"}, {}};
  for (const results::ParameterStudyRow& r : st.rows)
    d.rows.push_back({r.value, r.v_cr, r.hunting_frequency_hz, r.v_lim_continuation, r.v_lim_ramp});
  const std::string x = st.parameter + " [" + unit + "]";
  Figure fig{"param_study", "param_study", title + " - parameter study of " + st.parameter, "", {}, 1000, 820};
  FigurePanel a = panel("critical speeds", x, "speed [m/s]");
  a.settings = {"set key top left opaque box"};
  a.series.push_back(xy_series("param_study.csv", "value", "v_cr_m_s", "linespoints pt 7 ps 0.8 lw 2 lc rgb " + c_blue,
                               "v_cr (linear)"));
  if (st.nonlinear) {
    a.series.push_back(xy_series("param_study.csv", "value", "v_lim_continuation_m_s",
                                 "linespoints pt 6 ps 1.2 lw 1.5 dt 2 lc rgb " + c_orange, "v_lim (continuation)"));
    a.series.push_back(xy_series("param_study.csv", "value", "v_lim_ramp_m_s", "points pt 4 ps 1.2 lc rgb " + c_green,
                                 "v_lim (ramp-down)"));
  }
  FigurePanel b = panel("hunting frequency at v_cr", x, "frequency [Hz]");
  b.settings = {"set key top left opaque box"};
  b.series.push_back(xy_series("param_study.csv", "value", "hunting_frequency_hz",
                               "linespoints pt 7 ps 0.8 lw 2 lc rgb " + c_blue, "hunting frequency"));
  fig.panels = {a, b};
  fig.caption = "Parameter study of " + st.parameter + " (docs/stability.md §7): the linear critical speed v_cr" +
                (st.nonlinear ? std::string(" and v_lim by continuation and by ramp-down") : std::string()) +
                " (top) and the hunting frequency at v_cr (bottom) over the value of " + st.parameter + ".";
  plotter.add(fig, {d});
}

}  // namespace

void plot_stability(Plotter& plotter, const fs::path& dir) {
  const fs::path summary_path = dir / "summary.json";
  const ScenarioInfo info = read_scenario_info(summary_path);
  const nlohmann::json summary = read_optional_json_object(summary_path);
  const double v_cr = number_at(summary, "v_cr");
  const double v_cr_e = summary.is_object() && summary.contains("forced") ? number_at(summary["forced"], "v_cr") : nan;
  ScenarioInfo centred = info;
  centred.e_L = centred.e_R = 0.0;  // the root locus is that of the centred wheelset, e = 0
  const std::string title = title_of(centred, "linear stability");
  Eigenvalues e;
  for (const RootLocusPoint& pt : results::read_eigen_csv((dir / "eigen.csv").string()))
    for (std::size_t k = 0; k < pt.modes.size(); ++k) {
      e.speed.push_back(pt.speed), e.mode.push_back(double(k));
      e.re.push_back(pt.modes[k].lambda.real()), e.im.push_back(pt.modes[k].lambda.imag());
    }
  if (e.speed.empty()) {
    plotter.error((dir / "eigen.csv").string() + ": no eigenvalues; nothing to plot");
    return;
  }
  plot_root_locus(plotter, title, e, v_cr);
  plot_max_real_part(plotter, title, e, v_cr);
  if (file_present(dir / "floquet.csv"))
    plot_floquet(plotter, title_of(info, "forced response stability"), dir / "floquet.csv", v_cr_e);
  if (file_present(dir / "branch.csv")) plot_branch(plotter, title, dir / "branch.csv");
  if (file_present(dir / "param_study.csv")) plot_parameter_study(plotter, title, dir / "param_study.csv");
}

}  // namespace wheelset::figures::plot
