#include "wheelset/results/growth_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {

const std::vector<std::string> growth_columns = {"wheel",       "order",           "model",
                                                 "a",           "b",               "c",
                                                 "rms_residual", "growth_rate",    "exponential_rate",
                                                 "doubling_distance_km", "runaway_onset_km", "points"};
const char* side[2] = {"L", "R"};

// A wheel's and order's row of the file and of its table.
constexpr auto growth_row = [](auto& r, const GrowthRow& g) {
  const wear::GrowthFit& f = g.fit;
  r.text(side[g.wheel]).integer(g.order).text(wear::to_string(f.model));
  for (double v : {f.coefficients[0], f.coefficients[1], f.coefficients[2], f.rms_residual, f.growth_rate,
                   f.exponential_rate, f.doubling_distance_km, f.runaway_onset_km})
    r.number(v);
  r.integer(f.points);
};

}  // namespace

void write_growth_csv(const std::string& path, const std::vector<GrowthRow>& rows) {
  io::write_csv(path, growth_columns, rows, growth_row);
}

Table growth_table(const std::vector<GrowthRow>& rows) { return make_table(growth_columns, rows, growth_row); }

std::vector<GrowthRow> read_growth_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(growth_columns);
  std::vector<GrowthRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    GrowthRow& g = v[i];
    const std::string_view w = c.cell(i, k[0]);
    if (w != "L" && w != "R") throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": wheel must be L or R");
    g.wheel = w == "L" ? 0 : 1;
    g.order = static_cast<int>(c.integer(i, k[1]));
    if (!wear::parse_growth_model(c.cell(i, k[2]), g.fit.model))
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": unknown growth model");
    wear::GrowthFit& f = g.fit;
    double* fields[] = {&f.coefficients[0], &f.coefficients[1], &f.coefficients[2], &f.rms_residual,
                        &f.growth_rate, &f.exponential_rate, &f.doubling_distance_km, &f.runaway_onset_km};
    std::size_t j = 3;
    for (double* p : fields) *p = c.number(i, k[j++]);
    f.points = static_cast<int>(c.integer(i, k[j]));
  }
  return v;
}

}  // namespace wheelset::results
