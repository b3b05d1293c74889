// The GPE tolerance over every phase (tolerance.csv, tolerance_phases.csv of `wheelset
// tolerance`) and the Monte Carlo violation probability (mc_probability.csv,
// mc_convergence.csv), docs/model.md §16.

#include <algorithm>
#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/monte_carlo_csv.hpp"
#include "wheelset/results/tolerance_csv.hpp"

namespace wheelset::figures::plot {

namespace {

// Up to this many speeds get their own curve of e_lim over beta (a legend stays readable).
constexpr std::size_t max_phase_curves = 8;

std::vector<double> distinct_speeds(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

const std::string palette[max_phase_curves] = {c_blue, c_orange, c_green, c_red, c_grey,
                                               "'#9467bd'", "'#8c564b'", "'#e377c2'"};

// The one-wheel limit of a speed [m] (NaN if it was not searched).
double one_wheel_limit(const std::vector<results::SpeedPhaseLimit>& phases, double speed) {
  for (const results::SpeedPhaseLimit& s : phases)
    if (s.speed == speed && s.limit.worst_case == sweeps::WorstCase::one_wheel) return s.limit.e_lim;
  return nan;
}

FigurePanel phase_panel(const std::vector<results::SpeedPhaseLimit>& phases, FigureData& data) {
  FigurePanel p = panel("limit per phase, equal eccentricities on both wheels",
                        "phase beta between the eccentric masses [deg]", "largest admissible e [mm]");
  p.x.min = 0.0, p.x.max = 180.0;
  p.settings = {"set key bottom right opaque box"};
  std::vector<double> speeds;
  for (const results::SpeedPhaseLimit& s : phases)
    if (s.limit.worst_case == sweeps::WorstCase::both_wheels) speeds.push_back(s.speed);
  speeds = distinct_speeds(speeds);
  if (speeds.size() > max_phase_curves) speeds.resize(max_phase_curves);
  for (const results::SpeedPhaseLimit& s : phases) {
    const auto it = std::find(speeds.begin(), speeds.end(), s.speed);
    if (s.limit.worst_case != sweeps::WorstCase::both_wheels || it == speeds.end()) continue;
    data.rows.push_back({double(it - speeds.begin()), s.limit.beta * rad2deg, s.limit.e_lim * 1e3});
  }
  for (std::size_t k = 0; k < speeds.size(); ++k)
    p.series.push_back(data_series(data.file, col("beta_deg") + ":" + where("e_lim_mm", "speed_index", double(k)),
                                   "linespoints pt 7 ps 0.6 lw 1.5 lc rgb " + palette[k],
                                   "v = " + fmtg(speeds[k], 4) + " m/s"));
  if (data.rows.empty()) data.rows.push_back({nan, nan, nan});
  return p;
}

}  // namespace

void plot_tolerance(Plotter& plotter, const fs::path& dir) {
  const auto results = results::read_tolerance_csv((dir / "tolerance.csv").string());
  const fs::path phase_file = dir / "tolerance_phases.csv";
  const auto phases = file_present(phase_file) ? results::read_tolerance_phases_csv(phase_file.string())
                                               : std::vector<results::SpeedPhaseLimit>{};
  FigureData d{"gpe_tolerance.csv",
               {"e_tol: over every phase and the one-wheel vertex; e_ref: e_L = e_R at the reference phase; "
                "e_one: e_L = e, e_R = 0; NaN: none admissible"},
               {"speed_m_s", "e_tol_mm", "e_ref_mm", "e_one_mm"}, {}};
  for (const sweeps::ToleranceResult& r : results)
    d.rows.push_back({r.speed, r.any ? r.e_tol * 1e3 : nan, r.any ? r.e_limit_reference_beta * 1e3 : nan,
                      r.any ? one_wheel_limit(phases, r.speed) * 1e3 : nan});
  const double beta_ref = results.empty() ? 0.0 : results.front().reference_beta;
  Figure fig{"gpe_tolerance", "gpe_tolerance", "GPE tolerance over every mounting phase", "", {}, 1000, 900};
  FigurePanel top = panel("", "speed v [m/s]", "admissible gravity point eccentricity [mm]");
  top.settings = {"set key bottom left opaque box"};
  top.y.min = 0.0;
  top.series.push_back(xy_series(d.file, "speed_m_s", "e_tol_mm", "linespoints pt 5 ps 0.8 lw 2.5 lc rgb " + c_red,
                                 "tolerance: every phase, either wheel up to it"));
  top.series.push_back(xy_series(d.file, "speed_m_s", "e_ref_mm", "linespoints pt 4 ps 0.8 lw 1.5 dt 2 lc rgb " + c_blue,
                                 "one phase, beta = " + fmtg(beta_ref * rad2deg) + " deg, equal on both wheels (as the map)"));
  top.series.push_back(xy_series(d.file, "speed_m_s", "e_one_mm", "linespoints pt 6 ps 0.8 lw 1.5 dt 3 lc rgb " + c_green,
                                 "one wheel eccentric alone"));
  fig.panels.push_back(top);
  FigureData phase_data{"gpe_tolerance_phases.csv", {"e_lim over the phase, per speed (speed_index into the legend)"},
                        {"speed_index", "beta_deg", "e_lim_mm"}, {}};
  fig.panels.push_back(phase_panel(phases, phase_data));
  fig.caption = "Top: the largest GPE tolerance that holds for every mounting phase (red), the limit at one phase "
                "(blue, dashed) and with one wheel eccentric alone (green, dotted). Bottom: the limit over the phase at each speed; its minimum is the worst phase. "
                "Each limit is a bisection in e over runs from rest and from a hunting state (docs/model.md §16); a speed "
                "without any admissible GPE is left blank.";
  plotter.add(fig, {d, phase_data});
}

void plot_monte_carlo(Plotter& plotter, const fs::path& dir) {
  const auto probability = results::read_mc_probability_csv((dir / "mc_probability.csv").string());
  FigureData d{"violation_probability.csv", {"probability that any criterion is violated, 95 % Wilson interval"},
               {"speed_m_s", "p", "lo", "hi"}, {}};
  for (const sweeps::ViolationProbability& q : probability)
    d.rows.push_back({q.speed, q.probability.p, q.probability.lo, q.probability.hi});
  Figure fig{"violation_probability", "violation_probability", "Monte Carlo: probability of a violated criterion", "",
             {}, 1000, 900};
  FigurePanel top = panel("", "speed v [m/s]", "probability of a violation [-]");
  top.y.min = 0.0, top.y.max = 1.0;
  top.settings = {"set key top left opaque box"};
  top.series.push_back(data_series(d.file, col("speed_m_s") + ":" + col("p") + ":" + col("lo") + ":" + col("hi"),
                                   "yerrorlines pt 7 ps 0.8 lw 2 lc rgb " + c_red, "estimate with 95 % Wilson interval"));
  fig.panels.push_back(top);
  FigureData conv{"violation_convergence.csv", {"the estimate after the first n samples (speed_index into the legend)"},
                  {"speed_index", "n", "p", "lo", "hi"}, {}};
  FigurePanel bottom = panel("convergence", "samples n", "probability of a violation [-]");
  bottom.x.log = true;
  bottom.y.min = 0.0, bottom.y.max = 1.0;
  const std::string conv_file = (dir / "mc_convergence.csv").string();
  const auto rows = file_present(conv_file) ? results::read_mc_probability_csv(conv_file) : std::vector<sweeps::ViolationProbability>{};
  std::vector<double> speeds = distinct_speeds(pick(rows, &sweeps::ViolationProbability::speed));
  if (speeds.size() > max_phase_curves) speeds.resize(max_phase_curves);
  for (const sweeps::ViolationProbability& q : rows) {
    const auto it = std::find(speeds.begin(), speeds.end(), q.speed);
    if (it != speeds.end())
      conv.rows.push_back({double(it - speeds.begin()), double(q.samples), q.probability.p, q.probability.lo,
                           q.probability.hi});
  }
  for (std::size_t k = 0; k < speeds.size(); ++k)
    bottom.series.push_back(data_series(conv.file,
                                        col("n") + ":" + where("p", "speed_index", double(k)) + ":" + col("lo") + ":" +
                                            col("hi"),
                                        "yerrorlines pt 7 ps 0.5 lw 1.5 lc rgb " + palette[k],
                                        "v = " + fmtg(speeds[k], 4) + " m/s"));
  if (conv.rows.empty()) conv.rows.push_back({nan, nan, nan, nan, nan});
  fig.panels.push_back(bottom);
  fig.caption = "Top: the probability that a wheelset drawn from the manufacturing distribution, mounted at a uniform "
                "random phase, violates any criterion of the stability map, with its 95 % Wilson interval. Bottom: the "
                "estimate as the samples add up (docs/model.md §16.2).";
  plotter.add(fig, {d, conv});
}

}  // namespace wheelset::figures::plot
