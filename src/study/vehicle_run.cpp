// A bogie's or a car's run written to timeseries.csv (docs/model.md §29.5).
#include "wheelset/study/vehicle_run.hpp"

#include "wheelset/io/csv.hpp"
#include "wheelset/results/vehicle_run.hpp"

namespace wheelset::study {

VehicleRunSummary run_vehicle_to_timeseries(const RunSpec& spec, const std::string& csv_path,
                                            const ProgressFn& progress) {
  const Vehicle v = spec.parameters.vehicle.vehicle;
  const bool vertical = spec.parameters.vertical.model == VerticalModel::Track;  // docs/model.md §29.16
  io::CsvWriter csv(csv_path, results::vehicle_timeseries_columns(v, vertical),
                    {results::vehicle_timeseries_comment(v)});
  const VehicleRunSummary r = simulate_vehicle(
      spec,
      [&](double t, const Eigen::VectorXd& x, const std::vector<Outputs>& o) {
        csv.write_numbers(results::vehicle_timeseries_row(v, t, x, o));
      },
      progress);
  csv.commit();
  return r;
}

}  // namespace wheelset::study
