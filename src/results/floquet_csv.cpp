#include "wheelset/results/floquet_csv.hpp"

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {
std::vector<std::string> columns() {
  std::vector<std::string> c = {"speed", "converged", "max_modulus", "flange_events"};
  for (int k = 0; k < state_size; ++k) {
    c.push_back("mu" + std::to_string(k) + "_re");
    c.push_back("mu" + std::to_string(k) + "_im");
  }
  return c;
}

constexpr auto floquet_row = [](auto& r, const ForcedScanPoint& sp) {
  r.number(sp.speed).flag(sp.converged).number(sp.max_modulus).integer(sp.orbit.flange_events);
  for (const auto& z : sp.orbit.floquet.mu) r.number(z.real()).number(z.imag());
};
}  // namespace

void write_floquet_csv(const std::string& path, const std::vector<ForcedScanPoint>& scan) {
  io::write_csv(path, columns(), scan, floquet_row);
}

Table floquet_table(const std::vector<ForcedScanPoint>& scan) { return make_table(columns(), scan, floquet_row); }

std::vector<ForcedScanPoint> read_floquet_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(columns());
  std::vector<ForcedScanPoint> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    ForcedScanPoint& sp = v[i];
    sp.speed = c.number(i, k[0]);
    sp.converged = c.flag(i, k[1]);
    sp.max_modulus = c.number(i, k[2]);
    sp.orbit.flange_events = static_cast<long>(c.integer(i, k[3]));
    for (int m = 0; m < state_size; ++m)
      sp.orbit.floquet.mu[static_cast<std::size_t>(m)] = {c.number(i, k[4 + 2 * m]), c.number(i, k[5 + 2 * m])};
  }
  return v;
}

}  // namespace wheelset::results
