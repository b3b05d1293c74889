// wheelset.run: one time-domain simulation (`wheelset run`), kept in memory: one NumPy
// array per column of timeseries.csv over the C++ vectors (no copy), the summary as a dict,
// and save(dir) writing timeseries.csv and summary.json through the results layer.
#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <mutex>

#include <pybind11/stl.h>  // std::vector <-> list

#include "common.hpp"
#include "vehicle.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/irregularity_psd_csv.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"
#include "wheelset/results/track_statistics_json.hpp"

namespace wheelset::python {

namespace {

// Column buffers of finished results, kept for the next run. Handed back to malloc one result
// at a time, they let glibc trim the top of the heap, and the next run then faults its pages in
// again, which for a short run in a loop `r = wheelset.run(s)` costs more than the call itself
// (bench/python_bench.py).
// At most pool_doubles are kept (64 MB), so a loop's memory stays bounded.
class ColumnPool {
 public:
  std::vector<double> take(std::size_t capacity) {
    std::vector<double> v;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        v = std::move(free_.back());
        free_.pop_back();
        held_ -= v.capacity();
      }
    }
    v.clear();
    v.reserve(capacity);
    return v;
  }
  void give(std::vector<double>& v) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (held_ + v.capacity() > pool_doubles) return;
    held_ += v.capacity();
    free_.push_back(std::move(v));
  }

 private:
  static constexpr std::size_t pool_doubles = std::size_t{8} << 20;
  std::mutex mutex_;
  std::vector<std::vector<double>> free_;
  std::size_t held_ = 0;  // capacity of the kept buffers [doubles]
};

// Never destroyed: results may outlive the module's static objects at interpreter exit.
ColumnPool& column_pool() {
  static ColumnPool* pool = new ColumnPool;
  return *pool;
}

struct RunResult {
  RunResult() = default;
  RunResult(const RunResult&) = delete;
  RunResult& operator=(const RunResult&) = delete;
  ~RunResult() {
    for (std::vector<double>& c : columns) column_pool().give(c);
  }

  Scenario scenario;
  RunSummary summary;
  bool vertical = false;                     // the track model: its columns too (docs/model.md §17)
  std::vector<std::string> names;            // timeseries.csv's columns
  std::vector<std::vector<double>> columns;  // one per name [SI]

  std::size_t column_index(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw py::key_error("no column '" + name + "' (see RunResult.columns)");
    return static_cast<std::size_t>(it - names.begin());
  }

  void save(const std::string& dir) const {
    io::prepare_output_directory(dir);
    results::TimeseriesWriter writer((std::filesystem::path(dir) / "timeseries.csv").string(), vertical);
    std::vector<double> row(columns.size());
    for (std::size_t i = 0; i < columns[0].size(); ++i) {
      for (std::size_t k = 0; k < row.size(); ++k) row[k] = columns[k][i];
      writer.write_row(row);
    }
    writer.commit();
    const std::string json_path = (std::filesystem::path(dir) / "summary.json").string();
    if (!scenario.parameters.irregularity.active()) {
      io::write_file_atomically(json_path, results::summary_json(scenario, summary));
      return;
    }
    // on an irregular track the realisation and the track object, as `wheelset run` writes
    // them (docs/model.md §28.6)
    results::write_irregularity_files(dir, scenario.parameters.irregularity);
    io::write_file_atomically(json_path, summary_document().dump(2) + "\n");
  }

  // summary.json's document: with the track statistics of the rows on an irregular track.
  nlohmann::ordered_json summary_document() const {
    nlohmann::ordered_json doc = results::run_summary_document(scenario, summary);
    if (!scenario.parameters.irregularity.active()) return doc;
    SafetySeries safety;
    safety.speed = scenario.speed;
    safety.sample_interval = scenario.output_interval;
    safety.YQ[0] = columns[column_index("YQ_L")];
    safety.YQ[1] = columns[column_index("YQ_R")];
    safety.SumY = columns[column_index("SumY")];
    safety.Q[0] = columns[column_index("N_L")];
    safety.Q[1] = columns[column_index("N_R")];
    doc["track"] = results::track_statistics_json(scenario.parameters.irregularity, track_statistics(safety));
    return doc;
  }
};

std::shared_ptr<RunResult> run(const Scenario& s) {
  auto r = std::make_shared<RunResult>();
  r->scenario = s;
  r->vertical = s.parameters.vertical.model == VerticalModel::Track;
  r->names = results::timeseries_columns_of(r->vertical);
  r->columns.resize(r->names.size());
  const double rows = std::min(1e7, s.duration / s.output_interval + 2.0);
  for (auto& c : r->columns) c = column_pool().take(static_cast<std::size_t>(rows));
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    auto checked = std::chrono::steady_clock::now();
    r->summary = simulate(
        s,
        [&](double t, const State& x, const Outputs& o) {
          const results::TimeseriesValues v = results::timeseries_values(t, x, o);
          for (std::size_t k = 0; k < v.size(); ++k) r->columns[k].push_back(v[k]);
          if (!r->vertical) return;
          const results::TimeseriesVerticalValues z = results::timeseries_vertical_values(o);
          for (std::size_t k = 0; k < z.size(); ++k) r->columns[v.size() + k].push_back(z[k]);
        },
        [&](double) {
          // Ctrl-C: Python's signal check needs the GIL, so take it at most every 20 ms
          const auto now = std::chrono::steady_clock::now();
          if (now - checked < std::chrono::milliseconds(20)) return true;
          checked = now;
          py::gil_scoped_acquire gil;
          interrupted = PyErr_CheckSignals() != 0;
          return !interrupted;
        });
  }
  if (interrupted) throw py::error_already_set();
  return r;
}

const char* run_doc =
    "run(scenario) -> RunResult\n\n"
    "One time-domain simulation of the scenario, as `wheelset run` (docs/model.md §4):\n"
    "integrates for scenario.duration [s] with its integrator and samples every\n"
    "output.interval [s]. Derailment (|y| beyond run.derail_limit), wheel lift and blow-up\n"
    "are results (summary['status']), not errors.\n\n"
    "The result holds one read-only NumPy array per column of timeseries.csv, SI units:\n"
    "  t [s], x, y [m], psi [rad], xdot, ydot [m/s], psidot [rad/s],\n"
    "  N_L, N_R, Fx_L, Fx_R, Fy_L, Fy_R, F_flange [N], YQ_L, YQ_R [-], SumY [N],\n"
    "  P_L, P_R [W], yddot [m/s^2], xi_x_L, xi_x_R, xi_y_L, xi_y_R [-]\n"
    "as result['y'] or result.y; result.summary is summary.json as a dict (max_abs_y [m],\n"
    "max_YQ, max_SumY [N], flange_contact_fraction, wheel_lift, derailed, steps, ...);\n"
    "With [model] vertical = 'track' also z, phi [m, rad], dQ_L, dQ_R [-] and the rail, sleeper and\n"
    "ballast displacements z_r_L, z_s_L, z_b_L, z_r_R, z_s_R, z_b_R [m] (docs/model.md §17).\n"
    "result.save(dir) writes timeseries.csv and summary.json, the same as `wheelset run`\n"
    "(on an irregular track also irregularity.csv, irregularity_psd.csv and summary.json's track object).\n"
    "The GIL is released while it runs; Ctrl-C raises KeyboardInterrupt.\n"
    "On a bogie or a car ([model] vehicle) the result is a FileResult with timeseries.csv's\n"
    "every body's columns (wheelset1.y, frame1.psi, ...) and summary.json (docs/model.md §29.5a).";

}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunResult, std::shared_ptr<RunResult>>(m, "RunResult", "The result of wheelset.run (see help(wheelset.run))")
      .def_property_readonly("columns", [](const RunResult& r) { return r.names; },
                             "Column names of timeseries.csv, in file order (the track model adds its own)")
      .def("__getitem__",
           [](py::object self, const std::string& name) {
             const RunResult& r = self.cast<const RunResult&>();
             return array_view(r.columns[r.column_index(name)], self);
           },
           py::arg("column"), "The column's samples [SI] as a read-only array (no copy)")
      .def("__getattr__",
           [](py::object self, const std::string& name) {
             const RunResult& r = self.cast<const RunResult&>();
             const auto& names = r.names;
             if (std::find(names.begin(), names.end(), name) == names.end())
               throw py::attribute_error("RunResult has no attribute or column '" + name + "'");
             return array_view(r.columns[r.column_index(name)], self);
           })
      .def("__len__", [](const RunResult& r) { return r.columns[0].size(); }, "Number of samples (rows)")
      .def_property_readonly("status", [](const RunResult& r) { return std::string(to_string(r.summary.status)); },
                             "completed, derailed, blow_up, ...")
      .def_property_readonly("summary",
                             [](const RunResult& r) {
                               return python_of(r.summary_document());
                             },
                             "summary.json as a dict (results, statistics, the resolved input in SI units)")
      .def_property_readonly("scenario", [](const RunResult& r) { return r.scenario; })
      .def("save", &RunResult::save, py::arg("dir"),
           "Writes dir/timeseries.csv and dir/summary.json, the same files as `wheelset run --out dir`")
      .def("__repr__", [](const RunResult& r) {
        return "<wheelset.RunResult " + std::string(to_string(r.summary.status)) + ", " +
               std::to_string(r.columns[0].size()) + " samples>";
      });
  // a bogie or a car: the CLI's files as a FileResult (vehicle.hpp, docs/model.md §29.5a)
  m.def("run", [](const Scenario& s) -> py::object {
    if (s.parameters.vehicle.vehicle != Vehicle::wheelset) return py::cast(vehicle_run(s));
    return py::cast(run(s));
  }, py::arg("scenario"), run_doc);
}

}  // namespace wheelset::python
