#pragma once
// What the sections of report.html share (report_html.cpp, report_summary.cpp): HTML
// escaping, the number format of the prose and tables, and a figure's anchor.

#include <cstdio>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace wheelset::figures::report {

using json = nlohmann::json;

inline std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// A number in the report's prose and tables (%.<digits>g).
inline std::string number_text(double v, int digits = 6) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The anchor of a figure: its directory relative to the report and its name, '/' -> '-'
// ("fig5_map/figures", "stability_map" -> "fig5_map-figures-stability_map").
inline std::string figure_anchor(const std::string& rel, const std::string& name) {
  std::string id = rel + "-" + name;
  for (char& c : id)
    if (c == '/') c = '-';
  return id;
}

// A unit of a displayed value: the value in study.json times `scale` is the shown number.
struct ShownUnit {
  const char* name;
  double scale;
};
inline constexpr ShownUnit metre_per_second{"m/s", 1.0};
inline constexpr ShownUnit millimetre{"mm", 1e3};  // from m
inline constexpr ShownUnit joule{"J", 1.0};

// The value at a dotted path below study.json's "numbers" (array elements by index:
// "contact_table.rows.0.v_cr"), or nullptr.
const json* at_path(const json& numbers, const std::string& key);
// A table cell showing that value with 4 digits in `unit` and carrying it exactly
// (data-key, data-value), or "none found" where it is null or missing.
std::string value_cell(const json& numbers, const std::string& key, const ShownUnit& unit);

// The summary of answers at the top of the report (report_summary.cpp), from study.json's
// numbers. `has_file(rel)`: a file exists relative to the report; `has_figure(anchor)`: a
// figure of that anchor is in the report. Only what exists is linked.
std::string summary_html(const json& study, const std::function<bool(const std::string&)>& has_file,
                         const std::function<bool(const std::string&)>& has_figure);

// The table of the contact models (study.json numbers.contact_table, docs/contact.md), or
// nothing where the study has none.
std::string contact_table_html(const json& study);

// The section beyond the paper's wheelset (report_beyond.cpp): real profiles, the irregular
// track and the car against the paper's model (study.json numbers.real_profiles,
// irregular_track, car), or nothing where the study has none of them.
std::string beyond_paper_html(const json& study);

}  // namespace wheelset::figures::report
