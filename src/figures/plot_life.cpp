// The life map of `wheelset life` (life.csv): the distance to the first reprofiling limit
// over the phase beta and the GPE, docs/model.md §19.

#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/life_csv.hpp"

namespace wheelset::figures::plot {

void plot_life(Plotter& plotter, const fs::path& dir) {
  const std::vector<wear::LifePoint> points = results::read_life_csv((dir / "life.csv").string());
  const std::vector<double> ub = sorted_unique(pick(points, &wear::LifePoint::beta));
  const std::vector<double> ug = sorted_unique(pick(points, &wear::LifePoint::gpe));
  FigureData d{"life_map.csv",
               {"distance to the first reprofiling limit (life.csv); reached 0: no limit within the run, which ended "
                "at its distance, the validity guard or a failure (docs/model.md §15, §19)"},
               {"beta_deg", "gpe_mm", "half_dbeta", "half_de", "distance_1000km", "reached"}, {}};
  for (const wear::LifePoint& q : points)
    d.rows.push_back({q.beta * rad2deg, q.gpe * 1e3, half_cell(ub, q.beta) * rad2deg, half_cell(ug, q.gpe) * 1e3,
                      q.distance / 1e6, wear::is_reprofiling_limit(q.end) ? 1.0 : 0.0});
  const double speed = points.empty() ? nan : points.front().speed;
  Figure fig{"life_map", "life_map",
             "distance to the reprofiling limit over phase and GPE (e_L = e_R), v = " + fmtg(speed, 5) + " m/s", "", {},
             1100, 700};
  FigurePanel p = panel("", "phase beta between the eccentric masses [deg]", "gravity point eccentricity e [mm]");
  p.settings = {"set key below opaque box", "unset grid",
                "set palette defined (0 '#d62728', 0.5 '#ffbf00', 1 '#2ca02c')",
                "set cblabel 'distance to the reprofiling limit [1000 km]'", "set cbrange [0:*]"};
  if (!ub.empty() && !ug.empty()) {
    p.x.min = (ub.front() - half_cell(ub, ub.front())) * rad2deg, p.x.max = (ub.back() + half_cell(ub, ub.back())) * rad2deg;
    p.y.min = (ug.front() - half_cell(ug, ug.front())) * 1e3, p.y.max = (ug.back() + half_cell(ug, ug.back())) * 1e3;
  }
  p.series.push_back(data_series(d.file,
                                 col("beta_deg") + ":" + col("gpe_mm") + ":" + col("half_dbeta") + ":" + col("half_de") +
                                     ":" + col("distance_1000km"),
                                 "boxxyerror fs solid 0.9 noborder lc palette", ""));
  p.series.push_back(data_series(d.file, col("beta_deg") + ":" + where("gpe_mm", "reached", 0),
                                 "points pt 2 ps 1 lc rgb '#000000'", "no limit reached: the distance the run ended at"));
  fig.panels.push_back(p);
  fig.caption = "Each cell is one wear run of the scenario with e_L = e_R = e and the phase beta, to its first "
                "reprofiling limit (OOR, harmonic amplitude or radius loss); the colour is the distance run until then. "
                "A cross marks a run that ended before any limit (at its requested distance, the validity guard or a "
                "failure): there the colour is a lower bound.";
  plotter.add(fig, {d});
}

}  // namespace wheelset::figures::plot
