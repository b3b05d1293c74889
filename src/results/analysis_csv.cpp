#include "wheelset/results/analysis_csv.hpp"


#include "wheelset/io/csv.hpp"

namespace wheelset::results {

namespace {
// phase_portrait.csv: lateral pair, yaw pair, longitudinal pair
const int phase_order[] = {Y, YDOT, PSI, PSIDOT, X, XDOT};
}  // namespace

void write_psd_csv(const std::string& path, const PsdTable& psd) {
  std::vector<std::string> columns = {"frequency_hz"};
  for (const auto& d : psd.density) columns.push_back(d.first);
  io::write_csv_rows(path, columns, psd.frequency_hz.size(), [&](io::CsvRow& r, std::size_t b) {
    r.number(psd.frequency_hz[b]);
    for (const auto& d : psd.density) r.number(d.second[b]);
  });
}

PsdTable read_psd_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  PsdTable p;
  p.frequency_hz = c.numbers("frequency_hz");
  for (const std::string& name : c.columns())
    if (name.rfind("psd_", 0) == 0) p.density.emplace_back(name, c.numbers(name));
  return p;
}

void write_phase_portrait_csv(const std::string& path, const PhasePortrait& p) {
  std::vector<std::string> columns = {"t"};
  for (int k : phase_order) columns.emplace_back(state_names[k]);
  io::write_csv_rows(path, columns, p.t.size(), [&](io::CsvRow& r, std::size_t i) {
    r.number(p.t[i]);
    for (int k : phase_order) r.number(p.x[i][k]);
  });
}

PhasePortrait read_phase_portrait_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  PhasePortrait p;
  p.t = c.numbers("t");
  p.x.assign(p.t.size(), State::Zero());
  for (int k : phase_order) {
    const std::vector<double> v = c.numbers(state_names[k]);
    for (std::size_t i = 0; i < v.size(); ++i) p.x[i][k] = v[i];
  }
  return p;
}

void write_lyapunov_csv(const std::string& path, const std::vector<std::pair<double, double>>& history) {
  io::write_csv(path, {"t", "largest_exponent"}, history,
            [](io::CsvRow& r, const std::pair<double, double>& h) { r.number(h.first).number(h.second); });
}

std::vector<std::pair<double, double>> read_lyapunov_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<double> t = c.numbers("t"), l = c.numbers("largest_exponent");
  std::vector<std::pair<double, double>> v;
  for (std::size_t i = 0; i < t.size(); ++i) v.emplace_back(t[i], l[i]);
  return v;
}

}  // namespace wheelset::results
