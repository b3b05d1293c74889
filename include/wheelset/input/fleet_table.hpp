#pragma once
// A fleet's or a wheel shop's measurement table, FLEET.csv (docs/model.md §30.1): one row per
// wheelset, a header of named columns, units in the header ("unbalance_L [g m]") or in the
// cells ("120 g m"), RFC 4180 quoting. The columns the tool reads are checked here, once; every
// other column is carried through as the text it had in the file. A bad header or an
// unreadable file throws (the command stops, nothing written); a bad cell rejects its row
// only, with a one-line reason naming the column.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wheelset::input {

// One record of a CSV text split into its fields: `raw` is each field's text as it stood
// (quotes included), `value` its content (quotes removed, doubled quotes undone).
struct CsvRecord {
  std::vector<std::string> raw, value;
  long line = 0;  // 1-based line where the record starts
};

// Splits CSV text into records (RFC 4180; a quoted field may hold commas, quotes and line
// breaks; "\r\n" ends a record as "\n" does; blank lines are skipped). Throws
// std::runtime_error("<where>:<line>: ...") on an unterminated quote or text after a closing
// quote.
std::vector<CsvRecord> split_csv_records(std::string_view text, const std::string& where);

// The text of a field for a CSV file: as is, or quoted (quotes doubled) when it holds a comma,
// a quote, a line break or leading/trailing blanks.
std::string csv_field_text(std::string_view value);

// A wheel's eccentricity as the row gives it: an unbalance U [kg m] (e = U / m_w with the row's
// scenario, docs/model.md §5.1) or the GPE e itself [m].
struct WheelGpe {
  double value = 0.0;
  bool unbalance = false;
  double eccentricity(double m_w) const { return unbalance ? value / m_w : value; }  // [m]
};

struct FleetRow {
  long line = 0;                   // in FLEET.csv
  std::vector<std::string> cells;  // every field's raw text, one per header column
  WheelGpe left, right;
  std::optional<double> beta;       // [rad]; empty: unknown
  std::optional<double> max_speed;  // [m/s]; empty: the top of --speeds
  std::string scenario;             // resolved against FLEET.csv's directory; empty: the command's
  // the wheels' measured profile files (docs/model.md §30.1), resolved against FLEET.csv's
  // directory; empty: the scenario's [geometry] wheel for that wheel
  std::string wheel_L, wheel_R;
  // the wheels' measured rolling radii [m] (docs/model.md §30.1, §1.1): both or neither
  std::optional<double> r_L, r_R;
  std::string error;                // non-empty: the row is rejected, this is the reason
};

struct FleetTable {
  std::string path;
  std::vector<std::string> header;  // each header field's raw text
  std::vector<FleetRow> rows;
};

// Reads FLEET.csv. Throws std::runtime_error("<path>: ...") when it cannot be read, has no
// header, or its header is bad (docs/model.md §30.4), naming the column.
FleetTable read_fleet_table(const std::string& path);

// The same from text; `path` names it in messages and is the base of relative scenario paths.
FleetTable parse_fleet_table(std::string_view text, const std::string& path);

}  // namespace wheelset::input
