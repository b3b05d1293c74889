// wheelset.run, wheelset.stability and wheelset.bifurcation on a bogie or a car (docs/model.md
// §29.5a, §29.6, §29.13): the CLI's files (timeseries.csv and summary.json; eigen.csv and
// summary.json; vehicle_bifurcation.csv and summary.json) as a FileResult,
// written by the results layer's writers, so that save(dir) gives `wheelset run` and
// `wheelset stability`'s files byte for byte.
#include "vehicle.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

#include "wheelset/analysis/vehicle_simulation.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/results/irregularity_csv.hpp"
#include "wheelset/results/vehicle_bifurcation_csv.hpp"
#include "wheelset/results/irregularity_psd_csv.hpp"
#include "wheelset/results/vehicle_run.hpp"
#include "wheelset/results/vehicle_tolerance_csv.hpp"
#include "wheelset/results/vehicle_tolerance_summary.hpp"
#include "wheelset/results/vehicle_track_statistics.hpp"

namespace wheelset::python {

std::shared_ptr<FileResult> vehicle_run(const Scenario& s) {
  const Vehicle v = s.parameters.vehicle.vehicle;
  const bool vertical = s.parameters.vertical.model == VerticalModel::Track;  // docs/model.md §29.16
  auto rows = std::make_shared<std::vector<std::vector<double>>>();
  VehicleRunSummary r;
  run_interruptible([&](const std::atomic<bool>& stop) {
    r = simulate_vehicle(
        s,
        [&](double t, const Eigen::VectorXd& x, const std::vector<Outputs>& o) {
          rows->push_back(results::vehicle_timeseries_row(v, t, x, o));
        },
        [&](double) { return !stop.load(std::memory_order_relaxed); });
  });
  auto result = std::make_shared<FileResult>("run");
  result->add_table("timeseries.csv", results::vehicle_timeseries_table(v, *rows, vertical),
                    [rows, v, vertical](const std::string& path) {
                      results::write_vehicle_timeseries_csv(path, v, *rows, vertical);
                    });
  nlohmann::ordered_json doc = results::vehicle_summary_document(s, r);
  if (s.parameters.irregularity.active()) {
    // as `wheelset run` on a vehicle (docs/model.md §29.12): the realisation every wheelset ran
    // on, and each wheelset's track statistics from its columns of the rows
    std::shared_ptr<const TrackIrregularity> track = make_track_irregularity(s.parameters.irregularity);
    results::Table irr;
    irr.comments = {"track irregularities over one period of the realisation (docs/model.md §28); SI: m"};
    irr.columns.push_back({"s", false, {}, {}});
    for (std::string_view n : irregularity_component_names) irr.columns.push_back({std::string(n), false, {}, {}});
    for (std::size_t i = 0; i < track->points(); ++i) {
      irr.columns[0].numbers.push_back(static_cast<double>(i) * track->step());
      for (int c = 0; c < irregularity_components; ++c)
        irr.columns[std::size_t(c) + 1].numbers.push_back(track->grid(static_cast<IrregularityComponent>(c))[i]);
    }
    irr.rows = track->points();
    result->add_table("irregularity.csv", std::move(irr),
                      [track](const std::string& path) { results::write_irregularity_csv(path, *track); });
    // and its PSD beside the target spectrum, as `wheelset run` writes it (§28.9)
    auto psd = std::make_shared<const IrregularityPsd>(irregularity_psd(*track, s.parameters.irregularity));
    results::Table psd_table;
    psd_table.comments = {"Welch PSD of the realisation beside its target spectrum (docs/model.md §28.9); SI"};
    psd_table.columns.push_back({"Omega", false, psd->Omega, {}});
    for (int c = 0; c < irregularity_components; ++c) {
      const std::string n(irregularity_component_names[std::size_t(c)]);
      psd_table.columns.push_back({n + "_psd", false, psd->estimated[std::size_t(c)], {}});
      psd_table.columns.push_back({n + "_target", false, psd->target[std::size_t(c)], {}});
    }
    psd_table.rows = psd->Omega.size();
    result->add_table("irregularity_psd.csv", std::move(psd_table),
                      [psd](const std::string& path) { results::write_irregularity_psd_csv(path, *psd); });
    const std::vector<std::string> names = results::vehicle_timeseries_columns(v, vertical);
    doc["track"] = results::vehicle_track_statistics_json(
        s.parameters.irregularity, v, s.speed, [&](const std::string& name) {
          const std::size_t k = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
          if (k == names.size()) throw std::logic_error("no timeseries column " + name);
          std::vector<double> c;
          c.reserve(rows->size());
          for (const std::vector<double>& row : *rows) c.push_back(row[k]);
          return c;
        });
  }
  result->add_summary("summary.json", doc);
  return result;
}

std::shared_ptr<FileResult> vehicle_stability(const Scenario& s, const std::vector<double>& speeds, double v_min,
                                              double v_max, double tol) {
  auto eigen = std::make_shared<std::vector<results::VehicleSpeedEigenvalues>>();
  VehicleCriticalSpeed c;
  // the CLI's stages with its settings (apps/command_stability.cpp): 200 scan points
  run_interruptible([&](const std::atomic<bool>&) {
    for (double v : speeds) eigen->push_back({v, vehicle_eigenvalues(s.parameters, s.parameters.vehicle, v)});
    c = vehicle_linear_critical_speed(s.parameters, s.parameters.vehicle, v_min, v_max, 200, tol);
  });
  auto result = std::make_shared<FileResult>("stability");
  result->add_table("eigen.csv", results::vehicle_eigen_table(*eigen),
                    [eigen](const std::string& path) { results::write_vehicle_eigen_csv(path, *eigen); });
  result->add_summary("summary.json", results::vehicle_stability_document(s, c, v_min, v_max));
  return result;
}

std::shared_ptr<FileResult> vehicle_bifurcation(const Scenario& s, VehicleBifurcationRequest r) {
  auto d = std::make_shared<VehicleBifurcationDiagram>();
  run_interruptible([&](const std::atomic<bool>& stop) {
    r.attractor.stop = &stop;
    *d = vehicle_bifurcation_diagram(s.parameters, r);
  });
  auto result = std::make_shared<FileResult>("bifurcation");
  if (!d->points.empty())  // as the CLI: no speed finished, no file
    result->add_table("vehicle_bifurcation.csv", results::vehicle_bifurcation_table(d->points),
                      [d](const std::string& path) { results::write_vehicle_bifurcation_csv(path, d->points); });
  result->add_summary("summary.json",
                      results::vehicle_bifurcation_document(s, *d, r.attractor.settle, r.attractor.window));
  return result;
}

std::shared_ptr<FileResult> vehicle_tolerance(const Scenario& s, sweeps::ToleranceOptions t) {
  auto found = std::make_shared<std::vector<sweeps::VehicleToleranceResult>>();
  run_interruptible([&](const std::atomic<bool>& stop) {
    sweeps::ToleranceOptions o = t;
    o.point.attractor.stop = &stop;
    *found = sweeps::vehicle_gpe_tolerance(s.parameters, o);
  });
  const int n = wheelset_count(s.parameters.vehicle.vehicle);
  const double m_w = s.parameters.m_w;
  auto result = std::make_shared<FileResult>("tolerance");
  result->add_table("vehicle_tolerance.csv", results::vehicle_tolerance_table(*found, n, m_w),
                    [found, n, m_w](const std::string& path) { results::write_vehicle_tolerance_csv(path, *found, n, m_w); });
  result->add_table("vehicle_tolerance_candidates.csv", results::vehicle_tolerance_candidates_table(*found, n),
                    [found, n](const std::string& path) { results::write_vehicle_tolerance_candidates_csv(path, *found, n); });
  result->add_summary("summary.json", results::vehicle_tolerance_document(s, t, *found));
  return result;
}

}  // namespace wheelset::python
