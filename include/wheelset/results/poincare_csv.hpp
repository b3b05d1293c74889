#pragma once
// The poincare.csv files (docs/model.md §10): the section points of a bifurcation sweep
// (direction, speed, section, t, state) and of one run analysed by `wheelset analyze`
// (section, t, state). section names the kind: "stroboscopic" (t = k T, forced system) or
// "ydot0" (ydot = 0, y > 0, autonomous system). State in SI units.

#include <string>
#include <vector>

#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/analysis/poincare.hpp"
#include "wheelset/model/enum_names.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

enum class SectionKind { Stroboscopic, YdotZero };
inline constexpr EnumName<SectionKind> section_kind_names[] = {{SectionKind::Stroboscopic, "stroboscopic"},
                                                               {SectionKind::YdotZero, "ydot0"}};
constexpr std::span<const EnumName<SectionKind>> enum_names(SectionKind) noexcept { return section_kind_names; }
inline SectionKind section_kind(bool forced) noexcept { return forced ? SectionKind::Stroboscopic : SectionKind::YdotZero; }

struct SweepSectionRow {
  bool down = false;   // from the sweep down
  double speed = 0.0;  // [m/s]
  SectionKind kind = SectionKind::YdotZero;
  SectionPoint point;
};

// Every point of sp.section(forced) of each swept speed, in sweep order.
void write_sweep_sections_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced);
Table sweep_sections_table(const std::vector<SweepPoint>& sweep, bool forced);  // the file's rows in memory (table.hpp)
std::vector<SweepSectionRow> read_sweep_sections_csv(const std::string& path);

struct RunSections {
  SectionKind kind = SectionKind::YdotZero;
  std::vector<SectionPoint> points;
};
void write_run_sections_csv(const std::string& path, const RunSections& sections);
RunSections read_run_sections_csv(const std::string& path);

// Whether a poincare.csv is of a sweep (has the direction column) rather than of one run.
bool is_sweep_sections_csv(const std::string& path);

}  // namespace wheelset::results
