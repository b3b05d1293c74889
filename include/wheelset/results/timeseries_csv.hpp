#pragma once
// timeseries.csv of a run: one row per output sample, SI units, columns t, the state, then
// the derived outputs (docs/model.md §4). The writer streams, so that a long run never holds
// its history in memory, and formats on a thread of its own (BackgroundCsvWriter), so that
// the formatting of a fine output overlaps the run; the file appears only when complete.
// Given the outputs' evaluation (SampleOutputsFn), the writer's thread also evaluates each
// sample's outputs from its state, which the run then hands over alone (write_state).

#include <algorithm>
#include <array>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/model/equations_of_motion.hpp"
#include "wheelset/io/background_csv_writer.hpp"

namespace wheelset::results {

// Column names in file order.
const std::vector<std::string>& timeseries_columns();
const std::string& timeseries_header();  // the same joined by commas

// One row's values in column order [SI]: what the file holds and what a front end that keeps
// the run in memory (the Python module) stores per column.
inline constexpr std::size_t timeseries_column_count = 24;
using TimeseriesValues = std::array<double, timeseries_column_count>;
TimeseriesValues timeseries_values(double t, const State& x, const Outputs& o);

// The columns the track model adds after those (docs/model.md §17): z, phi, dQ_L, dQ_R
// and the rail, sleeper and ballast displacements under each wheel [SI]. N_L, N_R are
// then the dynamic Hertz loads.
const std::vector<std::string>& timeseries_vertical_columns();
inline constexpr std::size_t timeseries_vertical_column_count = 10;
using TimeseriesVerticalValues = std::array<double, timeseries_vertical_column_count>;
TimeseriesVerticalValues timeseries_vertical_values(const Outputs& o);
// The file's columns: timeseries_columns(), and with the track model its vertical ones.
std::vector<std::string> timeseries_columns_of(bool vertical);

// A sample's lateral state x and outputs o from t and the whole state of the run's system
// (its vertical model's: 6 values, or more with the track model); false when they are not
// all finite (the run then has no such sample). Called on the writer's thread.
using SampleOutputsFn =
    std::function<bool(double t, std::span<const double> state, State& x, Outputs& o)>;

class TimeseriesWriter {
 public:
  // vertical: also write the track model's columns (the rigid model's file is unchanged)
  explicit TimeseriesWriter(const std::string& path, bool vertical = false);
  // Rows from states (write_state) of state_size values, their outputs evaluated by outputs
  // on the writer's thread.
  TimeseriesWriter(const std::string& path, bool vertical, SampleOutputsFn outputs, std::size_t state_size);
  // Appends a row; every value must be finite (the simulation checks before). A write
  // error of the formatting thread is thrown by a later write or by commit.
  void write(double t, const State& x, const Outputs& o);
  void write(const TimeseriesValues& values);
  // Appends the sample at t of the whole state (only with a SampleOutputsFn); its row is
  // computed on the writer's thread.
  void write_state(double t, std::span<const double> state) {
    file_.append_row([&](std::span<double> record) {
      record[0] = t;
      std::copy(state.begin(), state.end(), record.begin() + 1);
    });
  }
  // A whole row of either model, in the order of timeseries_columns_of(vertical) [SI].
  void write_row(std::span<const double> values) { file_.write_numbers(values); }
  // Commits the file once every row is written; false (no file) if a SampleOutputsFn
  // found a sample not finite: the rows from there on are not written.
  bool commit() { return file_.commit(); }
  long rows() const noexcept { return file_.rows(); }

 private:
  static void fill_row(std::span<double> row, double t, const State& x, const Outputs& o, bool vertical);
  bool vertical_;
  io::BackgroundCsvWriter file_;
};

// The file read back by column (column-major: a PSD or section takes whole columns).
struct TimeseriesTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // one per name, rows() values each [SI]
  std::size_t rows() const noexcept { return columns.empty() ? 0 : columns[0].size(); }
  bool has(std::string_view name) const noexcept;
  const std::vector<double>& column(std::string_view name) const;  // throws std::runtime_error
};

// Reads a timeseries.csv; it must hold t and the state columns, every cell a number.
// Throws std::runtime_error("<path>[:<line>]: ...").
TimeseriesTable read_timeseries_csv(const std::string& path);

}  // namespace wheelset::results
