#include "wheelset/results/branch_csv.hpp"


#include "wheelset/io/csv.hpp"
#include "wheelset/results/named_cell.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {

std::vector<std::string> branch_columns() {
  std::vector<std::string> c = {"index",  "speed",          "period",      "amplitude",        "arclength",
                                "stable", "max_multiplier", "bifurcation", "newton_iterations"};
  for (int k = 0; k < state_size; ++k) {
    c.push_back("mu" + std::to_string(k) + "_re");
    c.push_back("mu" + std::to_string(k) + "_im");
  }
  for (int k = 0; k < state_size; ++k) c.push_back("x0_" + std::string(state_names[k]));
  return c;
}

// Row i of the file and of its table.
auto branch_row(const std::vector<BranchPoint>& branch) {
  return [&branch](auto& r, std::size_t i) {
    const BranchPoint& b = branch[i];
    r.integer(static_cast<long long>(i)).number(b.speed).number(b.period).number(b.amplitude).number(b.arclength);
    r.flag(b.stable).number(b.floquet.max_modulus).text(to_string(b.bifurcation));
    r.integer(b.newton_iterations);
    for (const auto& z : b.floquet.mu) r.number(z.real()).number(z.imag());
    for (int k = 0; k < state_size; ++k) r.number(b.x0[k]);
  };
}

}  // namespace

void write_branch_csv(const std::string& path, const std::vector<BranchPoint>& branch) {
  io::write_csv_rows(path, branch_columns(), branch.size(), branch_row(branch));
}

Table branch_table(const std::vector<BranchPoint>& branch) {
  return make_table_rows(branch_columns(), branch.size(), branch_row(branch));
}

std::vector<BranchPoint> read_branch_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(branch_columns());
  std::vector<BranchPoint> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    BranchPoint& b = v[i];
    b.speed = c.number(i, k[1]);
    b.period = c.number(i, k[2]);
    b.amplitude = c.number(i, k[3]);
    b.arclength = c.number(i, k[4]);
    b.stable = c.flag(i, k[5]);
    b.floquet.max_modulus = c.number(i, k[6]);
    b.bifurcation = named_cell<CycleBifurcation>(c, i, k[7]);
    b.newton_iterations = static_cast<int>(c.integer(i, k[8]));
    for (int m = 0; m < state_size; ++m)
      b.floquet.mu[static_cast<std::size_t>(m)] = {c.number(i, k[9 + 2 * m]), c.number(i, k[10 + 2 * m])};
    for (int m = 0; m < state_size; ++m) b.x0[m] = c.number(i, k[9 + 2 * state_size + m]);
  }
  return v;
}

}  // namespace wheelset::results
