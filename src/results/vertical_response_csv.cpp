#include "wheelset/results/vertical_response_csv.hpp"

#include "wheelset/io/csv.hpp"

namespace wheelset::results {

namespace {

const std::vector<std::string> vertical_response_columns = {"speed", "rotation_frequency", "rigid_load_per_gpe",
                                                            "track_in_phase_load_per_gpe",
                                                            "track_anti_phase_load_per_gpe"};

}  // namespace

void write_vertical_response_csv(const std::string& path, const std::vector<LoadAmplitudePoint>& points) {
  io::write_csv(path, vertical_response_columns, points, [](io::CsvRow& r, const LoadAmplitudePoint& a) {
    r.number(a.speed).number(a.rotation_frequency).number(a.rigid).number(a.in_phase).number(a.anti_phase);
  });
}

std::vector<LoadAmplitudePoint> read_vertical_response_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(vertical_response_columns);
  std::vector<LoadAmplitudePoint> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i)
    v[i] = {c.number(i, k[0]), c.number(i, k[1]), c.number(i, k[2]), c.number(i, k[3]), c.number(i, k[4])};
  return v;
}

}  // namespace wheelset::results
