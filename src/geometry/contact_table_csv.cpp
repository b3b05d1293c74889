#include "wheelset/geometry/contact_table_csv.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "wheelset/geometry/profile.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::geometry {

namespace {

constexpr std::size_t n_point_fields = 10;
const char* const point_fields[n_point_fields] = {"r", "gamma", "ycp_rail", "ycp_wheel", "a", "b",
                                                  "C11", "C22", "C23", "C33"};
const char* const sides[2] = {"_L", "_R"};

std::vector<std::string> table_columns() {
  std::vector<std::string> c = {"y", "delta_r", "roll", "z"};
  for (const char* side : sides) {
    for (const char* f : point_fields) c.push_back(std::string(f) + side);
    c.push_back(std::string("n_contacts") + side);
    for (const char* f : point_fields) c.push_back(std::string(f) + side + "_2");
  }
  return c;
}

void point_numbers(io::CsvRow& row, const ContactPoint* p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  row.number(p ? p->r : nan).number(p ? p->gamma : nan).number(p ? p->y_rail : nan).number(p ? p->y_wheel : nan);
  row.number(p ? p->a : nan).number(p ? p->b : nan);
  row.number(p ? p->C11 : nan).number(p ? p->C22 : nan).number(p ? p->C23 : nan).number(p ? p->C33 : nan);
}

// The columns a reader may find, each present or not.
struct Columns {
  using Index = std::optional<std::size_t>;
  Index y, delta_r, roll, z;
  struct Point {
    Index field[n_point_fields];
  };
  struct Side {
    Point first, second;
    Index n_contacts;
  } side[2];
};

Columns::Index find(const io::CsvTable& t, const std::string& name) {
  if (!t.has(name)) return std::nullopt;
  return t.column(name);
}

Columns find_columns(const io::CsvTable& t) {
  Columns c;
  c.y = find(t, "y"), c.delta_r = find(t, "delta_r"), c.roll = find(t, "roll"), c.z = find(t, "z");
  for (int j = 0; j < 2; ++j) {
    for (std::size_t f = 0; f < n_point_fields; ++f) {
      c.side[j].first.field[f] = find(t, point_fields[f] + std::string(sides[j]));
      c.side[j].second.field[f] = find(t, point_fields[f] + std::string(sides[j]) + "_2");
    }
    c.side[j].n_contacts = find(t, std::string("n_contacts") + sides[j]);
  }
  std::string missing;
  auto need = [&](const Columns::Index& i, const std::string& name) {
    if (!i) missing += (missing.empty() ? "" : ", ") + name;
  };
  need(c.y, "y");
  for (int j = 0; j < 2; ++j) {
    need(c.side[j].first.field[0], std::string("r") + sides[j]);
    need(c.side[j].first.field[1], std::string("gamma") + sides[j]);
  }
  if (!missing.empty())
    throw ProfileError(t.path() + ": a contact table needs the columns y, r_L, gamma_L, r_R, gamma_R; missing: " +
                       missing);
  return c;
}

double value_or_nan(const io::CsvTable& t, std::size_t row, const Columns::Index& c) {
  return c ? t.number(row, *c) : std::numeric_limits<double>::quiet_NaN();
}

[[noreturn]] void bad_row(const io::CsvTable& t, std::size_t row, std::size_t column, const std::string& why) {
  throw ProfileError(t.path() + ":" + std::to_string(t.line(row)) + ": column '" + t.columns()[column] + "': " + why);
}

ContactPoint point_at(const io::CsvTable& t, std::size_t row, const Columns::Point& c, bool required) {
  ContactPoint p;
  p.r = value_or_nan(t, row, c.field[0]), p.gamma = value_or_nan(t, row, c.field[1]);
  p.y_rail = value_or_nan(t, row, c.field[2]), p.y_wheel = value_or_nan(t, row, c.field[3]);
  p.a = value_or_nan(t, row, c.field[4]), p.b = value_or_nan(t, row, c.field[5]);
  p.C11 = value_or_nan(t, row, c.field[6]), p.C22 = value_or_nan(t, row, c.field[7]);
  p.C23 = value_or_nan(t, row, c.field[8]), p.C33 = value_or_nan(t, row, c.field[9]);
  p.A = p.B = std::numeric_limits<double>::quiet_NaN();  // the file has no curvatures
  if (required) {
    if (!(std::isfinite(p.r) && p.r > 0.0)) bad_row(t, row, *c.field[0], "a rolling radius must be finite and > 0");
    if (!(std::abs(p.gamma) < 0.5 * std::numbers::pi))
      bad_row(t, row, *c.field[1], "a contact angle must be finite and inside (-90, 90) deg (in rad)");
  }
  return p;
}

}  // namespace

void write_contact_table_csv(const std::string& path, const ContactTable& table) {
  io::CsvWriter w(path, table_columns(),
                  {"rigid contact, yaw neglected (docs/model.md §26); SI: m, rad",
                   "rail crowns at |Y| = " + io::format_number(table.rail_crown_Y) + " m, tape circles at |Y| = " +
                       io::format_number(table.tape_circle_Y) + " m"});
  io::CsvRow row;
  for (const ContactRow& r : table.rows) {
    row.clear();
    row.number(r.y).number(r.delta_r).number(r.roll).number(r.z);
    for (const WheelContact* wc : {&r.L, &r.R}) {
      point_numbers(row, &wc->first);
      row.integer(wc->n_contacts());
      point_numbers(row, wc->second ? &*wc->second : nullptr);
    }
    w.write(row);
  }
  w.commit();
}

ContactTable read_contact_table_csv(const std::string& path) {
  io::CsvTable t;
  try {
    t = io::read_csv(path);
  } catch (const std::exception& e) {
    throw ProfileError(e.what());
  }
  const Columns c = find_columns(t);
  ContactTable table;
  table.rail_crown_Y = table.tape_circle_Y = std::numeric_limits<double>::quiet_NaN();
  try {
    for (std::size_t i = 0; i < t.rows(); ++i) {
      ContactRow r;
      r.y = t.number(i, *c.y);
      if (!std::isfinite(r.y)) bad_row(t, i, *c.y, "a lateral displacement must be finite");
      if (!table.rows.empty() && r.y < table.rows.back().y) bad_row(t, i, *c.y, "y must not decrease");
      r.roll = value_or_nan(t, i, c.roll), r.z = value_or_nan(t, i, c.z);
      WheelContact* wheel[2] = {&r.L, &r.R};
      for (int j = 0; j < 2; ++j) {
        const Columns::Side& s = c.side[j];
        wheel[j]->first = point_at(t, i, s.first, true);
        if (s.n_contacts) {
          const long long n = t.integer(i, *s.n_contacts);
          if (n != 1 && n != 2) bad_row(t, i, *s.n_contacts, "must be 1 or 2");
          if (n == 2) wheel[j]->second = point_at(t, i, s.second, s.second.field[0] && s.second.field[1]);
        }
      }
      r.delta_r = c.delta_r ? t.number(i, *c.delta_r) : r.L.first.r - r.R.first.r;
      if (r.L.second || r.R.second) table.jumps.push_back(r.y);
      table.rows.push_back(r);
    }
  } catch (const ProfileError&) {
    throw;
  } catch (const std::exception& e) {
    throw ProfileError(e.what());
  }
  if (table.rows.size() < 2) throw ProfileError(path + ": a contact table needs at least 2 rows");
  return table;
}

}  // namespace wheelset::geometry
