#pragma once
// The result files of a bogie's or a car's run (docs/model.md §29.5): timeseries.csv with
// every body's columns ("wheelset1.y", "wheelset1.YQ_L", "frame1.psi", "body.phi") and
// summary.json with each body's quantities ("wheelset1.max_YQ", "frame1.max_y") and the
// safety criteria over the worst wheel.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "wheelset/analysis/vehicle_simulation.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/analysis/vertical_modes.hpp"
#include "wheelset/config/scenario.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

// The columns of a vehicle's timeseries.csv: t, then per wheelset its six states and its
// outputs (N, Y/Q per wheel, SumY, F_flange, yddot) and, on the track model (`vertical`,
// docs/model.md §29.16), its vertical columns of §17 (z, phi, dQ_L, ...), then per frame and the
// body their six.
std::vector<std::string> vehicle_timeseries_columns(Vehicle v, bool vertical = false);
// One row of those columns (the vertical ones when the outputs have them).
std::vector<double> vehicle_timeseries_row(Vehicle v, double t, const Eigen::VectorXd& x, const std::vector<Outputs>& o);

// timeseries.csv's comment line on a vehicle.
std::string vehicle_timeseries_comment(Vehicle v);
// A whole timeseries.csv of rows of vehicle_timeseries_row (as study::run_vehicle_to_timeseries
// writes it row by row), and those rows as a Table (table.hpp).
void write_vehicle_timeseries_csv(const std::string& path, Vehicle v, const std::vector<std::vector<double>>& rows,
                                  bool vertical = false);
Table vehicle_timeseries_table(Vehicle v, const std::vector<std::vector<double>>& rows, bool vertical = false);

// eigen.csv of `wheelset stability` on a vehicle: per speed [m/s] its eigenvalues [1/s]
// (vehicle_eigenvalues' order), each with frequency |Im| / (2 pi) [Hz] and damping ratio.
struct VehicleSpeedEigenvalues {
  double speed = 0.0;
  std::vector<std::complex<double>> lambda;
};
void write_vehicle_eigen_csv(const std::string& path, const std::vector<VehicleSpeedEigenvalues>& e);
Table vehicle_eigen_table(const std::vector<VehicleSpeedEigenvalues>& e);

nlohmann::ordered_json vehicle_summary_document(const Scenario& s, const VehicleRunSummary& r);

// summary.json of `wheelset stability` on a vehicle (docs/model.md §29.6): v_cr in
// [v_lo, v_hi] [m/s], the hunting frequency, the crossing eigenvalue, the mode's shape per
// body and the body that moves most; on the track model (docs/model.md §29.16) every
// wheelset's vertical modes (`vertical`, §17.4: the same for every wheelset).
nlohmann::ordered_json vehicle_stability_document(const Scenario& s, const VehicleCriticalSpeed& c, double v_lo,
                                                  double v_hi, const VerticalModes* vertical = nullptr);

}  // namespace wheelset::results
