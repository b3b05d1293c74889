#pragma once
// The files of `wheelset tolerance --monte-carlo` (docs/stability.md): mc_samples.csv (every
// sample: speed, index, e_L, e_R, beta, admissible, the criterion violated),
// mc_probability.csv (per speed: samples, violations, probability and its 95 % Wilson
// interval) and mc_convergence.csv (the same after the first n samples). SI units.

#include <string>
#include <string_view>
#include <vector>

#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

void write_mc_samples_csv(const std::string& path, const std::vector<sweeps::MonteCarloSample>& samples);
Table mc_samples_table(const std::vector<sweeps::MonteCarloSample>& samples);  // the file's rows in memory (table.hpp)
std::vector<sweeps::MonteCarloSample> read_mc_samples_csv(const std::string& path);
// A sample as its mc_samples.csv row, the record of a sweep (as map_point_record).
std::string mc_sample_record(const sweeps::MonteCarloSample& s);
std::vector<sweeps::MonteCarloSample> parse_mc_sample_records(std::string_view lines, const std::string& where);

// mc_probability.csv and mc_convergence.csv have the same columns.
void write_mc_probability_csv(const std::string& path, const std::vector<sweeps::ViolationProbability>& rows);
Table mc_probability_table(const std::vector<sweeps::ViolationProbability>& rows);
std::vector<sweeps::ViolationProbability> read_mc_probability_csv(const std::string& path);

}  // namespace wheelset::results
