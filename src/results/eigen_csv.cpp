#include "wheelset/results/eigen_csv.hpp"

#include <stdexcept>

#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {
const std::vector<std::string> columns = {"speed", "mode", "re", "im", "frequency_hz", "damping_ratio"};

// The rows of the file and of its table: one per speed and mode.
template <class Writer>  // CsvWriter or TableWriter
void write_eigen_rows(Writer& w, const std::vector<RootLocusPoint>& locus) {
  typename Writer::Row r;
  for (const RootLocusPoint& pt : locus)
    for (int k = 0; k < state_size; ++k) {
      const Eigenmode& m = pt.modes[static_cast<std::size_t>(k)];
      r.clear();
      r.number(pt.speed).integer(k).number(m.lambda.real()).number(m.lambda.imag());
      r.number(m.frequency_hz).number(m.damping_ratio);
      w.write(r);
    }
}

}  // namespace

void write_eigen_csv(const std::string& path, const std::vector<RootLocusPoint>& locus) {
  io::CsvWriter w(path, columns);
  write_eigen_rows(w, locus);
  w.commit();
}

Table eigen_table(const std::vector<RootLocusPoint>& locus) {
  TableWriter w(columns);
  write_eigen_rows(w, locus);
  return std::move(w).take();
}

std::vector<RootLocusPoint> read_eigen_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(columns);
  if (c.rows() % state_size != 0)
    throw std::runtime_error(path + ": " + std::to_string(c.rows()) + " rows, not " + std::to_string(state_size) +
                             " modes per speed");
  std::vector<RootLocusPoint> v(c.rows() / state_size);
  for (std::size_t i = 0; i < c.rows(); ++i) {
    RootLocusPoint& pt = v[i / state_size];
    const long long mode = c.integer(i, k[1]);
    if (mode != static_cast<long long>(i % state_size))
      throw std::runtime_error(path + ":" + std::to_string(c.line(i)) + ": modes must run 0.." +
                               std::to_string(state_size - 1) + " per speed");
    pt.speed = c.number(i, k[0]);
    Eigenmode& m = pt.modes[static_cast<std::size_t>(mode)];
    m.lambda = {c.number(i, k[2]), c.number(i, k[3])};
    m.frequency_hz = c.number(i, k[4]);
    m.damping_ratio = c.number(i, k[5]);
  }
  return v;
}

}  // namespace wheelset::results
