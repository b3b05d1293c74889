#include "wheelset/results/poincare_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {

std::vector<std::string> columns(bool sweep) {
  std::vector<std::string> c;
  if (sweep) c = {"direction", "speed"};
  c.push_back("section");
  c.push_back("t");
  for (int k = 0; k < state_size; ++k) c.emplace_back(state_names[k]);
  return c;
}

template <class Row>  // CsvRow or TableRow
void put(Row& r, SectionKind kind, const SectionPoint& q) {
  r.text(to_string(kind)).number(q.t);
  for (int k = 0; k < state_size; ++k) r.number(q.x[k]);
}

SectionKind kind_at(const io::CsvTable& c, std::size_t row, std::size_t column) {
  if (const std::optional<SectionKind> k = parse<SectionKind>(c.cell(row, column))) return *k;
  throw std::runtime_error(c.path() + ":" + std::to_string(c.line(row)) + ": section must be stroboscopic or ydot0");
}

// Reads the section columns of a row, from column k[first] on.
SectionPoint point_at(const io::CsvTable& c, std::size_t row, const std::vector<std::size_t>& k, std::size_t first) {
  SectionPoint q;
  q.t = c.number(row, k[first]);
  for (int m = 0; m < state_size; ++m) q.x[m] = c.number(row, k[first + 1 + static_cast<std::size_t>(m)]);
  return q;
}

std::vector<std::size_t> indices(const io::CsvTable& c, bool sweep) { return c.column_indices(columns(sweep)); }

// The rows of a sweep's file and of its table: every section point of every speed.
template <class Writer>  // CsvWriter or TableWriter
void write_sweep_section_rows(Writer& w, const std::vector<SweepPoint>& sweep, bool forced) {
  typename Writer::Row r;
  for (const SweepPoint& sp : sweep)
    for (const SectionPoint& q : sp.section(forced)) {
      r.clear();
      r.text(sp.down ? "down" : "up").number(sp.speed);
      put(r, section_kind(forced), q);
      w.write(r);
    }
}

}  // namespace

void write_sweep_sections_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced) {
  io::CsvWriter w(path, columns(true));
  write_sweep_section_rows(w, sweep, forced);
  w.commit();
}

Table sweep_sections_table(const std::vector<SweepPoint>& sweep, bool forced) {
  TableWriter w(columns(true));
  write_sweep_section_rows(w, sweep, forced);
  return std::move(w).take();
}

std::vector<SweepSectionRow> read_sweep_sections_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = indices(c, true);
  std::vector<SweepSectionRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    const std::string_view d = c.cell(i, k[0]);
    if (d != "up" && d != "down")
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": direction must be up or down");
    v[i] = {d == "down", c.number(i, k[1]), kind_at(c, i, k[2]), point_at(c, i, k, 3)};
  }
  return v;
}

void write_run_sections_csv(const std::string& path, const RunSections& s) {
  io::write_csv(path, columns(false), s.points, [&](auto& r, const SectionPoint& q) { put(r, s.kind, q); });
}

RunSections read_run_sections_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = indices(c, false);
  RunSections s;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    s.kind = kind_at(c, i, k[0]);
    s.points.push_back(point_at(c, i, k, 1));
  }
  return s;
}

bool is_sweep_sections_csv(const std::string& path) { return io::read_csv(path).has("direction"); }

}  // namespace wheelset::results
