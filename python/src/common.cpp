#include "common.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <pybind11/stl.h>  // std::vector <-> list

#include "wheelset/config/attractor_runs.hpp"
#include "wheelset/input/range_text.hpp"
#include "wheelset/units/units.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::python {

double quantity(py::handle value, const char* kind, const std::string& name) {
  if (py::isinstance<py::str>(value)) return input::parse_option_quantity(value.cast<std::string>(), kind, name);
  // bool is an int in Python; a flag for a quantity is a mistake, not 0 or 1
  if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr()))
    throw std::invalid_argument(name + ": expected a number (SI) or a quantity string such as \"0.2 mm\", got " +
                                std::string(py::str(py::type::of(value).attr("__name__"))));
  const double x = value.cast<double>();
  try {
    const double v = units::bare_number_as(x, kind);
    if (!std::isfinite(v)) throw std::invalid_argument("not finite");
    return v;
  } catch (const std::exception& e) {
    throw std::invalid_argument(name + ": '" + io::format_number(x) + "': " + e.what());
  }
}

std::vector<double> quantity_list(py::handle value, const char* kind, const std::string& name, bool step_range) {
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    return step_range ? input::parse_step_range(text, kind, name) : input::parse_count_range(text, kind, name);
  }
  if (!py::isinstance<py::iterable>(value))
    throw std::invalid_argument(name + ": expected \"A:B:" + (step_range ? "step" : "n") + "\" or a sequence of quantities");
  std::vector<double> v;
  for (py::handle item : value) v.push_back(quantity(item, kind, name + "[" + std::to_string(v.size()) + "]"));
  if (v.empty()) throw std::invalid_argument(name + ": no values");
  return v;
}

py::array_t<double> array_view(const std::vector<double>& data, py::handle owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(data.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                        data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

void run_interruptible(const std::function<void(const std::atomic<bool>& stop)>& work) {
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread worker([&] {
      try {
        work(stop);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        // runs Python's handler in the main thread (a no-op elsewhere); the default SIGINT
        // handler leaves KeyboardInterrupt set for the throw below
        interrupted = PyErr_CheckSignals() != 0;
      }
      if (interrupted) stop = true;
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

AttractorOptions attractor_runs(const Scenario& s, py::handle settle, py::handle window) {
  const double settle_s = quantity(settle, "time", "settle"), window_s = quantity(window, "time", "window");
  if (!(settle_s >= 0.0)) throw std::invalid_argument("settle: must be >= 0");
  if (!(window_s > 0.0)) throw std::invalid_argument("window: must be > 0");
  return attractor_options(s, settle_s, window_s);
}

int worker_threads(int threads) {
  if (threads < 0) throw std::invalid_argument("threads: must be >= 0");
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::filesystem::path private_directory(const std::string& command) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("wheelset-" + command + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary directory for the " + command + " result");
  return pattern;
}

FileResult::FileResult(std::string command, const std::function<void(const std::filesystem::path&)>& write,
                       std::string summary_file)
    : command_(std::move(command)), dir_(private_directory(command_)), summary_file_(std::move(summary_file)) {
  try {
    write(dir_);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    throw;
  }
}

FileResult::FileResult(std::string command, std::filesystem::path dir, bool owns_dir)
    : command_(std::move(command)), dir_(std::move(dir)), owns_dir_(owns_dir) {}

FileResult::~FileResult() {
  if (!owns_dir_) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::vector<std::string> FileResult::files() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    if (entry.is_regular_file()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void FileResult::save(const std::string& dir) const {
  io::prepare_output_directory(dir);
  for (const std::string& name : files())
    std::filesystem::copy_file(dir_ / name, std::filesystem::path(dir) / name,
                               std::filesystem::copy_options::overwrite_existing);
}

py::dict FileResult::tables() {
  if (!tables_) {
    py::dict all;
    py::object numpy_array = py::module_::import("numpy").attr("array");
    for (const std::string& name : files()) {
      const std::filesystem::path path = dir_ / name;
      if (path.extension() != ".csv") continue;
      const io::CsvTable csv = io::read_csv(path.string());
      py::dict table;
      for (const std::string& column : csv.columns()) {
        try {
          const std::vector<double> values = csv.numbers(column);
          table[py::str(column)] = py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
        } catch (const std::runtime_error&) {  // a column of words (a class, a status)
          table[py::str(column)] = numpy_array(py::cast(csv.texts(column)));
        }
      }
      all[py::str(path.stem().string())] = table;
    }
    tables_ = all;
  }
  return tables_;
}

py::dict FileResult::summary() {
  if (!summary_) {
    const std::filesystem::path path = dir_ / summary_file_;
    if (!std::filesystem::exists(path)) return py::dict();
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    summary_ = py::module_::import("json").attr("loads")(text.str());
  }
  return summary_;
}

void bind_file_result(py::module_& m) {
  py::class_<FileResult, std::shared_ptr<FileResult>>(m, "FileResult",
                         "The result of a command as the files the CLI writes for it (docs/python.md).\n"
                         "tables: one dict of NumPy arrays per CSV file, keyed by the file's column names\n"
                         "(SI units, as in the file); summary: summary.json (creep: creep.json) as a dict; save(dir)\n"
                         "writes the same files as the CLI, bit for bit.")
      .def_property_readonly("command", &FileResult::command, "The CLI command this result is of")
      .def_property_readonly("files", &FileResult::files, "Names of the result files")
      .def_property_readonly("tables", &FileResult::tables,
                             "{file stem: {column: array}} of every CSV result file (SI units)")
      .def_property_readonly("summary", &FileResult::summary, "summary.json as a dict")
      .def("save", &FileResult::save, py::arg("dir"),
           "Creates dir (and parents) and writes the result files into it, the same as the CLI's")
      .def("__getitem__", [](FileResult& r, const std::string& table) { return r.tables()[py::str(table)]; },
           py::arg("table"), "The table of one CSV file by its stem, e.g. result['map']")
      .def("__repr__", [](const FileResult& r) {
        std::string files;
        for (const std::string& f : r.files()) files += (files.empty() ? "" : ", ") + f;
        return "<wheelset." + r.command() + " result: " + files + ">";
      });
}

}  // namespace wheelset::python
