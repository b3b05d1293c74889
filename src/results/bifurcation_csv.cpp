#include "wheelset/results/bifurcation_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {
const std::vector<std::string> columns = {"direction", "speed",          "max_abs_y", "flange_fraction", "hunting",
                                          "section_points", "max_YQ",    "max_SumY",  "lift",            "derailed"};

// A swept speed's row of the file and of its table.
auto bifurcation_row(bool forced) {
  return [forced](auto& r, const SweepPoint& sp) {
    const AttractorResult& a = sp.attractor;
    const SafetyEnvelope& e = a.envelope;
    r.text(sp.down ? "down" : "up").number(sp.speed).number(e.max_abs_y).number(e.flange_contact_fraction);
    r.flag(a.hunting);
    r.integer(static_cast<long long>(sp.section(forced).size())).number(e.max_YQ).number(e.max_SumY);
    r.flag(e.wheel_lift).flag(a.derailed);
  };
}
}  // namespace

void write_bifurcation_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced) {
  io::write_csv(path, columns, sweep, bifurcation_row(forced));
}

Table bifurcation_table(const std::vector<SweepPoint>& sweep, bool forced) {
  return make_table(columns, sweep, bifurcation_row(forced));
}

std::vector<SweepRow> read_bifurcation_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(columns);
  std::vector<SweepRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    const std::string_view d = c.cell(i, k[0]);
    if (d != "up" && d != "down")
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": direction must be up or down");
    SweepRow& r = v[i];
    r.down = d == "down";
    r.speed = c.number(i, k[1]);
    r.envelope.max_abs_y = c.number(i, k[2]);
    r.envelope.flange_contact_fraction = c.number(i, k[3]);
    r.hunting = c.flag(i, k[4]);
    r.section_points = c.integer(i, k[5]);
    r.envelope.max_YQ = c.number(i, k[6]);
    r.envelope.max_SumY = c.number(i, k[7]);
    r.envelope.wheel_lift = c.flag(i, k[8]);
    r.derailed = c.flag(i, k[9]);
  }
  return v;
}

}  // namespace wheelset::results
