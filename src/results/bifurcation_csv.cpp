#include "wheelset/results/bifurcation_csv.hpp"

#include <stdexcept>

#include "wheelset/results/csv.hpp"

namespace wheelset::io {

namespace {
const std::vector<std::string> columns = {"direction", "speed",          "max_abs_y", "flange_fraction", "hunting",
                                          "section_points", "max_YQ",    "max_SumY",  "lift",            "derailed"};
}  // namespace

void write_bifurcation_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced) {
  write_csv(path, columns, sweep, [forced](CsvRow& r, const SweepPoint& sp) {
    const AttractorResult& a = sp.attractor;
    r.text(sp.down ? "down" : "up").number(sp.speed).number(a.max_abs_y).number(a.flange_fraction).flag(a.hunting);
    r.integer(static_cast<long long>(sp.section(forced).size())).number(a.max_YQ).number(a.max_SumY);
    r.flag(a.wheel_lift).flag(a.derailed);
  });
}

std::vector<SweepRow> read_bifurcation_csv(const std::string& path) {
  const CsvTable c = read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(columns);
  std::vector<SweepRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    const std::string_view d = c.cell(i, k[0]);
    if (d != "up" && d != "down")
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": direction must be up or down");
    v[i] = {d == "down",        c.number(i, k[1]), c.number(i, k[2]), c.number(i, k[3]), c.flag(i, k[4]),
            c.integer(i, k[5]), c.number(i, k[6]), c.number(i, k[7]), c.flag(i, k[8]),   c.flag(i, k[9])};
  }
  return v;
}

}  // namespace wheelset::io
