#pragma once
// vehicle_tolerance.csv of `wheelset tolerance` on a bogie or a car (docs/model.md §29.10):
// per speed, the GPE tolerance over every phase of every wheel, the candidate that binds, its
// criterion and its phases; and vehicle_tolerance_candidates.csv, every candidate searched.
// SI units: m/s, m, rad; e_tol also as a wheel's static unbalance U = m_w e in g m (§5.1).

#include <string>
#include <vector>

#include "wheelset/results/table.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"

namespace wheelset::results {

// The columns of a candidate's wheel phases: phase_1L, phase_1R, ..., phase_NR [rad].
std::vector<std::string> wheel_phase_columns(int n_wheelsets);

void write_vehicle_tolerance_csv(const std::string& path, const std::vector<sweeps::VehicleToleranceResult>& results,
                                 int n_wheelsets, double m_w);
// The file's rows in memory (table.hpp).
Table vehicle_tolerance_table(const std::vector<sweeps::VehicleToleranceResult>& results, int n_wheelsets, double m_w);
// The rows of vehicle_tolerance.csv (their candidates empty; worst.amplitude_per_gpe not kept).
std::vector<sweeps::VehicleToleranceResult> read_vehicle_tolerance_csv(const std::string& path, int n_wheelsets);

void write_vehicle_tolerance_candidates_csv(const std::string& path,
                                            const std::vector<sweeps::VehicleToleranceResult>& results, int n_wheelsets);
Table vehicle_tolerance_candidates_table(const std::vector<sweeps::VehicleToleranceResult>& results, int n_wheelsets);

}  // namespace wheelset::results
