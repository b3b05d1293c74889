#pragma once
// The CSV files of `wheelset analyze` besides poincare.csv (poincare_csv.hpp), SI units:
//   psd.csv             frequency_hz [Hz], psd_<column> (one-sided Welch density, [unit^2/Hz])
//   phase_portrait.csv  t [s], y, ydot, psi, psidot, x, xdot
//   lyapunov.csv        t [s], largest_exponent [1/s] (running estimate)

#include <string>
#include <utility>
#include <vector>

#include "wheelset/model/state.hpp"

namespace wheelset::results {

struct PsdTable {
  std::vector<double> frequency_hz;
  std::vector<std::pair<std::string, std::vector<double>>> density;  // (signal column, density)
};
void write_psd_csv(const std::string& path, const PsdTable& psd);
PsdTable read_psd_csv(const std::string& path);

struct PhasePortrait {
  std::vector<double> t;
  std::vector<State> x;
};
void write_phase_portrait_csv(const std::string& path, const PhasePortrait& p);
PhasePortrait read_phase_portrait_csv(const std::string& path);

void write_lyapunov_csv(const std::string& path, const std::vector<std::pair<double, double>>& history);
std::vector<std::pair<double, double>> read_lyapunov_csv(const std::string& path);

}  // namespace wheelset::results
