#include "wheelset/results/parameter_study_csv.hpp"

#include <stdexcept>

#include "wheelset/results/csv.hpp"

namespace wheelset::io {

void write_parameter_study_csv(const std::string& path, const std::string& parameter, bool nonlinear,
                               const std::vector<ParameterStudyRow>& rows) {
  std::vector<std::string> columns = {parameter, "v_cr", "hunting_frequency_hz"};
  if (nonlinear) columns.insert(columns.end(), {"v_lim_continuation", "criticality", "v_lim_ramp"});
  write_csv(path, columns, rows, [nonlinear](CsvRow& r, const ParameterStudyRow& q) {
    r.number(q.value).number(q.v_cr).number(q.hunting_frequency_hz);
    if (nonlinear) r.number(q.v_lim_continuation).text(q.criticality).number(q.v_lim_ramp);
  });
}

ParameterStudy read_parameter_study_csv(const std::string& path) {
  const CsvTable c = read_csv(path);
  if (c.columns().size() < 3) throw std::runtime_error(path + ": fewer than 3 columns");
  ParameterStudy s;
  s.parameter = c.columns()[0];
  s.nonlinear = c.has("criticality");
  const std::size_t kv = c.column("v_cr"), kf = c.column("hunting_frequency_hz");
  for (std::size_t i = 0; i < c.rows(); ++i) {
    ParameterStudyRow q;
    q.value = c.number(i, 0);
    q.v_cr = c.number(i, kv);
    q.hunting_frequency_hz = c.number(i, kf);
    if (s.nonlinear) {
      q.v_lim_continuation = c.number(i, c.column("v_lim_continuation"));
      q.criticality = std::string(c.cell(i, c.column("criticality")));
      q.v_lim_ramp = c.number(i, c.column("v_lim_ramp"));
    }
    s.rows.push_back(q);
  }
  return s;
}

}  // namespace wheelset::io
