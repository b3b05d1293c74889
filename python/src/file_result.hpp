#pragma once
// FileResult: a command's result as the files its CLI command writes, without writing them.
// Each file's contents are kept as the results layer builds them from the analysis' result
// objects (a CSV file's results::Table, a JSON file's document); `tables` and `summary` hand those
// to NumPy and Python without text in between, and save(dir) writes the files through the
// same layer's writer of each file kind, so the saved files are the CLI's bit for bit.
// A wear run given a directory, where it checkpoints by design, is adopted as that directory.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "wheelset/results/table.hpp"

namespace wheelset::python {

namespace py = pybind11;

// A JSON document as Python objects, as json.loads of its text would give them: objects in
// their order as dicts, integers as int, a non-finite number (written as null) as None.
py::object python_of(const nlohmann::ordered_json& j);

// The columns of a table as {name: array}: numbers as float64 arrays that take over the
// table's vectors (no copy), words as string arrays.
py::dict python_of(results::Table&& table);

class FileResult {
 public:
  explicit FileResult(std::string command);
  // Adopts the directory a job wrote and keeps (a wear run with its checkpoint): the result
  // files in it, read back when asked for.
  FileResult(std::string command, std::filesystem::path dir);
  FileResult(const FileResult&) = delete;
  FileResult& operator=(const FileResult&) = delete;

  // A CSV result file: its rows, and write(path) the results layer's writer of that file kind
  // over the same result objects (captured by the function).
  void add_table(std::string file, results::Table table, std::function<void(const std::string& path)> write);
  // A JSON result file (summary.json; creep: creep.json), the one `summary` gives.
  void add_summary(std::string file, nlohmann::ordered_json document);

  const std::string& command() const noexcept { return command_; }
  std::vector<std::string> files() const;     // result file names, sorted
  void save(const std::string& dir) const;    // creates dir; writes every result file
  py::dict tables();                          // {"map": {"speed": array, ...}, ...}
  py::dict summary();                         // the summary file, {} if there is none

 private:
  struct CsvFile {
    std::string name;
    results::Table table;  // handed to Python (and emptied) when `tables` is first asked for
    std::function<void(const std::string& path)> write;
  };
  std::string command_;
  std::vector<CsvFile> csv_;
  std::string summary_file_;
  nlohmann::ordered_json summary_document_;
  std::filesystem::path dir_;  // an adopted directory, or empty
  py::object tables_, summary_;  // made on first use
};

}  // namespace wheelset::python
