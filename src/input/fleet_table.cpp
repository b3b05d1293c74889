#include "wheelset/input/fleet_table.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "wheelset/units/units.hpp"
#include "wheelset/io/text_file.hpp"

namespace wheelset::input {

namespace {

// The parser's state over one record: the field being read, whether inside quotes.
struct RecordSplitter {
  std::string_view text;
  const std::string& where;
  std::size_t pos = 0;
  long line = 1;

  [[noreturn]] void fail(long at, const std::string& why) const {
    throw std::runtime_error(where + ":" + std::to_string(at) + ": " + why);
  }
  bool at_end_of_record() const { return pos >= text.size() || text[pos] == '\n' || text[pos] == '\r'; }
  void skip_line_break() {
    if (pos < text.size() && text[pos] == '\r') ++pos;
    if (pos < text.size() && text[pos] == '\n') ++pos;
    ++line;
  }
  // One field from pos; leaves pos on the comma or line break that ends it.
  void field(std::string& raw, std::string& value) {
    const std::size_t begin = pos;
    const bool quoted = pos < text.size() && text[pos] == '"';
    if (!quoted) {
      while (pos < text.size() && text[pos] != ',' && text[pos] != '\n' && text[pos] != '\r') ++pos;
      raw.assign(text.substr(begin, pos - begin));
      value = raw;
      return;
    }
    const long opened = line;
    ++pos;
    value.clear();
    for (;;) {
      if (pos >= text.size()) fail(opened, "a quoted field is not closed");
      const char c = text[pos++];
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') {
          value += '"';
          ++pos;
          continue;
        }
        break;
      }
      if (c == '\n') ++line;
      value += c;
    }
    if (!at_end_of_record() && text[pos] != ',') fail(line, "text after the closing quote of a field");
    raw.assign(text.substr(begin, pos - begin));
  }
};

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// The columns the table reads, with the quantity kind of their cells ("" for text).
enum class Column { id, unbalance_L, unbalance_R, e_L, e_R, beta, max_speed, scenario, wheel_L, wheel_R, r_L, r_R };
struct ColumnName {
  Column column;
  const char* name;
  const char* kind;
};
constexpr std::array<ColumnName, 12> read_columns{{{Column::id, "id", ""},
                                                   {Column::unbalance_L, "unbalance_L", "mass_times_length"},
                                                   {Column::unbalance_R, "unbalance_R", "mass_times_length"},
                                                   {Column::e_L, "e_L", "length"},
                                                   {Column::e_R, "e_R", "length"},
                                                   {Column::beta, "beta", "angle"},
                                                   {Column::max_speed, "max_speed", "speed"},
                                                   {Column::scenario, "scenario", ""},
                                                   {Column::wheel_L, "wheel_L", ""},
                                                   {Column::wheel_R, "wheel_R", ""},
                                                   {Column::r_L, "r_L", "length"},
                                                   {Column::r_R, "r_R", "length"}}};

// A read column of the header: where it is and the unit its header gives ("" if none).
struct HeaderColumn {
  const ColumnName* name = nullptr;
  std::size_t index = 0;
  std::string unit;
};

struct Header {
  std::vector<HeaderColumn> read;  // in the header's order
  const HeaderColumn* find(Column c) const {
    for (const HeaderColumn& h : read)
      if (h.name->column == c) return &h;
    return nullptr;
  }
};

Header parse_header(const CsvRecord& record, const std::string& path) {
  Header h;
  for (std::size_t i = 0; i < record.value.size(); ++i) {
    const std::string& field = record.value[i];
    std::string name = trimmed(field), unit;
    const auto open = field.find('[');
    if (open != std::string::npos) {
      const auto close = field.find(']', open);
      if (close == std::string::npos || !trimmed(std::string_view(field).substr(close + 1)).empty())
        throw std::runtime_error(path + ": header column '" + field + "': a unit is written as 'name [unit]'");
      name = trimmed(std::string_view(field).substr(0, open));
      unit = trimmed(std::string_view(field).substr(open + 1, close - open - 1));
    }
    const ColumnName* known = nullptr;
    for (const ColumnName& c : read_columns)
      if (name == c.name) known = &c;
    if (known == nullptr) continue;  // carried through
    for (const HeaderColumn& other : h.read)
      if (other.name == known) throw std::runtime_error(path + ": column '" + name + "' appears twice in the header");
    if (!unit.empty()) {
      if (*known->kind == '\0')
        throw std::runtime_error(path + ": column '" + name + "' holds text and takes no unit ('" + unit + "')");
      try {
        (void)units::parse_as("1 " + unit, known->kind);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path + ": column '" + name + "': unit '" + unit + "': " + e.what());
      }
    }
    h.read.push_back({known, i, unit});
  }
  for (const char* wheel : {"L", "R"}) {
    const bool left = *wheel == 'L';
    const HeaderColumn* hu = h.find(left ? Column::unbalance_L : Column::unbalance_R);
    const HeaderColumn* he = h.find(left ? Column::e_L : Column::e_R);
    const std::string w = wheel;
    if (hu != nullptr && he != nullptr)
      throw std::runtime_error(path + ": columns 'unbalance_" + w + "' and 'e_" + w + "' both give the wheel; use one");
    if (hu == nullptr && he == nullptr)
      throw std::runtime_error(path + ": no column 'unbalance_" + w + "' (or 'e_" + w + "') in the header");
  }
  // a measured radius is a pair: its mean and difference are what the model takes (§1.1)
  if ((h.find(Column::r_L) == nullptr) != (h.find(Column::r_R) == nullptr))
    throw std::runtime_error(path + ": column '" + (h.find(Column::r_L) ? "r_L" : "r_R") + "' without '" +
                             (h.find(Column::r_L) ? "r_R" : "r_L") + "': measured rolling radii come as a pair");
  return h;
}

// A cell of a quantity column in SI, by the header's unit or the cell's; throws
// std::invalid_argument with the reason (without the column's name).
double cell_quantity(const std::string& cell, const HeaderColumn& h) {
  const std::string text = trimmed(cell);
  double v = 0.0;
  if (h.unit.empty()) {
    v = units::parse_as(text, h.name->kind);
  } else {
    if (units::parse_quantity(text).has_unit)
      throw std::invalid_argument("'" + text + "': a unit in the cell and in the header ([" + h.unit + "])");
    v = units::parse_as(text + " " + h.unit, h.name->kind);
  }
  if (!std::isfinite(v)) throw std::invalid_argument("'" + text + "' is not finite");
  return v;
}

// Reads the row's cells of the read columns; returns the reason of the first bad one, "" if
// every one is good.
std::string read_cells(FleetRow& row, const std::vector<std::string>& values, const Header& h,
                       const std::filesystem::path& base) {
  for (const HeaderColumn& c : h.read) {
    const std::string& cell = values[c.index];
    const std::string name = c.name->name;
    const bool empty = trimmed(cell).empty();
    try {
      switch (c.name->column) {
        case Column::id: break;
        case Column::unbalance_L: case Column::unbalance_R: case Column::e_L: case Column::e_R: {
          if (empty) return "column '" + name + "': empty (a wheel's unbalance or e is needed)";
          const double v = cell_quantity(cell, c);
          if (v < 0.0) return "column '" + name + "': '" + trimmed(cell) + "' is negative";
          const bool left = c.name->column == Column::unbalance_L || c.name->column == Column::e_L;
          const bool unbalance = c.name->column == Column::unbalance_L || c.name->column == Column::unbalance_R;
          (left ? row.left : row.right) = WheelGpe{v, unbalance};
          break;
        }
        case Column::beta:
          if (!empty) row.beta = cell_quantity(cell, c);
          break;
        case Column::max_speed:
          if (empty) break;
          row.max_speed = cell_quantity(cell, c);
          if (!(*row.max_speed > 0.0)) return "column 'max_speed': '" + trimmed(cell) + "' is not above 0";
          break;
        case Column::scenario: {
          if (empty) break;
          const std::filesystem::path p(trimmed(cell));
          row.scenario = (p.is_absolute() ? p : base / p).lexically_normal().string();
          if (!std::filesystem::is_regular_file(row.scenario))
            return "column 'scenario': no file '" + row.scenario + "'";
          break;
        }
        case Column::wheel_L: case Column::wheel_R: {
          if (empty) break;
          const std::filesystem::path p(trimmed(cell));
          std::string& file = c.name->column == Column::wheel_L ? row.wheel_L : row.wheel_R;
          // absolute: the scenario's reader would take a relative one from the scenario's directory
          file = std::filesystem::absolute(p.is_absolute() ? p : base / p).lexically_normal().string();
          if (!std::filesystem::is_regular_file(file)) return "column '" + name + "': no file '" + file + "'";
          break;
        }
        case Column::r_L: case Column::r_R: {
          // the row's r0 and radius difference (docs/model.md §30.1, §1.1); both or neither is
          // checked once every cell is read
          if (empty) break;
          const double r = cell_quantity(cell, c);
          if (!(r > 0.0)) return "column '" + name + "': '" + trimmed(cell) + "' is not above 0";
          (c.name->column == Column::r_L ? row.r_L : row.r_R) = r;
          break;
        }
      }
    } catch (const std::invalid_argument& e) {
      return "column '" + name + "': " + e.what();
    }
  }
  if (row.r_L.has_value() != row.r_R.has_value())
    return std::string("column '") + (row.r_L ? "r_R" : "r_L") + "': empty while '" + (row.r_L ? "r_L" : "r_R") +
           "' is given (measured rolling radii come as a pair)";
  return {};
}

}  // namespace

std::vector<CsvRecord> split_csv_records(std::string_view text, const std::string& where) {
  std::vector<CsvRecord> records;
  RecordSplitter s{text, where};
  if (text.substr(0, 3) == "\xEF\xBB\xBF") s.pos = 3;  // a UTF-8 byte order mark, as spreadsheets write
  while (s.pos < text.size()) {
    if (s.at_end_of_record()) {  // a blank line
      s.skip_line_break();
      continue;
    }
    CsvRecord r;
    r.line = s.line;
    for (;;) {
      r.raw.emplace_back();
      r.value.emplace_back();
      s.field(r.raw.back(), r.value.back());
      if (s.pos < text.size() && text[s.pos] == ',') {
        ++s.pos;
        continue;
      }
      break;
    }
    s.skip_line_break();
    records.push_back(std::move(r));
  }
  return records;
}

std::string csv_field_text(std::string_view value) {
  const bool plain = value.find_first_of(",\"\r\n") == std::string_view::npos &&
                     (value.empty() || (value.front() != ' ' && value.back() != ' '));
  if (plain) return std::string(value);
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

FleetTable parse_fleet_table(std::string_view text, const std::string& path) {
  std::vector<CsvRecord> records = split_csv_records(text, path);
  if (records.empty()) throw std::runtime_error(path + ": empty file (a header is needed)");
  FleetTable t;
  t.path = path;
  const Header header = parse_header(records.front(), path);
  t.header = records.front().raw;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  const std::size_t columns = t.header.size();
  for (std::size_t k = 1; k < records.size(); ++k) {
    CsvRecord& r = records[k];
    FleetRow row;
    row.line = r.line;
    if (r.raw.size() != columns) {
      row.error = "the row has " + std::to_string(r.raw.size()) + " fields for " + std::to_string(columns) +
                  " columns";
      r.raw.resize(columns);  // the fields there are, in their columns, for the output
      row.cells = std::move(r.raw);
      t.rows.push_back(std::move(row));
      continue;
    }
    row.error = read_cells(row, r.value, header, base);
    row.cells = std::move(r.raw);
    t.rows.push_back(std::move(row));
  }
  return t;
}

FleetTable read_fleet_table(const std::string& path) {
  return parse_fleet_table(io::read_text_file(path), path);
}

}  // namespace wheelset::input
