// Figures of `wheelset wear`: frictional work per segment as bars and in polar form
// (frictional_work.csv, paper Fig. 8), the worn "egg" profile in polar form (profiles.csv
// [, profile_snapshots.csv], Fig. 9b), the out-of-roundness harmonics and the wear load
// against distance (wear_history.csv, Fig. 9a), the fitted OOR growth (growth.csv).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/results/wear_csv.hpp"

namespace wheelset::figures::plot {

namespace {

struct WorkUnit {
  double scale;
  const char* name;
};
WorkUnit work_unit(double max_abs) {
  if (max_abs >= 1.0) return {1.0, "J"};
  if (max_abs >= 1e-3) return {1e3, "mJ"};
  return {1e6, "uJ"};
}

// The work of the first wear step around the wheel, closed (360 deg repeats 0) [u].
FigureData work_polar_data(const std::vector<results::FrictionalWorkRow>& c, double first_step, const WorkUnit& u) {
  FigureData closed{"work_polar.csv", {std::string("as frictional_work.csv, first step, closed (360 deg repeats 0) [") + u.name + "]"},
                    {"sigma_deg", "W_L", "W_R"}, {}};
  for (const results::FrictionalWorkRow& r : c)
    if (double(r.step) == first_step) closed.rows.push_back({r.sigma_deg, r.W_L * u.scale, r.W_R * u.scale});
  if (!closed.rows.empty()) {
    auto first = closed.rows.front();
    first[0] += 360.0;
    closed.rows.push_back(first);
  }
  return closed;
}

void plot_work_polar(Plotter& plotter, const std::string& title, const FigureData& closed, const WorkUnit& u) {
  Figure polar{"work_polar", "work_polar", title, "", {}, 800, 920};
  FigurePanel q;
  q.title = "frictional work per revolution around the wheel (first wear step)";
  q.polar = true;
  double wmax = 0.0;
  for (const auto& r : closed.rows) wmax = std::max({wmax, r[1], r[2]});
  q.y = {std::string("[") + u.name + "]", false, 0.0, wmax > 0.0 ? 1.1 * wmax : 1.0};
  q.settings = {"set key below horizontal maxcols 2"};
  q.series.push_back(xy_series("work_polar.csv", "sigma_deg", "W_L", "linespoints pt 7 ps 0.5 lw 2 lc rgb " + c_blue, std::string("left wheel [") + u.name + "]"));
  q.series.push_back(xy_series("work_polar.csv", "sigma_deg", "W_R", "linespoints pt 7 ps 0.5 lw 2 dt 2 lc rgb " + c_orange, std::string("right wheel [") + u.name + "]"));
  polar.panels.push_back(q);
  polar.caption = std::string("The same frictional work per revolution (first wear step) in polar form: angle = "
                              "wheel-fixed angle sigma of the segment [deg], radius = work [") + u.name + "].";
  plotter.add(polar, {closed});
}

void plot_work(Plotter& plotter, const std::string& title, const fs::path& file) {
  const std::vector<results::FrictionalWorkRow> c = results::read_frictional_work_csv(file.string());
  if (c.empty()) return;
  double mx = 0.0;
  for (const results::FrictionalWorkRow& r : c) mx = std::max({mx, std::abs(r.W_L), std::abs(r.W_R)});
  const WorkUnit u = work_unit(mx);
  std::vector<double> steps = pick(c, &results::FrictionalWorkRow::step);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  FigureData d{"frictional_work.csv", {std::string("frictional work per segment per revolution [") + u.name +
                                       "], averaged over n_rev revolutions (docs/model.md §8, paper eqs. 20-22)"},
               {"segment", "sigma_deg", "W_L", "W_R", "step", "distance_km"}, {}};
  long long last_segment = 0;
  for (const results::FrictionalWorkRow& r : c) {
    d.rows.push_back({double(r.segment), r.sigma_deg, r.W_L * u.scale, r.W_R * u.scale, double(r.step), r.distance_km});
    last_segment = std::max(last_segment, r.segment);
  }
  const int n_seg = static_cast<int>(last_segment) + 1;
  Figure bars{"work_bars", "work_bars", title + " - frictional work per segment", "", {}, 1100,
              300 + 300 * static_cast<int>(steps.size())};
  for (double stp : steps) {
    double dk = 0.0;
    for (const results::FrictionalWorkRow& r : c)
      if (double(r.step) == stp) dk = r.distance_km;
    FigurePanel p;
    p.title = "wear step " + fmtg(stp) + " (simulated at " + fmtg(dk) + " km)";
    p.x = {"segment k (" + std::to_string(n_seg) + " around the circumference) [-]", false, -0.5, n_seg - 0.5};
    p.y = {std::string("frictional work per revolution [") + u.name + "]", false, 0.0};
    p.settings = {"set boxwidth 0.4", "set style fill solid 0.8 noborder"};
    p.series.push_back(data_series("frictional_work.csv", "(column(\"segment\") - 0.2):" + where("W_L", "step", stp),
                                   "boxes lc rgb " + c_blue, "left wheel"));
    p.series.push_back(data_series("frictional_work.csv", "(column(\"segment\") + 0.2):" + where("W_R", "step", stp),
                                   "boxes lc rgb " + c_orange, "right wheel"));
    bars.panels.push_back(p);
  }
  bars.caption = "Frictional work per segment per wheel revolution (paper Fig. 8), left and right wheel side by "
                 "side, for the first" + std::string(steps.size() > 1 ? " and the last" : "") + " wear step.";
  plotter.add(bars, {d});
  plot_work_polar(plotter, title, work_polar_data(c, steps.front(), u), u);
}

// The worn radius around the wheel, its mean and the scale that makes the deviation visible.
struct EggScale {
  double mean = 0.0;           // final mean radius of both wheels [m]
  double unit = 0.0;           // radius deviation [m] per plotted 1.0
  double magnification = 0.0;  // deviation magnified this much against the mean radius
};

EggScale egg_scale(const std::vector<results::ProfileRow>& worn, const std::vector<results::ProfileRow>& initial) {
  EggScale e;
  for (const results::ProfileRow& r : worn) e.mean += 0.5 * (r.R_L + r.R_R);
  e.mean /= double(std::max<std::size_t>(1, worn.size()));
  double dev = 0.0;
  for (const results::ProfileRow& r : worn) dev = std::max({dev, std::abs(r.R_L - e.mean), std::abs(r.R_R - e.mean)});
  for (const results::ProfileRow& r : initial) dev = std::max({dev, std::abs(r.R_L - e.mean), std::abs(r.R_R - e.mean)});
  if (!(dev > 0.0)) dev = 1e-6;  // round wheels: any scale shows a circle
  // plotted radius 1 + (R - mean)/unit with the largest deviation at 0.3 (grid rings 0.1 apart)
  e.unit = dev / 0.3;
  e.magnification = 1.0 / e.unit * e.mean;
  return e;
}

// The profile at distance 0 of profile_snapshots.csv, if it has one row per segment of worn.
std::vector<results::ProfileRow> initial_profile(const fs::path& snapshots, std::size_t segments) {
  std::vector<results::ProfileRow> initial;
  if (!file_present(snapshots)) return initial;
  for (const results::ProfileRow& r : results::read_profile_snapshots_csv(snapshots.string()))
    if (r.distance_km == 0.0) initial.push_back(r);
  if (initial.size() != segments) initial.clear();
  return initial;
}

void plot_egg(Plotter& plotter, const std::string& title, const fs::path& dir) {
  const std::vector<results::ProfileRow> c = results::read_profiles_csv((dir / "profiles.csv").string());
  if (c.empty()) return;
  const std::vector<results::ProfileRow> init = initial_profile(dir / "profile_snapshots.csv", c.size());
  const EggScale e = egg_scale(c, init);
  FigureData d{"egg.csv",
               {"plotted radius rho = 1 + (R - R_mean)/" + fmtg(e.unit, 6) + " m; R_mean = " + fmtg(e.mean, 10) +
                    " m (final mean of both wheels); radius deviation magnified " + fmtg(e.magnification, 3) + " times",
                "columns R_* in m, rho_* plotted, closed (360 deg repeats 0)"},
               {"sigma_deg", "R_L_m", "R_R_m", "rho_L", "rho_R", "rho_L0", "rho_R0"}, {}};
  auto rho = [&](double r) { return 1.0 + (r - e.mean) / e.unit; };
  for (std::size_t i = 0; i <= c.size(); ++i) {
    const std::size_t k = i % c.size();
    d.rows.push_back({c[k].sigma_deg + (i == c.size() ? 360.0 : 0.0), c[k].R_L, c[k].R_R, rho(c[k].R_L), rho(c[k].R_R),
                      init.empty() ? nan : rho(init[k].R_L), init.empty() ? nan : rho(init[k].R_R)});
  }
  const double tick = 0.1 * e.unit * 1e6;  // [um] per 0.1 of plotted radius
  char magbuf[32];
  std::snprintf(magbuf, sizeof magbuf, "%.0f", e.magnification);
  const std::string mag = e.magnification >= 1000.0 ? std::string(magbuf) : fmtg(e.magnification, 3);
  Figure fig{"egg", "egg", title, "", {}, 850, 980};
  FigurePanel p;
  p.title = "worn wheel radius around the circumference, deviation magnified " + mag + "x\n(one grid ring = " +
            fmtg(3 * tick, 3) + " um; mean radius " + fmtg(e.mean * 1e3, 7) + " mm)";
  p.polar = true;
  p.y = {"", false, 0.0, 1.45};
  // The rings keep no tick labels on the 0 deg axis, where they would cover the curves as
  // they close; the labels stand at ring_label_deg instead, and the radial axis line is off.
  constexpr double ring_label_deg = 105.0;
  const double cos_l = std::cos(ring_label_deg * std::numbers::pi / 180.0);
  const double sin_l = std::sin(ring_label_deg * std::numbers::pi / 180.0);
  auto ring_label = [&](int id, const std::string& text, double r) {
    return "set label " + std::to_string(id) + " " + gnuplot_quote(text) + " at " + fmtg(r * cos_l, 6) + "," + fmtg(r * sin_l, 6) +
           " center front textcolor rgb " + c_grey;
  };
  p.settings = {"set rtics (\"\" 0.7, \"\" 1.0, \"\" 1.3)", "unset raxis",
                ring_label(1, fmtg(-3 * tick, 3) + " um", 0.7), ring_label(2, "mean", 1.0),
                ring_label(3, "+" + fmtg(3 * tick, 3) + " um", 1.3), "set key below horizontal maxcols 2"};
  p.series.push_back({"", "1", "lines lw 0.8 lc rgb " + c_grey, "mean radius (circle)"});
  if (!init.empty())
    p.series.push_back(xy_series("egg.csv", "sigma_deg", "rho_L0", "lines lw 1 lc rgb " + c_green, "left wheel, initial"));
  p.series.push_back(xy_series("egg.csv", "sigma_deg", "rho_L", "linespoints pt 7 ps 0.4 lw 2 lc rgb " + c_blue, "left wheel, worn"));
  p.series.push_back(xy_series("egg.csv", "sigma_deg", "rho_R", "lines lw 2 dt 2 lc rgb " + c_orange, "right wheel, worn"));
  fig.panels.push_back(p);
  fig.caption = "Worn wheel radius around the circumference in polar form (paper Fig. 9b): the deviation from the "
                "mean radius " + fmtg(e.mean * 1e3, 7) + " mm is magnified " + mag +
                " times (one grid ring = " + fmtg(3 * tick, 3) + " um) so that the out-of-roundness is visible.";
  plotter.add(fig, {d});
}

constexpr int plotted_orders = 8;  // harmonic orders drawn (1 eccentricity, 2 ovality, ...)

void plot_harmonics(Plotter& plotter, const std::string& title, const std::vector<results::WearHistoryRow>& c) {
  FigureData d{"harmonics.csv", {"out-of-roundness harmonic amplitudes [um] (order 1 eccentricity, 2 ovality)"},
               {"distance_km", "revolutions", "oor_pp_L_um", "oor_pp_R_um"}, {}};
  for (int n = 1; n <= plotted_orders; ++n) d.columns.push_back("H" + std::to_string(n) + "_L_um");
  for (int n = 1; n <= plotted_orders; ++n) d.columns.push_back("H" + std::to_string(n) + "_R_um");
  for (const results::WearHistoryRow& h : c) {
    std::vector<double> r{h.distance_km, h.revolutions, h.oor_pp[0] * 1e6, h.oor_pp[1] * 1e6};
    for (std::size_t j = 0; j < 2; ++j)
      for (std::size_t n = 0; n < plotted_orders; ++n) r.push_back(h.harmonic[j][n] * 1e6);
    d.rows.push_back(r);
  }
  Figure fig{"harmonics", "harmonics", title + " - out-of-roundness harmonics", "", {}, 1000, 900};
  const char* side[2] = {"L", "R"};
  const char* side_name[2] = {"left wheel", "right wheel"};
  const char* colours[plotted_orders] = {"'#1f77b4'", "'#ff7f0e'", "'#2ca02c'", "'#d62728'",
                                         "'#9467bd'", "'#8c564b'", "'#e377c2'", "'#7f7f7f'"};
  for (int j = 0; j < 2; ++j) {
    FigurePanel p = panel(side_name[j], "distance [km]", "harmonic amplitude [um]");
    // room right of the plot for the last distance tick ("100000"), which would be cut off
    p.settings = {"set key top left opaque box", "set rmargin 6"};
    for (int n = 1; n <= plotted_orders; ++n)
      p.series.push_back(data_series("harmonics.csv", col("distance_km") + ":" + col("H" + std::to_string(n) + "_" + side[j] + "_um"),
                                     std::string("linespoints pt 7 ps 0.5 lw ") + (n == 2 ? "3" : "1.5") + " lc rgb " + colours[n - 1],
                                     "order " + std::to_string(n) + (n == 1 ? " (eccentricity)" : n == 2 ? " (ovality)" : "")));
    p.series.push_back(data_series("harmonics.csv", col("distance_km") + ":" + col(std::string("oor_pp_") + side[j] + "_um"),
                                   "lines dt 2 lw 1.5 lc rgb '#000000'", "peak-to-peak out-of-roundness"));
    fig.panels.push_back(p);
  }
  fig.caption = "Harmonic amplitudes of the radius deviation (orders 1 to 8) and the peak-to-peak out-of-roundness "
                "against distance, for both wheels; order 2 is the ovality of the egg form.";
  plotter.add(fig, {d});
}

void plot_wear_load(Plotter& plotter, const std::string& title, const std::vector<results::WearHistoryRow>& c) {
  FigureData w{"wear_load.csv", {"frictional work per revolution summed over the segments [J], per wear step"},
               {"revolutions_1e6", "distance_km", "work_per_rev_L_J", "work_per_rev_R_J", "worn_mass_L_g", "worn_mass_R_g"}, {}};
  for (const results::WearHistoryRow& h : c)
    w.rows.push_back({h.revolutions * 1e-6, h.distance_km, h.work_per_rev[0], h.work_per_rev[1], h.worn_mass[0] * 1e3,
                      h.worn_mass[1] * 1e3});
  Figure wf{"wear_load", "wear_load", title + " - wear load", "", {}, 1000, 800};
  FigurePanel a = panel("frictional work per revolution (wear load)", "wheel revolutions [million]", "frictional work per revolution [J]");
  a.series.push_back(xy_series("wear_load.csv", "revolutions_1e6", "work_per_rev_L_J", "linespoints pt 7 ps 0.5 lw 2 lc rgb " + c_blue, "left wheel"));
  a.series.push_back(xy_series("wear_load.csv", "revolutions_1e6", "work_per_rev_R_J", "linespoints pt 6 ps 0.7 lw 1.5 dt 2 lc rgb " + c_orange, "right wheel"));
  FigurePanel b = panel("worn mass", "wheel revolutions [million]", "worn mass [g]");
  b.series.push_back(xy_series("wear_load.csv", "revolutions_1e6", "worn_mass_L_g", "lines lw 2 lc rgb " + c_blue, "left wheel"));
  b.series.push_back(xy_series("wear_load.csv", "revolutions_1e6", "worn_mass_R_g", "lines lw 1.5 dt 2 lc rgb " + c_orange, "right wheel"));
  wf.panels = {a, b};
  wf.caption = "Wear load (paper Fig. 9a): the frictional work per wheel revolution at each wear step and the "
               "accumulated worn mass against the number of revolutions.";
  plotter.add(wf, {w});
}

// growth.csv: the doubling distance and the runaway onset per order (0: the OOR), both
// wheels; a fit that never doubles or an order without runaway is left out (NaN).
void plot_growth(Plotter& plotter, const std::string& title, const std::vector<results::GrowthRow>& g) {
  FigureData d{"growth.csv", {"fitted OOR growth per order (0: peak-to-peak OOR), growth.csv; NaN: never / none"},
               {"order", "doubling_L_km", "doubling_R_km", "onset_L_km", "onset_R_km"}, {}};
  const double nan = std::nan("");
  for (int order = 0; order <= plotted_orders; ++order) {
    std::vector<double> r{double(order), nan, nan, nan, nan};
    for (const results::GrowthRow& row : g)
      if (row.order == order) {
        const double dd = row.fit.doubling_distance_km;
        r[std::size_t(1 + row.wheel)] = std::isfinite(dd) ? dd : nan;
        r[std::size_t(3 + row.wheel)] = row.fit.runaway_onset_km;
      }
    d.rows.push_back(r);
  }
  Figure fig{"growth", "growth", title + " - out-of-roundness growth", "", {}, 1000, 800};
  FigurePanel a = panel("doubling distance from the last point (best fit)", "order (0: peak-to-peak OOR)", "doubling distance [km]");
  a.settings = {"set logscale y", "set xtics 1"};
  a.series.push_back(xy_series("growth.csv", "order", "doubling_L_km", "points pt 7 ps 1.5 lc rgb " + c_blue, "left wheel"));
  a.series.push_back(xy_series("growth.csv", "order", "doubling_R_km", "points pt 6 ps 2 lc rgb " + c_orange, "right wheel"));
  FigurePanel b = panel("runaway onset", "order (0: peak-to-peak OOR)", "distance [km]");
  b.settings = {"set xtics 1"};
  b.series.push_back(xy_series("growth.csv", "order", "onset_L_km", "points pt 7 ps 1.5 lc rgb " + c_blue, "left wheel"));
  b.series.push_back(xy_series("growth.csv", "order", "onset_R_km", "points pt 6 ps 2 lc rgb " + c_orange, "right wheel"));
  // gnuplot refuses a panel without a single finite point: draw only the panels that have one
  bool has[2] = {false, false};
  for (const std::vector<double>& r : d.rows)
    for (std::size_t k = 0; k < 4; ++k) has[k / 2] = has[k / 2] || std::isfinite(r[k + 1]);
  if (has[0]) fig.panels.push_back(a);
  if (has[1]) fig.panels.push_back(b);
  if (fig.panels.empty()) {
    plotter.note("growth: no fit doubles and no order runs away, nothing to draw");
    return;
  }
  fig.caption = std::string("Fitted growth of the out-of-roundness (order 0) and of each harmonic order: the distance in "
                            "which the best fit doubles from its last value") +
                (has[1] ? ", and where the growth runs away (docs/model.md §15)." : "; no order runs away.");
  plotter.add(fig, {d});
}

}  // namespace

void plot_wear(Plotter& plotter, const fs::path& dir) {
  const ScenarioInfo info = read_scenario_info(dir / "summary.json");
  const std::string title = title_of(info, "wear");
  if (file_present(dir / "frictional_work.csv")) plot_work(plotter, title, dir / "frictional_work.csv");
  if (file_present(dir / "profiles.csv")) plot_egg(plotter, title, dir);
  if (file_present(dir / "wear_history.csv")) {
    const std::vector<results::WearHistoryRow> c = results::read_wear_history_csv((dir / "wear_history.csv").string());
    if (!c.empty()) {
      plot_harmonics(plotter, title, c);
      plot_wear_load(plotter, title, c);
    }
  }
  if (file_present(dir / "growth.csv")) {
    const std::vector<results::GrowthRow> g = results::read_growth_csv((dir / "growth.csv").string());
    if (!g.empty()) plot_growth(plotter, title, g);
  }
}

}  // namespace wheelset::figures::plot
