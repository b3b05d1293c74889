#include "wheelset/results/reprofiling_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {

const std::vector<std::string> reprofiling_columns = {
    "reprofiling",  "step",           "trigger",         "distance_km",     "interval_km", "worn_mass_L",
    "worn_mass_R",  "machined_mass_L", "machined_mass_R", "radius_after"};

// Row `i` (from 0) of the file and of its table.
auto reprofiling_row(const std::vector<wear::Reprofiling>& rows) {
  return [&rows](auto& r, std::size_t i) {
    const wear::Reprofiling& e = rows[i];
    r.integer(static_cast<long long>(i) + 1).integer(e.step).text(wear::to_string(e.trigger));
    for (double v : {e.distance / 1000.0, e.interval / 1000.0, e.worn_mass[0], e.worn_mass[1], e.machined_mass[0],
                     e.machined_mass[1], e.radius_after})
      r.number(v);
  };
}

}  // namespace

void write_reprofiling_csv(const std::string& path, const std::vector<wear::Reprofiling>& rows) {
  io::write_csv_rows(path, reprofiling_columns, rows.size(), reprofiling_row(rows));
}

Table reprofiling_table(const std::vector<wear::Reprofiling>& rows) {
  return make_table_rows(reprofiling_columns, rows.size(), reprofiling_row(rows));
}

std::vector<wear::Reprofiling> read_reprofiling_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(reprofiling_columns);
  std::vector<wear::Reprofiling> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    wear::Reprofiling& e = v[i];
    e.step = static_cast<long>(c.integer(i, k[1]));
    if (!wear::parse_wear_end(c.cell(i, k[2]), e.trigger) || !wear::is_reprofiling_limit(e.trigger))
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": unknown reprofiling trigger");
    e.distance = 1000.0 * c.number(i, k[3]);
    e.interval = 1000.0 * c.number(i, k[4]);
    double* fields[] = {&e.worn_mass[0], &e.worn_mass[1], &e.machined_mass[0], &e.machined_mass[1], &e.radius_after};
    std::size_t j = 5;
    for (double* p : fields) *p = c.number(i, k[j++]);
  }
  return v;
}

}  // namespace wheelset::results
