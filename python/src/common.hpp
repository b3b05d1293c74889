#pragma once
// What every binding file of the Python module shares (docs/python.md):
//   - quantities from Python values by the scenario file's rule (a float is SI, a string
//     carries its unit, an angle needs one), the same parser as the CLI's options;
//   - NumPy arrays over C++ vectors without a copy;
//   - computations run with the GIL released, and Ctrl-C stops them (KeyboardInterrupt);
//   - FileResult: a result kept as the files its CLI command writes, with arrays per column.
// One bind_* function per file; a new command is one more file and one line in module.cpp.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "wheelset/analysis/attractor.hpp"
#include "wheelset/config/scenario.hpp"

namespace wheelset::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_file_result(py::module_& m);
void bind_run(py::module_& m);
void bind_stability(py::module_& m);
void bind_bifurcation(py::module_& m);
void bind_map(py::module_& m);
void bind_wear(py::module_& m);
void bind_tolerance(py::module_& m);
void bind_creep(py::module_& m);
void bind_life(py::module_& m);

// The Scenario argument of every command.
const Scenario& as_scenario(py::handle scenario);

// A float or int (SI) or a string with a unit ("0.2 mm", "45 deg"), as a finite value of
// `kind` (units/units.hpp). Raises ValueError naming `name` the way the CLI names an option.
double quantity(py::handle value, const char* kind, const std::string& name);
// "A:B:n" (the CLI's range text) or a sequence of quantities.
// step_range: "A:B:step" (bifurcation) instead of "A:B:n".
std::vector<double> quantity_list(py::handle value, const char* kind, const std::string& name,
                                  bool step_range = false);

// A read-only 1-D array over data that `owner` keeps alive (no copy).
py::array_t<double> array_view(const std::vector<double>& data, py::handle owner);

// Runs work(stop) with the GIL released. The calling thread (when it is Python's main
// thread) checks for signals every 20 ms meanwhile; on Ctrl-C it sets stop, waits for work
// to return (the analyses poll stop inside their integration loops) and raises
// KeyboardInterrupt. Exceptions of work reach Python (ScenarioError as ValueError).
void run_interruptible(const std::function<void(const std::atomic<bool>& stop)>& work);

// A command's result as the files the CLI writes for it: they are written once, by the
// results layer's writers, into a private directory; save() copies them, and the tables
// (one dict of NumPy arrays per CSV file, named by its columns) and the summary (summary.json
// as a dict) are read from them when first asked for.
class FileResult {
 public:
  // write(dir) writes the files; throws as the writers do. summary_file: the JSON file that
  // `summary` reads (creep: creep.json).
  FileResult(std::string command, const std::function<void(const std::filesystem::path& dir)>& write,
             std::string summary_file = "summary.json");
  // Adopts a directory a job wrote (a wear run): the result files in it, not the checkpoint.
  FileResult(std::string command, std::filesystem::path dir, bool owns_dir);
  ~FileResult();
  FileResult(const FileResult&) = delete;
  FileResult& operator=(const FileResult&) = delete;

  const std::string& command() const noexcept { return command_; }
  std::vector<std::string> files() const;     // result file names, sorted
  void save(const std::string& dir) const;    // creates dir; copies every result file
  py::dict tables();                          // {"map": {"speed": array, ...}, ...}
  py::dict summary();                         // summary_file, {} if there is none

 private:
  std::string command_;
  std::filesystem::path dir_;
  bool owns_dir_ = true;
  std::string summary_file_ = "summary.json";
  py::object tables_, summary_;  // read on first use
};

// The attractor runs of map and bifurcation from the scenario and settle, window [s] (as
// the CLI's --settle and --window).
AttractorOptions attractor_runs(const Scenario& s, py::handle settle, py::handle window);

// The worker threads of a command: threads > 0 as given, 0 for all cores (as the CLI's
// --threads); a negative count raises ValueError.
int worker_threads(int threads);

// A fresh private directory for a result (under the system's temporary directory).
std::filesystem::path private_directory(const std::string& command);

}  // namespace wheelset::python
