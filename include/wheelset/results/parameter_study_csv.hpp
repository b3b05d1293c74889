#pragma once
// param_study.csv of `wheelset stability --param NAME=A:B:n`: per value of the parameter
// (column NAME, SI units) the linear critical speed v_cr [m/s] and hunting frequency [Hz],
// and with --nonlinear v_lim by continuation [m/s], the Hopf criticality and v_lim by
// ramp-down [m/s] (docs/model.md §10). nan where nothing was found.

#include <string>
#include <string_view>
#include <vector>

#include "wheelset/sweeps/parameter_study.hpp"

namespace wheelset::results {

using ParameterStudyRow = sweeps::ParameterStudyPoint;

// nonlinear: also the three v_lim columns.
void write_parameter_study_csv(const std::string& path, const std::string& parameter, bool nonlinear,
                               const std::vector<ParameterStudyRow>& rows);

struct ParameterStudy {
  std::string parameter;
  bool nonlinear = false;
  std::vector<ParameterStudyRow> rows;
};
ParameterStudy read_parameter_study_csv(const std::string& path);

// A value's record (study/sweep_run.hpp): its row of param_study.csv with the --nonlinear
// columns, whether or not the study has them (they are then nan and "none"), so that one
// record type serves both; and such rows, joined by line breaks, read back.
std::string parameter_study_record(const ParameterStudyRow& q);
std::vector<ParameterStudyRow> parse_parameter_study_records(std::string_view lines, const std::string& where);

}  // namespace wheelset::results
