#pragma once
// param_study.csv of `wheelset stability --param NAME=A:B:n`: per value of the parameter
// (column NAME, SI units) the linear critical speed v_cr [m/s] and hunting frequency [Hz],
// and with --nonlinear v_lim by continuation [m/s], the Hopf criticality and v_lim by
// ramp-down [m/s] (docs/model.md §10). nan where nothing was found.

#include <limits>
#include <string>
#include <vector>

namespace wheelset::io {

struct ParameterStudyRow {
  double value = 0.0;  // of the studied parameter [SI]
  double v_cr = std::numeric_limits<double>::quiet_NaN();                  // [m/s]
  double hunting_frequency_hz = std::numeric_limits<double>::quiet_NaN();  // [Hz]
  double v_lim_continuation = std::numeric_limits<double>::quiet_NaN();    // [m/s]
  std::string criticality = "none";                                        // of the Hopf point
  double v_lim_ramp = std::numeric_limits<double>::quiet_NaN();            // [m/s]
};

// nonlinear: also the three v_lim columns.
void write_parameter_study_csv(const std::string& path, const std::string& parameter, bool nonlinear,
                               const std::vector<ParameterStudyRow>& rows);

struct ParameterStudy {
  std::string parameter;
  bool nonlinear = false;
  std::vector<ParameterStudyRow> rows;
};
ParameterStudy read_parameter_study_csv(const std::string& path);

}  // namespace wheelset::io
