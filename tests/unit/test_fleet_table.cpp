// FLEET.csv (docs/model.md §30.1): RFC 4180 records (fields with commas, quotes and line
// breaks), units in the header or in the cells converted as units/units.hpp converts them,
// carried fields kept as their text, bad headers refused, bad cells rejecting their row with
// the column named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "wheelset/input/fleet_table.hpp"
#include "wheelset/study/fleet_rows.hpp"

using namespace wheelset;
using input::parse_fleet_table;

namespace {

// The message of the exception parse_fleet_table throws on text, "" if none.
std::string header_error(const std::string& text) {
  try {
    (void)parse_fleet_table(text, "FLEET.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

// RFC 4180 section 2: a quoted field holds commas, doubled quotes and line breaks; the raw text
// is kept as it stood, the value is undone.
TEST(FleetCsvRecords, QuotedFields) {
  const auto r = input::split_csv_records("a,\"b,\"\"c\"\"\",d\r\n\"x\ny\",,\"\"\n\n", "t");
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].value.size(), 3u);
  EXPECT_EQ(r[0].value[1], "b,\"c\"");
  EXPECT_EQ(r[0].raw[1], "\"b,\"\"c\"\"\"");
  EXPECT_EQ(r[1].value[0], "x\ny");
  EXPECT_EQ(r[1].line, 2);
  EXPECT_EQ(r[1].value[1], "");
  EXPECT_EQ(r[1].raw[2], "\"\"");
  EXPECT_THROW((void)input::split_csv_records("a,\"b\n", "t"), std::runtime_error);
  EXPECT_THROW((void)input::split_csv_records("a,\"b\"c\n", "t"), std::runtime_error);
  // the writer's quoting reads back to the same value
  for (const std::string v : {"plain", "with,comma", "with \"quote\"", "line\nbreak", " blank", ""}) {
    const auto back = input::split_csv_records(input::csv_field_text(v) + ",end\n", "t");
    ASSERT_EQ(back.size(), 1u) << v;
    EXPECT_EQ(back[0].value[0], v);
  }
}

// A unit in the header or in the cell gives the same SI value: 153.3 g m is 0.1533 kg m,
// 45 deg is pi/4, 90 km/h is 25 m/s; e_L in mm; a bare e is m.
TEST(FleetTable, UnitsInTheHeaderOrTheCells) {
  const auto t = parse_fleet_table(
      "id,unbalance_L [g m],unbalance_R,beta [deg],max_speed\n"
      "w1,153.3,153.3 g m,45,90 km/h\n"
      "w2,0,0.2 kg m,,\n",
      "FLEET.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  const auto& a = t.rows[0];
  EXPECT_EQ(a.error, "");
  EXPECT_TRUE(a.left.unbalance);
  EXPECT_DOUBLE_EQ(a.left.value, 0.1533);
  EXPECT_DOUBLE_EQ(a.right.value, 0.1533);
  EXPECT_DOUBLE_EQ(a.left.eccentricity(511.0), 0.1533 / 511.0);
  ASSERT_TRUE(a.beta.has_value());
  EXPECT_DOUBLE_EQ(*a.beta, std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(*a.max_speed, 25.0);
  const auto& b = t.rows[1];
  EXPECT_EQ(b.error, "");
  EXPECT_FALSE(b.beta.has_value());  // empty: unknown
  EXPECT_FALSE(b.max_speed.has_value());
  EXPECT_DOUBLE_EQ(b.right.value, 0.2);
  const auto e = parse_fleet_table("e_L [mm],e_R\n0.3,0.0002\n", "FLEET.csv");
  EXPECT_FALSE(e.rows[0].left.unbalance);
  EXPECT_DOUBLE_EQ(e.rows[0].left.value, 0.3e-3);
  EXPECT_DOUBLE_EQ(e.rows[0].right.value, 0.2e-3);
}

// Every bad cell rejects its row with a reason naming the column; the other rows are read.
TEST(FleetTable, BadCellsNameTheirColumn) {
  const auto t = parse_fleet_table(
      "id,unbalance_L,unbalance_R,beta,max_speed,wheel_L,scenario\n"
      "ok,100 g m,100 g m,90 deg,50,,\n"
      "unit,100 g qm,100 g m,,,,\n"
      "bare,100,100 g m,,,,\n"
      "nan,nan g m,100 g m,,,,\n"
      "negative,100 g m,-1 g m,,,,\n"
      "angle,100 g m,100 g m,45 mm,,,\n"
      "speed,100 g m,100 g m,,-3,,\n"
      "profile,100 g m,100 g m,,,S1002.csv,\n"
      "file,100 g m,100 g m,,,,no_such_scenario.toml\n"
      "empty,,100 g m,,,,\n"
      "short,100 g m\n",
      "dir/FLEET.csv");
  ASSERT_EQ(t.rows.size(), 11u);
  EXPECT_EQ(t.rows[0].error, "");
  const std::pair<std::size_t, std::string> expected[] = {
      {1, "column 'unbalance_L'"}, {2, "column 'unbalance_L'"}, {3, "column 'unbalance_L'"},
      {4, "column 'unbalance_R'"}, {5, "column 'beta'"},        {6, "column 'max_speed'"},
      {7, "column 'wheel_L'"},     {8, "column 'scenario'"},    {9, "column 'unbalance_L'"},
      {10, "fields for 7 columns"}};
  for (const auto& [row, text] : expected) {
    EXPECT_NE(t.rows[row].error.find(text), std::string::npos) << row << ": " << t.rows[row].error;
    EXPECT_EQ(t.rows[row].error.find('\n'), std::string::npos);
  }
  EXPECT_NE(t.rows[3].error.find("not finite"), std::string::npos) << t.rows[3].error;
  EXPECT_NE(t.rows[4].error.find("negative"), std::string::npos);
  // a profile file that is not there, relative to FLEET.csv (made absolute for the scenario's reader)
  EXPECT_NE(t.rows[7].error.find("no file '" + (std::filesystem::absolute("dir") / "S1002.csv").string() + "'"),
            std::string::npos) << t.rows[7].error;
  EXPECT_NE(t.rows[8].error.find("dir/no_such_scenario.toml"), std::string::npos);  // relative to FLEET.csv
  EXPECT_EQ(t.rows[10].cells.size(), 7u);  // padded to the header, for the output
}

// A unit in the header and in the cell is ambiguous and refused.
TEST(FleetTable, UnitInHeaderAndCellRefused) {
  const auto t = parse_fleet_table("unbalance_L [g m],unbalance_R [g m]\n100 g m,100\n", "FLEET.csv");
  EXPECT_NE(t.rows[0].error.find("column 'unbalance_L'"), std::string::npos);
  EXPECT_NE(t.rows[0].error.find("in the header"), std::string::npos);
}

// Carried columns: every field's text as it stood, quotes included, in the header's order.
TEST(FleetTable, CarriedFieldsKeepTheirText) {
  const auto t = parse_fleet_table(
      "depot,id,\"note, free\",unbalance_L,unbalance_R\n"
      "\"Köln, Hbf\",\"ws \"\"7\"\", left\",x,1 g m,2 g m\n",
      "FLEET.csv");
  ASSERT_EQ(t.header.size(), 5u);
  EXPECT_EQ(t.header[2], "\"note, free\"");
  EXPECT_EQ(t.rows[0].cells[0], "\"Köln, Hbf\"");
  EXPECT_EQ(t.rows[0].cells[1], "\"ws \"\"7\"\", left\"");
  EXPECT_EQ(t.rows[0].error, "");
}

// A bad header stops the table, naming the file and the column.
TEST(FleetTable, BadHeaderThrows) {
  EXPECT_NE(header_error("").find("FLEET.csv: empty file"), std::string::npos);
  EXPECT_NE(header_error("id,unbalance_L\n").find("'unbalance_R'"), std::string::npos);
  EXPECT_NE(header_error("unbalance_L,e_L,unbalance_R\n").find("'e_L'"), std::string::npos);
  EXPECT_NE(header_error("unbalance_L,unbalance_R,unbalance_R\n").find("appears twice"), std::string::npos);
  EXPECT_NE(header_error("unbalance_L [mm],unbalance_R\n").find("column 'unbalance_L'"), std::string::npos);
  EXPECT_NE(header_error("unbalance_L,unbalance_R,id [g]\n").find("column 'id'"), std::string::npos);
  EXPECT_NE(header_error("unbalance_L,unbalance_R,\"beta\n").find("FLEET.csv:1"), std::string::npos);
  EXPECT_THROW((void)input::read_fleet_table("/nonexistent/FLEET.csv"), std::runtime_error);
}

// The grid without --speeds (docs/model.md §30.4): from the lowest to the highest max_speed of
// the rows that were read, its ends exactly those speeds, rejected rows not counted.
TEST(FleetTable, DefaultSpeedGridSpansTheRowsSpeeds) {
  const input::FleetTable t = parse_fleet_table(
      "id,e_L,e_R,max_speed\n"
      "a,0.1 mm,0.1 mm,120\n"
      "b,0.1 mm,0.1 mm,500 km/h\n"
      "c,0.1 mm,0.1 mm,\n"
      "d,nan,0.1 mm,900\n",  // rejected: its speed does not stretch the grid
      "FLEET.csv");
  const std::vector<double> v = study::default_fleet_speeds(t);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(study::default_fleet_speed_points));
  EXPECT_EQ(v.front(), 120.0);
  EXPECT_EQ(v.back(), 500.0 / 3.6);  // the km/h cell's value, as the reader converts it
  for (std::size_t k = 1; k < v.size(); ++k)  // even steps, to rounding of the last bit
    EXPECT_NEAR(v[k] - v[k - 1], (500.0 / 3.6 - 120.0) / 6.0, 1e-12);
  // all rows at one speed: that speed alone; no max_speed anywhere: no grid
  EXPECT_EQ(study::default_fleet_speeds(parse_fleet_table("id,e_L,e_R,max_speed\na,0,0,150\nb,0,0,150\n", "F.csv")),
            std::vector<double>{150.0});
  EXPECT_THROW((void)study::default_fleet_speeds(parse_fleet_table("id,e_L,e_R\na,0,0\n", "F.csv")),
               std::invalid_argument);
}
