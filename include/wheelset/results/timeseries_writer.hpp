#pragma once
// Streams the run's time series to CSV (one row per output sample, SI units), so that a
// long run never holds its history in memory. The file appears only when complete.

#include <string>

#include "wheelset/results/atomic_file.hpp"
#include "wheelset/model/equations_of_motion.hpp"

namespace wheelset::io {

// Column names in file order: t, the state, then the derived outputs.
const std::string& timeseries_header();

class TimeseriesWriter {
 public:
  explicit TimeseriesWriter(const std::string& path);
  // Appends a row; every value must be finite (the simulation checks before).
  void write(double t, const State& x, const Outputs& o);
  void commit() { file_.commit(); }
  long rows() const noexcept { return rows_; }

 private:
  AtomicFile file_;
  std::string line_;
  long rows_ = 0;
};

}  // namespace wheelset::io
