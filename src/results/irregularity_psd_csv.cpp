#include "wheelset/results/irregularity_psd_csv.hpp"

#include "wheelset/io/csv.hpp"
#include "wheelset/io/number_format.hpp"
#include "wheelset/results/irregularity_csv.hpp"

namespace wheelset::results {

namespace {

std::string psd_column(int c) { return std::string(irregularity_component_names[c]) + "_psd"; }
std::string target_column(int c) { return std::string(irregularity_component_names[c]) + "_target"; }

std::vector<std::string> columns() {
  std::vector<std::string> names = {"Omega"};
  for (int c = 0; c < irregularity_components; ++c) names.push_back(psd_column(c)), names.push_back(target_column(c));
  return names;
}

}  // namespace

void write_irregularity_psd_csv(const std::string& path, const IrregularityPsd& psd) {
  io::CsvWriter w(path, columns(),
                  {"Welch PSD of the realisation in irregularity.csv beside the target spectrum (docs/model.md §28.9); "
                   "Omega in rad/m, PSDs in m^2/(rad/m)",
                   "Welch: Hann window, 50 % overlap, " + std::to_string(psd.segments) + " segments of " +
                       io::format_number(psd.segment_length) + " m"});
  io::CsvRow row;
  for (std::size_t k = 0; k < psd.Omega.size(); ++k) {
    row.clear();
    row.number(psd.Omega[k]);
    for (int c = 0; c < irregularity_components; ++c) row.number(psd.estimated[c][k]), row.number(psd.target[c][k]);
    w.write(row);
  }
  w.commit();
}

IrregularityPsd read_irregularity_psd_csv(const std::string& path) {
  const io::CsvTable t = io::read_csv(path);
  IrregularityPsd psd;
  psd.Omega = t.numbers("Omega");
  for (int c = 0; c < irregularity_components; ++c) {
    psd.estimated[c] = t.numbers(psd_column(c));
    psd.target[c] = t.numbers(target_column(c));
  }
  return psd;
}

void write_irregularity_files(const std::filesystem::path& dir, const IrregularitySettings& settings) {
  const std::shared_ptr<const TrackIrregularity> track = make_track_irregularity(settings);
  write_irregularity_csv((dir / "irregularity.csv").string(), *track);
  write_irregularity_psd_csv((dir / "irregularity_psd.csv").string(), irregularity_psd(*track, settings));
}

}  // namespace wheelset::results
