#include "wheelset/results/creep_curve_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {
const std::vector<std::string> columns = {"xi_x", "xi_y", "phi", "Fx", "Fy", "Mz", "Fx_over_muN", "Fy_over_muN"};

std::vector<std::string> comments(Creepage swept) { return {std::string("swept = ") + to_string(swept)}; }

// The rows of the file and of its table, one per swept value.
template <class Writer>  // CsvWriter or TableWriter
void write_creep_rows(Writer& w, const std::vector<CreepPoint>& rows) {
  typename Writer::Row row;
  for (const CreepPoint& r : rows) {
    row.clear();
    for (double v : {r.xi_x, r.xi_y, r.phi, r.Fx, r.Fy, r.Mz, r.Fx_over_muN, r.Fy_over_muN}) row.number(v);
    w.write(row);
  }
}
}  // namespace

void write_creep_curve_csv(const std::string& path, Creepage swept, const std::vector<CreepPoint>& rows) {
  io::CsvWriter w(path, columns, comments(swept));
  write_creep_rows(w, rows);
  w.commit();
}

Table creep_curve_table(Creepage swept, const std::vector<CreepPoint>& rows) {
  TableWriter w(columns, comments(swept));
  write_creep_rows(w, rows);
  return std::move(w).take();
}

std::vector<CreepPoint> read_creep_curve_csv(const std::string& path, Creepage* swept) {
  const io::CsvTable t = io::read_csv(path);
  const std::vector<std::size_t> c = t.column_indices(columns);
  if (swept != nullptr) {
    bool named = false;
    for (const std::string& line : t.comments())
      if (line.rfind("swept = ", 0) == 0) named = parse_creepage(line.substr(8), *swept);
    if (!named) throw std::runtime_error(path + ": no comment line \"swept = xi_x | xi_y | phi\"");
  }
  std::vector<CreepPoint> rows(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) {
    CreepPoint& r = rows[i];
    double* field[] = {&r.xi_x, &r.xi_y, &r.phi, &r.Fx, &r.Fy, &r.Mz, &r.Fx_over_muN, &r.Fy_over_muN};
    for (std::size_t k = 0; k < columns.size(); ++k) *field[k] = t.number(i, c[k]);
  }
  return rows;
}

}  // namespace wheelset::results
