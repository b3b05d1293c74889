// The bifurcation diagram of `wheelset bifurcation` (bifurcation.csv, poincare.csv
// [, branch.csv]), and its pieces shared with the paper's Fig. 6.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "plot_common.hpp"
#include "wheelset/results/bifurcation_csv.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/poincare_csv.hpp"

namespace wheelset::figures {

using plot::c_blue;
using plot::c_green;
using plot::c_grey;
using plot::c_orange;
using plot::c_red;
using plot::col;
using plot::data_series;
using plot::xy_series;
using plot::fmtg;
using plot::nan;
using plot::pick;

std::string vertical_marker(double x, const std::string& label) {
  return "set arrow from " + fmtg(x, 8) + ", graph 0 to " + fmtg(x, 8) + ", graph 1 nohead dt 2 lw 1.5 lc rgb " +
         c_grey + "; set label " + gnuplot_quote(label) + " at " + fmtg(x, 8) +
         ", graph 0.03 left rotate by 90 offset -0.7,0 textcolor rgb " + c_grey;
}

void add_keyed_vertical_marker(FigurePanel& p, double x, const std::string& label, int style) {
  static const char* const dashes[] = {"2", "4", "5"};
  static const char* const colours[] = {"'#555555'", "'#d62728'", "'#2ca02c'"};
  const std::size_t k = static_cast<std::size_t>(style) % 3;
  const std::string look = std::string("dt ") + dashes[k] + " lw 1.5 lc rgb " + colours[k];
  p.settings.push_back("set arrow from " + fmtg(x, 8) + ", graph 0 to " + fmtg(x, 8) + ", graph 1 nohead " + look);
  p.series.push_back({"", "NaN", "lines " + look, label});  // the key entry only
}

void add_bifurcation_series(FigurePanel& p, const std::string& file_prefix, const std::string& legend_suffix,
                            bool with_branch) {
  const std::string ext = file_prefix + "_extrema.csv", sec = file_prefix + "_sections.csv",
                    br = file_prefix + "_branch.csv";
  p.series.push_back(xy_series(sec, "speed_m_s", "y_up_mm", "points pt 7 ps 0.3 lc rgb " + c_blue, ""));
  p.series.push_back(xy_series(sec, "speed_m_s", "y_down_mm", "points pt 7 ps 0.3 lc rgb " + c_orange, ""));
  p.series.push_back(xy_series(ext, "speed_m_s", "up_max_y_mm", "points pt 7 ps 1.1 lc rgb " + c_blue,
                                 "sweep up, max |y|" + legend_suffix));
  p.series.push_back(xy_series(ext, "speed_m_s", "down_max_y_mm", "points pt 6 ps 1.6 lw 1.5 lc rgb " + c_orange,
                                 "sweep down, max |y|" + legend_suffix));
  if (with_branch) {
    p.series.push_back(xy_series(br, "speed_m_s", "stable_mm", "lines lw 2.5 lc rgb " + c_green,
                                   "stable limit cycle (continuation)"));
    p.series.push_back(xy_series(br, "speed_m_s", "unstable_mm", "lines lw 2 dt 2 lc rgb " + c_red,
                                   "unstable limit cycle (continuation)"));
  }
}

std::vector<FigureData> bifurcation_figure_data(const std::string& result_dir, const std::string& prefix,
                                                bool& with_branch) {
  const plot::fs::path dir(result_dir);
  const std::vector<results::SweepRow> c = results::read_bifurcation_csv((dir / "bifurcation.csv").string());
  FigureData ext{prefix + "_extrema.csv", {"max |y| of the attractor reached at each speed, by sweep direction"},
                 {"speed_m_s", "up_max_y_mm", "down_max_y_mm"}, {}};
  for (const results::SweepRow& r : c)
    ext.rows.push_back({r.speed, r.down ? nan : r.envelope.max_abs_y * 1e3, r.down ? r.envelope.max_abs_y * 1e3 : nan});
  FigureData sec{prefix + "_sections.csv", {"lateral displacement y of the Poincare section points, by sweep direction"},
                 {"speed_m_s", "y_up_mm", "y_down_mm"}, {}};
  const plot::fs::path sections = dir / "poincare.csv";
  if (plot::file_present(sections) && results::is_sweep_sections_csv(sections.string())) {
    // at most 200 points per speed and direction keep the file small
    std::map<std::pair<bool, double>, int> count;
    for (const results::SweepSectionRow& q : results::read_sweep_sections_csv(sections.string())) {
      if (++count[{q.down, q.speed}] > 200) continue;
      const double y = q.point.x[Y] * 1e3;
      sec.rows.push_back({q.speed, q.down ? nan : y, q.down ? y : nan});
    }
  }
  if (sec.rows.empty()) sec.rows.push_back({nan, nan, nan});
  std::vector<FigureData> out{ext, sec};
  with_branch = false;
  if (plot::file_present(dir / "branch.csv")) {
    const std::vector<BranchPoint> b = results::read_branch_csv((dir / "branch.csv").string());
    if (!b.empty()) {
      out.push_back(plot::branch_figure_data(prefix + "_branch.csv",
                                             "continuation branch of the hunting cycle; NaN splits stable/unstable",
                                             pick(b, &BranchPoint::speed), pick(b, &BranchPoint::amplitude),
                                             pick(b, &BranchPoint::stable)));
      with_branch = true;
    }
  }
  return out;
}

namespace plot {

void plot_bifurcation(Plotter& plotter, const fs::path& dir) {
  const fs::path summary_path = dir / "summary.json";
  const ScenarioInfo info = read_scenario_info(summary_path);
  // bifurcation's summary.json holds no parameters, but it names the section
  const nlohmann::json summary = read_optional_json_object(summary_path);
  std::string section = "Poincare";
  if (summary.is_object() && summary.contains("section") && summary["section"].is_string())
    section = summary["section"].get<std::string>();
  bool br = false;
  const std::vector<FigureData> data = bifurcation_figure_data(dir.string(), "bifurcation", br);
  Figure fig{"bifurcation", "bifurcation", title_of(info, "bifurcation diagram"), "", {}, 1000, 650};
  FigurePanel p = panel("", "speed v [m/s]", "lateral displacement y [mm]");
  p.settings = speed_marks(summary_path);
  p.settings.insert(p.settings.begin(), "set key top left opaque box");
  add_bifurcation_series(p, "bifurcation", "", br);
  fig.panels.push_back(p);
  fig.caption = "Bifurcation diagram: max |y| of the attractor at each speed for the sweep up from rest (filled, blue) "
                "and down from a hunting state (open, orange), with the Poincare section points (" + section +
                ", small dots)" + (br ? " and the continuation branch, stable solid, unstable dashed." : ".");
  plotter.add(fig, data);
}

}  // namespace plot

}  // namespace wheelset::figures
