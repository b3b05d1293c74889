#include "wheelset/results/parameter_study_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/named_cell.hpp"

namespace wheelset::results {

namespace {

// The columns after the parameter's own; the last three only with --nonlinear.
const std::vector<std::string> linear_columns = {"v_cr", "hunting_frequency_hz"};
const std::vector<std::string> nonlinear_columns = {"v_lim_continuation", "criticality", "v_lim_ramp"};

void fill_row(io::CsvRow& r, const ParameterStudyRow& q, bool nonlinear) {
  r.number(q.value).number(q.v_cr).number(q.hunting_frequency_hz);
  if (nonlinear) r.number(q.v_lim_continuation).text(to_string(q.criticality)).number(q.v_lim_ramp);
}

std::vector<ParameterStudyRow> rows_from(const io::CsvTable& c, bool nonlinear) {
  const std::size_t kv = c.column("v_cr"), kf = c.column("hunting_frequency_hz");
  std::vector<ParameterStudyRow> rows(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    ParameterStudyRow& q = rows[i];
    q.value = c.number(i, 0);
    q.v_cr = c.number(i, kv);
    q.hunting_frequency_hz = c.number(i, kf);
    if (nonlinear) {
      q.v_lim_continuation = c.number(i, c.column("v_lim_continuation"));
      q.criticality = named_cell<HopfCriticality>(c, i, c.column("criticality"));
      q.v_lim_ramp = c.number(i, c.column("v_lim_ramp"));
    }
  }
  return rows;
}

std::vector<std::string> columns_of(const std::string& parameter, bool nonlinear) {
  std::vector<std::string> columns = {parameter};
  columns.insert(columns.end(), linear_columns.begin(), linear_columns.end());
  if (nonlinear) columns.insert(columns.end(), nonlinear_columns.begin(), nonlinear_columns.end());
  return columns;
}

}  // namespace

void write_parameter_study_csv(const std::string& path, const std::string& parameter, bool nonlinear,
                               const std::vector<ParameterStudyRow>& rows) {
  io::write_csv(path, columns_of(parameter, nonlinear), rows,
            [nonlinear](io::CsvRow& r, const ParameterStudyRow& q) { fill_row(r, q, nonlinear); });
}

ParameterStudy read_parameter_study_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  if (c.columns().size() < 3) throw std::runtime_error(path + ": fewer than 3 columns");
  ParameterStudy s;
  s.parameter = c.columns()[0];
  s.nonlinear = c.has("criticality");
  s.rows = rows_from(c, s.nonlinear);
  return s;
}

std::string parameter_study_record(const ParameterStudyRow& q) {
  return io::csv_row_text(q, [](io::CsvRow& r, const ParameterStudyRow& row) { fill_row(r, row, true); });
}

std::vector<ParameterStudyRow> parse_parameter_study_records(std::string_view lines, const std::string& where) {
  return rows_from(io::parse_csv_rows(columns_of("value", true), lines, where), true);
}

}  // namespace wheelset::results
