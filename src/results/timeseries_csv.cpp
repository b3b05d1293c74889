#include "wheelset/results/timeseries_csv.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace wheelset::results {

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> c = {
      "t",    "x",    "y",    "psi",  "xdot", "ydot",     "psidot", "N_L",  "N_R",  "Fx_L",   "Fx_R",   "Fy_L",
      "Fy_R", "F_flange", "YQ_L", "YQ_R", "SumY", "P_L",  "P_R",    "yddot", "xi_x_L", "xi_x_R", "xi_y_L", "xi_y_R"};
  return c;
}

const std::string& timeseries_header() {
  static const std::string h = io::csv_header(timeseries_columns());
  return h;
}

const std::vector<std::string>& timeseries_vertical_columns() {
  static const std::vector<std::string> c = {"z",     "phi",   "dQ_L",  "dQ_R",  "z_r_L",
                                             "z_s_L", "z_b_L", "z_r_R", "z_s_R", "z_b_R"};
  return c;
}

std::vector<std::string> timeseries_columns_of(bool vertical) {
  std::vector<std::string> c = timeseries_columns();
  if (vertical) c.insert(c.end(), timeseries_vertical_columns().begin(), timeseries_vertical_columns().end());
  return c;
}

// z, phi, then dQ, then the track (the order of timeseries_vertical_columns)
TimeseriesVerticalValues timeseries_vertical_values(const Outputs& o) {
  return {o.vertical[0], o.vertical[1], o.dQ[0],       o.dQ[1],       o.vertical[2],
          o.vertical[3], o.vertical[4], o.vertical[5], o.vertical[6], o.vertical[7]};
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool vertical)
    : vertical_(vertical), file_(path, timeseries_columns_of(vertical)) {
  if (timeseries_columns().size() != timeseries_column_count ||
      timeseries_vertical_columns().size() != timeseries_vertical_column_count)
    throw std::logic_error("timeseries: column count");
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool vertical, SampleOutputsFn outputs,
                                   std::size_t state_size)
    : vertical_(vertical),
      file_(
          path, timeseries_columns_of(vertical),
          [vertical, outputs = std::move(outputs)](std::span<const double> record, std::span<double> row) {
            State x;
            Outputs o;
            if (!outputs(record[0], record.subspan(1), x, o)) return false;
            fill_row(row, record[0], x, o, vertical);
            return true;
          },
          1 + state_size) {}

void TimeseriesWriter::fill_row(std::span<double> row, double t, const State& x, const Outputs& o, bool vertical) {
  const TimeseriesValues lateral = timeseries_values(t, x, o);
  std::copy(lateral.begin(), lateral.end(), row.begin());
  if (vertical) {
    const TimeseriesVerticalValues v = timeseries_vertical_values(o);
    std::copy(v.begin(), v.end(), row.begin() + timeseries_column_count);
  }
}

void TimeseriesWriter::write(double t, const State& x, const Outputs& o) {
  // straight into the writer's ring: this runs once per sample on the run's thread
  file_.append_row([&](std::span<double> row) { fill_row(row, t, x, o, vertical_); });
}

TimeseriesValues timeseries_values(double t, const State& x, const Outputs& o) {
  return {t,       x[X],     x[Y],     x[PSI],   x[XDOT],  x[YDOT],
          x[PSIDOT], o.N[0], o.N[1],   o.Fx[0],  o.Fx[1],  o.Fy[0],
          o.Fy[1], o.F_flange, o.YQ[0], o.YQ[1], o.SumY,   o.P[0],
          o.P[1],  o.yddot,  o.xi_x[0], o.xi_x[1], o.xi_y[0], o.xi_y[1]};
}

void TimeseriesWriter::write(const TimeseriesValues& values) { file_.write_numbers(values); }

bool TimeseriesTable::has(std::string_view name) const noexcept {
  for (const std::string& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& TimeseriesTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw std::runtime_error("timeseries.csv: no column '" + std::string(name) + "'");
}

TimeseriesTable read_timeseries_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  for (const char* required : {"t", "x", "y", "psi", "xdot", "ydot", "psidot"})
    if (!c.has(required)) throw std::runtime_error(path + ": no column '" + required + "'");
  TimeseriesTable t;
  t.names = c.columns();
  for (const std::string& n : t.names) t.columns.push_back(c.numbers(n));
  return t;
}

}  // namespace wheelset::results
