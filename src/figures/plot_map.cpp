// The stability map of `wheelset map` (map.csv [, gpe_limit.csv]) over speed and GPE,
// paper Fig. 5; the classes and safety flags of docs/model.md §10.

#include <algorithm>
#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/map_csv.hpp"

namespace wheelset::figures::plot {

namespace {

struct MapClassStyle {
  sweeps::MapClass map_class;
  const char* colour;
  const char* legend;
};
constexpr int map_class_count = 5;
const MapClassStyle map_classes[map_class_count] = {
    {sweeps::MapClass::stable, "'#2ca02c'", "stable (no flange contact)"},
    {sweeps::MapClass::forced_flange, "'#ffbf00'", "forced response with flange contact"},
    {sweeps::MapClass::bistable, "'#1f77b4'", "bistable (hunting from a disturbed state)"},
    {sweeps::MapClass::hunting, "'#d62728'", "hunting from rest"},
    {sweeps::MapClass::derailed, "'#000000'", "derailed / blow-up"},
};

FigureData gpe_limit_data(const fs::path& file) {
  FigureData lim{"stability_map_gpe_limit.csv", {"largest admissible GPE per speed (gpe_limit.csv); NaN: none admissible"},
                 {"speed_m_s", "gpe_limit_mm"}, {}};
  if (file_present(file))
    for (const sweeps::GpeLimit& l : results::read_gpe_limit_csv(file.string()))
      lim.rows.push_back({l.speed, l.any ? l.gpe_limit * 1e3 : nan});
  if (lim.rows.empty()) lim.rows.push_back({nan, nan});
  return lim;
}

}  // namespace

void plot_map(Plotter& plotter, const fs::path& dir) {
  const std::vector<sweeps::MapPoint> c = results::read_map_csv((dir / "map.csv").string());
  const std::vector<double> us = sorted_unique(pick(c, &sweeps::MapPoint::speed)), ug = sorted_unique(pick(c, &sweeps::MapPoint::gpe));
  FigureData d{"stability_map.csv", {"class codes: 0 stable, 1 forced_flange, 2 bistable, 3 hunting, 4 derailed; "
                                     "flag: Y/Q > 0.8, SumY > 10 kN + 2 N0/3 or wheel lift (docs/model.md §10.3, §10.4)"},
               {"speed_m_s", "gpe_mm", "half_dv", "half_de", "class", "flag"}, {}};
  std::vector<bool> present(map_class_count, false);
  for (const sweeps::MapPoint& q : c) {
    int k = map_class_count - 1;  // a point not computed is drawn as derailed
    for (int m = 0; m < map_class_count; ++m)
      if (q.map_class == map_classes[m].map_class) k = m;
    present[static_cast<std::size_t>(k)] = true;
    const bool flag = q.flag_YQ || q.flag_SumY || q.flag_lift || q.flag_unloading;
    d.rows.push_back({q.speed, q.gpe * 1e3, half_cell(us, q.speed), half_cell(ug, q.gpe) * 1e3, double(k), flag ? 1.0 : 0.0});
  }
  const double beta = c.empty() ? 0.0 : c.front().beta;
  Figure fig{"stability_map", "stability_map",
             "stability map over speed and GPE (e_L = e_R), beta = " + fmtg(beta * rad2deg) + " deg", "", {}, 1100, 700};
  FigurePanel p = panel("", "speed v [m/s]", "gravity point eccentricity e [mm]");
  p.settings = {"set key outside right top vertical opaque box", "unset grid"};
  if (!us.empty() && !ug.empty()) {
    p.x.min = us.front() - half_cell(us, us.front()), p.x.max = us.back() + half_cell(us, us.back());
    p.y.min = (ug.front() - half_cell(ug, ug.front())) * 1e3, p.y.max = (ug.back() + half_cell(ug, ug.back())) * 1e3;
  }
  for (const std::string& e : speed_marks(dir / "summary.json")) p.settings.push_back(e);
  for (int m = 0; m < map_class_count; ++m) {
    if (!present[static_cast<std::size_t>(m)]) continue;
    p.series.push_back(data_series("stability_map.csv",
                                   col("speed_m_s") + ":" + where("gpe_mm", "class", m) + ":" + col("half_dv") + ":" +
                                       col("half_de"),
                                   std::string("boxxyerror fs solid 0.85 noborder lc rgb ") + map_classes[m].colour,
                                   map_classes[m].legend));
  }
  p.series.push_back(data_series("stability_map.csv", col("speed_m_s") + ":" + where("gpe_mm", "flag", 1),
                                 "points pt 2 ps 0.8 lc rgb '#000000'",
                                 !c.empty() && c.front().has_unloading ? "safety flag (Y/Q, SumY, lift or dQ/Q > 0.6)"
                                                                       : "safety flag (Y/Q, SumY or lift)"));
  p.series.push_back(xy_series("stability_map_gpe_limit.csv", "speed_m_s", "gpe_limit_mm",
                                 "linespoints pt 5 ps 0.8 lw 2.5 lc rgb '#000000'", "GPE limit (largest admissible e)"));
  fig.panels.push_back(p);
  fig.caption = "Stability map: each cell is one (speed, GPE) point classified from a run from rest and one from a "
                "hunting state; crosses mark safety-limit flags; the black line is the GPE limit, the largest "
                "eccentricity with no instability, no flange contact and no flag at that speed.";
  plotter.add(fig, {d, gpe_limit_data(dir / "gpe_limit.csv")});
}

}  // namespace wheelset::figures::plot
