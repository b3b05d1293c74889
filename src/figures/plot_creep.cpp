// The creep curve of one contact patch (creep_curve.csv and creep.json of `wheelset creep
// --sweep`, docs/contact.md, docs/model.md §13): the force ratios and the spin moment over
// the swept creepage.

#include <cmath>
#include <string>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/creep_curve_csv.hpp"
#include "wheelset/results/creep_json.hpp"

namespace wheelset::figures::plot {

namespace {

std::string creepage_label(Creepage c) {
  switch (c) {
    case Creepage::xi_x: return "longitudinal creepage xi_x [-]";
    case Creepage::xi_y: return "lateral creepage xi_y [-]";
    case Creepage::phi: return "spin creepage phi [1/m]";
  }
  return "";
}

}  // namespace

void plot_creep(Plotter& plotter, const fs::path& dir) {
  Creepage swept = Creepage::xi_y;
  const auto rows = results::read_creep_curve_csv((dir / "creep_curve.csv").string(), &swept);
  const fs::path json = dir / "creep.json";
  std::string law = "creep law";
  std::string patch;
  if (file_present(json)) {
    const results::CreepJson c = results::read_creep_json(json.string());
    law = to_string(c.law);
    patch = ", a = " + fmtg(c.a * 1e3) + " mm, b = " + fmtg(c.b * 1e3) + " mm, N = " + fmtg(c.N * 1e-3) +
            " kN, mu = " + fmtg(c.mu);
  }
  const std::size_t s = static_cast<std::size_t>(swept);
  FigureData d{"creep_curve_plot.csv", {"force ratios and spin moment over the swept creepage"},
               {"swept", "Fx_over_muN", "Fy_over_muN", "Mz_N_m"}, {}};
  bool any_moment = false;
  for (const CreepPoint& r : rows) {
    const double x[3] = {r.xi_x, r.xi_y, r.phi};
    d.rows.push_back({x[s], r.Fx_over_muN, r.Fy_over_muN, r.Mz});
    any_moment = any_moment || r.Mz != 0.0;
  }
  Figure fig{"creep_curve", "creep_curve", "Creep curve: " + law + patch, "", {}, 1000, any_moment ? 900 : 600};
  FigurePanel forces = panel("", creepage_label(swept), "creep force / (mu N) [-]");
  forces.settings = {"set key top right opaque box", "set xzeroaxis", "set yzeroaxis"};
  forces.series.push_back(xy_series(d.file, "swept", "Fx_over_muN", "lines lw 2.5 lc rgb " + c_blue, "F_x / (mu N)"));
  forces.series.push_back(xy_series(d.file, "swept", "Fy_over_muN", "lines lw 2.5 dt 2 lc rgb " + c_orange, "F_y / (mu N)"));
  fig.panels.push_back(forces);
  if (any_moment) {
    FigurePanel moment = panel("spin moment", creepage_label(swept), "M_z [N m]");
    moment.settings = {"set xzeroaxis", "set yzeroaxis"};
    moment.series.push_back(xy_series(d.file, "swept", "Mz_N_m", "lines lw 2 lc rgb " + c_green, "M_z"));
    fig.panels.push_back(moment);
  }
  fig.caption = "The force on the wheelset of one contact patch over the swept creepage, the other creepages held "
                "(docs/model.md §13). The force opposes the creepage; |F| <= mu N for every law but Kalker's linear "
                "theory, which does not saturate.";
  plotter.add(fig, {d});
}

}  // namespace wheelset::figures::plot
