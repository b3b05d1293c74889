// `wheelset fleet` driven as a user would (docs/model.md §30): the input's fields carried
// through as their text, bad rows rejected with their column named while every other row
// comes out as in a run without them, a bad header refused with nothing written, and
// fleet.csv byte for byte the same on one thread and on two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "command_output.hpp"
#include "fleet_test_support.hpp"
#include "wheelset/input/fleet_table.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/results/fleet_csv.hpp"
#include "wheelset_test_paths.hpp"

namespace fs = std::filesystem;

namespace {

using Result = CommandResult;
Result run(const std::string& args) { return run_wheelset(args); }

using wheelset::fleet_test::data;
using wheelset::fleet_test::read;
using wheelset::fleet_test::row_of;
using wheelset::fleet_test::scratch;

// Short runs and a coarse search, as in test_fleet.cpp: the rows are limited by wheel lift.
Result fleet(const std::string& table, const fs::path& out, int threads, const std::string& extra = "") {
  return run("fleet " + data + "paper.toml " + data + table + " --out " + out.string() +
             wheelset::fleet_test::coarse_search + " -j " + std::to_string(threads) + " " + extra);
}

}  // namespace

// Every input record's fields come out first, as their text stood (quotes, blanks, order),
// and the header with them.
TEST(FleetCli, CarriedFieldsSurviveExactly) {
  const fs::path out = scratch("carried");
  const Result r = fleet("fleet.csv", out, 2);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto in = wheelset::input::split_csv_records(read(data + "fleet.csv"), "in");
  const auto got = wheelset::input::split_csv_records(read(out / "fleet.csv"), "out");
  ASSERT_EQ(in.size(), got.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    ASSERT_GE(got[k].raw.size(), in[k].raw.size());
    for (std::size_t c = 0; c < in[k].raw.size(); ++c) EXPECT_EQ(got[k].raw[c], in[k].raw[c]) << k << ", " << c;
  }
  // and the reader of fleet.csv gives them back with the verdicts
  const wheelset::results::FleetCsv back = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  ASSERT_EQ(back.rows.size(), in.size() - 1);
  EXPECT_EQ(back.input_header, in[0].raw);
  for (const auto& row : back.rows) {
    EXPECT_EQ(row.status, "ok");
    EXPECT_TRUE(std::isnan(row.km_to_reprofiling));  // no --life: the life columns are empty
    EXPECT_EQ(row.reprofiling_limit, "");
  }
  EXPECT_TRUE(fs::exists(out / "fleet_summary.json"));
}

// Bad rows (an unknown unit, a missing scenario file, NaN, a negative unbalance, a speed above
// the grid, a profile column) are rejected with a one-line reason naming the column, the
// exit code is 3, and the other rows are those of the file without the bad rows, byte for byte.
TEST(FleetCli, BadRowsNameTheirColumnAndLeaveTheOthers) {
  const fs::path good = scratch("good"), bad = scratch("bad");
  ASSERT_EQ(fleet("fleet.csv", good, 2).code, 0);
  const Result r = fleet("fleet_bad_rows.csv", bad, 2);
  ASSERT_EQ(r.code, 3) << r.output;
  const auto rows = wheelset::input::split_csv_records(read(bad / "fleet.csv"), "bad");
  const auto expected = wheelset::input::split_csv_records(read(good / "fleet.csv"), "good");
  const std::vector<std::string> bad_columns{"unbalance_L", "scenario", "unbalance_L", "unbalance_R", "max_speed",
                                             "wheel_L"};
  std::size_t next_good = 1, next_bad = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::size_t n = rows[k].value.size();
    if (rows[k].value[n - wheelset::results::fleet_result_columns().size()] == "error") {
      ASSERT_LT(next_bad, bad_columns.size());
      const std::string& reason = rows[k].value[n - 1];
      EXPECT_EQ(reason.rfind("column '" + bad_columns[next_bad] + "'", 0), 0u) << reason;
      EXPECT_EQ(reason.find('\n'), std::string::npos);
      ++next_bad;
      continue;
    }
    ASSERT_LT(next_good, expected.size());
    EXPECT_EQ(rows[k].raw, expected[next_good].raw) << "row " << k;
    ++next_good;
  }
  EXPECT_EQ(next_bad, bad_columns.size());
  EXPECT_EQ(next_good, expected.size());
  const std::string summary = read(bad / "fleet_summary.json");
  EXPECT_NE(summary.find("\"rejected\": 6"), std::string::npos) << summary;
}

// A bad header (both unbalance_L and e_L) and an unreadable file: one line naming the file and
// the column, exit 2, nothing written (the output directory is not even created).
TEST(FleetCli, BadHeaderStopsWithNothingWritten) {
  const fs::path out = scratch("bad_header");
  const Result r = fleet("bad_header.csv", out, 1);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_header.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'e_L'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;  // one line
  EXPECT_FALSE(fs::exists(out));
  const Result missing = fleet("no_such_fleet.csv", out, 1);
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no_such_fleet.csv"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(out));
}

// Each row is a pure function of its cells and the settings (docs/model.md §18): fleet.csv on
// one thread and on two, byte for byte, with rows decided from the surface and run exactly.
TEST(FleetCli, OneAndTwoThreadsGiveTheSameFile) {
  const fs::path one = scratch("j1"), two = scratch("j2");
  ASSERT_EQ(fleet("fleet_bad_rows.csv", one, 1).code, 3);
  ASSERT_EQ(fleet("fleet_bad_rows.csv", two, 2).code, 3);
  const std::string a = read(one / "fleet.csv"), b = read(two / "fleet.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find(",surface,"), std::string::npos);
  EXPECT_NE(a.find(",exact,"), std::string::npos);
}

// --report: fleet.html from fleet.csv alone, with the pass rate and the rows not admissible in
// the order of their margins as fleet.csv gives them, and the two figures beside it.
TEST(FleetCli, ReportListsTheFailingRowsByMargin) {
  const fs::path out = scratch("report");
  ASSERT_EQ(fleet("fleet_bad_rows.csv", out, 2, "--report").code, 3);
  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  std::vector<std::pair<double, std::string>> failing;
  std::size_t passed = 0, computed = 0;
  for (const auto& r : f.rows) {
    if (r.status != "ok") continue;
    ++computed;
    passed += r.admissible;
    if (!r.admissible) failing.emplace_back(r.margin_mm, wheelset::input::split_csv_records(r.input[0] + "\n", "id")[0].value[0]);
  }
  ASSERT_GE(failing.size(), 2u);
  std::sort(failing.begin(), failing.end());
  const std::string html = read(out / "fleet.html");
  EXPECT_NE(html.find("Admissible at their speed: " + std::to_string(passed) + " of " + std::to_string(computed)),
            std::string::npos) << html;
  std::size_t at = 0;
  for (const auto& [margin, id] : failing) {
    std::string escaped;
    for (char c : id) escaped += c == '"' ? std::string("&quot;") : std::string(1, c);
    const std::size_t found = html.find("<td>" + escaped + "</td>", at);
    ASSERT_NE(found, std::string::npos) << id;
    at = found;
  }
  EXPECT_TRUE(fs::exists(out / "figures" / "fleet_margin_histogram.csv"));
  EXPECT_TRUE(fs::exists(out / "figures" / "fleet_margin_unbalance.csv"));
  // the surface the rows were decided from: its figure in the report, for the command's
  // scenario and for light_wheel.toml's rows
  for (const std::string dir : {"surface", "surface_2"}) {
    EXPECT_NE(html.find("<img src=\"" + dir + "/figures/gpe_tolerance.svg\""), std::string::npos) << dir;
    EXPECT_TRUE(fs::exists(out / dir / "figures" / "gpe_tolerance.svg")) << dir;
  }
}

// The surface written beside fleet.csv is the one its rows were decided from: the files of
// `wheelset tolerance` on the same grid and settings, byte for byte, and a row of unknown
// phase decided from the surface at a grid speed has that speed's e_tol (interpolation at a
// node is the node's value exactly).
TEST(FleetCli, SurfaceFilesAreTheToleranceOfTheGrid) {
  const fs::path out = scratch("surface"), tol = scratch("surface_tolerance");
  ASSERT_EQ(fleet("fleet.csv", out, 2).code, 0);
  ASSERT_EQ(run("tolerance " + data + "paper.toml --out " + tol.string() +
                " --speeds 110:190:5 --beta-points 5 --refine 1 --gpe-resolution \"0.02 mm\" --settle \"0.3 s\" "
                "--window \"0.3 s\" -q -j 2").code, 0);
  for (const char* f : {"tolerance.csv", "tolerance_phases.csv"}) {
    EXPECT_FALSE(read(tol / f).empty()) << f;
    EXPECT_EQ(read(out / "surface" / f), read(tol / f)) << f;
  }
  const wheelset::io::CsvTable nodes = wheelset::io::read_csv((out / "surface" / "tolerance.csv").string());
  const std::vector<std::size_t> k = nodes.column_indices({"speed", "e_tol"});
  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  std::size_t checked = 0;
  for (const char* id : {"\"WS \"\"1002\"\"\"", "WS1007", "WS1008"}) {  // 170, 115, 190 m/s, phase unknown
    const auto& r = row_of(f, id);
    if (r.decided_by != "surface") continue;
    const double speed = std::stod(r.input[5]);
    for (std::size_t i = 0; i < nodes.rows(); ++i)
      if (nodes.number(i, k[0]) == speed) {
        EXPECT_EQ(r.e_tol_mm, nodes.number(i, k[1]) * 1e3) << id;
        ++checked;
      }
  }
  EXPECT_GE(checked, 1u);
}

// A row's own scenario turns its unbalance into e with its own m_w (docs/model.md §5.1):
// WS1006 runs on light_wheel.toml (m_w = 400 kg), so e = 220 g m / 400 kg = 0.55 mm, and
// every other row on paper.toml's 511 kg; e = e_tol - margin in fleet.csv, and the margin in
// g m is m_w times the margin in mm.
TEST(FleetCli, RowScenarioGivesItsOwnWheelMass) {
  const fs::path out = scratch("row_scenario");
  ASSERT_EQ(fleet("fleet.csv", out, 2).code, 0);
  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  bool seen = false;
  for (const auto& r : f.rows) {
    const double m_w = r.input[0] == "WS1006" ? 400.0 : 511.0;
    EXPECT_NEAR(r.margin_g_m, r.margin_mm * m_w, 1e-9 * std::abs(r.margin_g_m) + 1e-9) << r.input[0];
    if (r.input[0] != "WS1006") continue;
    seen = true;
    EXPECT_NEAR(r.e_tol_mm - r.margin_mm, 220.0 / 400.0, 1e-12);
  }
  EXPECT_TRUE(seen);
}

namespace {

// The life runs of tests/fleet/life.csv (docs/model.md §30.5) on the egg case's short limit.
Result fleet_life(const fs::path& out, int threads, const std::string& extra = "") {
  return run("fleet " + data + "life.toml " + data + "life.csv --out " + out.string() +
             " --speeds 20:30:3 --beta-points 5 --refine 1 --gpe-resolution \"0.02 mm\" --settle \"0.3 s\" "
             "--window \"0.3 s\" --life -q -j " + std::to_string(threads) + " " + extra);
}


}  // namespace

// --life: a row's distance to its first reprofiling limit is the wear run of `wheelset life`
// --exact (e_L = e_R, its phase; the fleet runs the scenario's [wear] loop) and of `wheelset wear`
// (e_L != e_R, at the row's own speed) on the
// same scenario: the same number. A row of unknown phase takes the shortest of the five
// phases of --life-beta-points, and the row that repeats another gets its run.
TEST(FleetCli, LifeIsTheWearRunOfTheRow) {
  const fs::path out = scratch("life"), map = scratch("life_map"), wear = scratch("life_wear");
  const Result r = fleet_life(out, 2);
  ASSERT_EQ(r.code, 0) << r.output;
  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  ASSERT_EQ(run("life " + data + "life.toml --gpe \"0.3 mm:0.3 mm:1\" --beta \"0 deg:180 deg:5\" -q -j 2 --no-progress --exact --out " +
                map.string()).code, 0);
  const wheelset::io::CsvTable life = wheelset::io::read_csv((map / "life.csv").string());
  const std::vector<std::size_t> k = life.column_indices({"distance_km", "beta", "end"});
  ASSERT_EQ(life.rows(), 5u);
  double shortest = std::numeric_limits<double>::infinity(), shortest_beta = 0.0;
  for (std::size_t i = 0; i < life.rows(); ++i) {
    const double km = life.number(i, k[0]), beta_deg = life.number(i, k[1]) * 180.0 / std::numbers::pi;
    EXPECT_EQ(life.cell(i, k[2]), "reprofiling_limit_oor");
    if (km < shortest) shortest = km, shortest_beta = beta_deg;
    if (std::abs(beta_deg - 90.0) < 1e-9) {
      EXPECT_EQ(row_of(f, "A").km_to_reprofiling, km);
      EXPECT_EQ(row_of(f, "A").reprofiling_limit, "reprofiling_limit_oor");
    }
  }
  EXPECT_EQ(row_of(f, "C").km_to_reprofiling, shortest);
  EXPECT_NEAR(row_of(f, "C").life_beta_deg, shortest_beta, 1e-9);
  EXPECT_EQ(row_of(f, "D").km_to_reprofiling, row_of(f, "A").km_to_reprofiling);
  // B: e_L = 0.2 mm, e_R = 0.4 mm, 45 deg, 30 m/s through `wheelset wear`
  fs::create_directories(wear);
  {
    std::ofstream s(wear / "b.toml");
    std::string text = read(data + "life.toml");
    text.replace(text.find("speed = \"25 m/s\""), 16, "speed = \"30 m/s\"");
    s << text << "\n[parameters]\ne_L = \"0.2 mm\"\ne_R = \"0.4 mm\"\nbeta = \"45 deg\"\n";
  }
  ASSERT_EQ(run("wear " + (wear / "b.toml").string() + " -q --out " + (wear / "run").string()).code, 0);
  const std::string summary = read(wear / "run" / "summary.json");
  const auto number_after = [&](const std::string& key) {
    const std::size_t at = summary.find("\"" + key + "\":");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(summary.substr(summary.find(':', at) + 1));
  };
  EXPECT_NE(summary.find("\"end\": \"reprofiling_limit_oor\""), std::string::npos) << summary;
  EXPECT_DOUBLE_EQ(row_of(f, "B").km_to_reprofiling, number_after("limit_distance_km"));
  EXPECT_EQ(row_of(f, "B").reprofiling_limit, "reprofiling_limit_oor");
  EXPECT_EQ(row_of(f, "B").life_beta_deg, 45.0);
  // one thread gives the same file
  const fs::path one = scratch("life_j1");
  ASSERT_EQ(fleet_life(one, 1, "--report").code, 0);
  EXPECT_EQ(read(one / "fleet.csv"), read(out / "fleet.csv"));
  // the report lists the rows by their distance, shortest first: B (8,445 km) before A
  const std::string html = read(one / "fleet.html");
  const std::size_t table = html.find("Shortest distances to reprofiling");
  ASSERT_NE(table, std::string::npos) << html;
  const std::size_t b = html.find("<td>B</td>", table), a = html.find("<td>A</td>", table);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(a, std::string::npos);
  EXPECT_LT(row_of(f, "B").km_to_reprofiling, row_of(f, "A").km_to_reprofiling);
  EXPECT_LT(b, a);
}

// On an irregular track (docs/model.md §28) without [track] length, the fleet's points run on
// the realisation `wheelset tolerance` fits to the same grid (top speed x (settle + window),
// §28.3): the surface's files are that command's byte for byte (an unfitted track, the
// scenario's [run] distance, gives other limits), and an exact run at a grid speed with the
// phase unknown, which is §16.1's search at that one speed, finds the node's e_tol, so the
// exact runs share the realisation too.
TEST(FleetCli, IrregularTrackRunsOnTheToleranceRealisation) {
  const fs::path out = scratch("irregular"), tol = scratch("irregular_tolerance");
  const std::string search = " --speeds 110:190:5 --beta-points 5 --refine 1 --gpe-resolution \"0.02 mm\" "
                             "--settle \"0.3 s\" --window \"0.3 s\" -q -j 2";
  const Result r = run("fleet " + data + "irregular.toml " + data + "fleet.csv --exact --out " + out.string() + search);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run("tolerance " + data + "irregular.toml --out " + tol.string() + search).code, 0);
  for (const char* f : {"tolerance.csv", "tolerance_phases.csv"}) EXPECT_EQ(read(out / "surface" / f), read(tol / f)) << f;
  const wheelset::io::CsvTable nodes = wheelset::io::read_csv((tol / "tolerance.csv").string());
  const std::vector<std::size_t> k = nodes.column_indices({"speed", "any_admissible", "e_tol", "limited_by"});
  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  for (const auto& [id, speed] : {std::pair{"\"WS \"\"1002\"\"\"", 170.0}, std::pair{"WS1008", 190.0}}) {
    const auto& row = row_of(f, id);
    EXPECT_EQ(row.decided_by, "exact") << id;
    bool found = false;
    for (std::size_t i = 0; i < nodes.rows(); ++i) {
      if (nodes.number(i, k[0]) != speed) continue;
      found = true;
      EXPECT_EQ(row.e_tol_mm, nodes.flag(i, k[1]) ? nodes.number(i, k[2]) * 1e3 : 0.0) << id;
      EXPECT_EQ(row.binding_criterion, nodes.cell(i, k[3])) << id;
    }
    EXPECT_TRUE(found) << id;
  }
}

namespace {

// The coarse search of fleet() on a grid of low speeds, where the paper's wheelset on the
// S1002 / UIC60 profiles has a GPE tolerance above zero at most speeds.
const std::string profile_search =
    " --speeds 20:60:5 --beta-points 5 --refine 1 --gpe-resolution \"0.02 mm\" --settle \"0.3 s\" --window \"0.3 s\" "
    "-q -j 2";

}  // namespace

// Per-row wheel profiles (docs/model.md §30.1): a row's scenario takes [geometry] wheel_L /
// wheel_R from the row and [model] geometry = "profiles". Two profile classes (the Manchester
// benchmark's S1002 on both wheels, by two paths to copies of the same bytes; and on the left
// wheel only, the right the scenario's built-in S1002) give each row the verdict of `wheelset
// tolerance` on a scenario written here by hand with those profiles: its surface files byte
// for byte, and each row of unknown phase at a grid speed that node's e_tol and verdict. A
// missing and a malformed profile file reject their row naming the column; the other rows are
// as in a run without them.
TEST(FleetCli, RowProfilesGiveTheToleranceOfTheirScenario) {
  const fs::path dir = scratch("profiles"), out = dir / "out", clean = dir / "clean";
  fs::create_directories(dir / "shop");
  const std::string prw = std::string(WHEELSET_SOURCE_DIR) + "/tests/data/manchester/MBench_S1002_v3.prw";
  fs::copy_file(prw, dir / "a.prw");
  fs::copy_file(prw, dir / "shop" / "copy.prw");
  const std::string header = "id,e_L [mm],e_R [mm],max_speed [m/s],wheel_L,wheel_R\n";
  const std::string good_rows =
      "both-1,0.2,0.2,40,a.prw,a.prw\n"
      "both-2,0.4,0.1,60,shop/copy.prw,shop/copy.prw\n"
      "left-1,0.3,0.3,60,a.prw,\n"
      "left-2,0.1,0.1,30,./a.prw,\n"
      "cone,0.3,0.3,40,,\n";
  const std::string bad_rows =
      "missing,0.3,0.3,40,no_such.prw,\n"
      "malformed,0.3,0.3,40,a.prw," + std::string(WHEELSET_SOURCE_DIR) +
      "/tests/bad_inputs/data/geometry_wheel_nonmonotonic.csv\n";
  { std::ofstream(dir / "fleet.csv") << header << good_rows << bad_rows; }
  { std::ofstream(dir / "clean.csv") << header << good_rows; }
  const Result r = run("fleet " + data + "paper.toml " + (dir / "fleet.csv").string() + " --out " + out.string() +
                       profile_search);
  ASSERT_EQ(r.code, 3) << r.output;
  ASSERT_EQ(run("fleet " + data + "paper.toml " + (dir / "clean.csv").string() + " --out " + clean.string() +
                profile_search).code, 0);

  // the two classes by hand: the paper's scenario with the profiles
  const std::string paper = read(data + "paper.toml");
  const std::string both = paper + "\n[model]\ngeometry = \"profiles\"\n[geometry]\nwheel_L = \"" + prw +
                           "\"\nwheel_R = \"" + prw + "\"\n";
  const std::string left = paper + "\n[model]\ngeometry = \"profiles\"\n[geometry]\nwheel_L = \"" + prw + "\"\n";
  { std::ofstream(dir / "both.toml") << both; }
  { std::ofstream(dir / "left.toml") << left; }
  // the groups in the order of their first row: the command's scenario (the cone row's),
  // then both-1's class, then left-1's; both-2's copy shares both-1's surface
  const std::pair<std::string, std::string> classes[] = {{"both", "surface_2"}, {"left", "surface_3"}};
  EXPECT_FALSE(fs::exists(out / "surface_4"));
  std::map<std::string, wheelset::io::CsvTable> nodes_of;
  for (const auto& [name, surface] : classes) {
    const fs::path tol = dir / ("tolerance_" + name);
    ASSERT_EQ(run("tolerance " + (dir / (name + ".toml")).string() + " --out " + tol.string() + profile_search).code, 0);
    for (const char* f : {"tolerance.csv", "tolerance_phases.csv"}) {
      EXPECT_FALSE(read(tol / f).empty()) << name << " " << f;
      EXPECT_EQ(read(out / surface / f), read(tol / f)) << name << " " << f;
    }
    nodes_of.emplace(name, wheelset::io::read_csv((tol / "tolerance.csv").string()));
  }
  EXPECT_NE(read(dir / "tolerance_both" / "tolerance.csv"), read(dir / "tolerance_left" / "tolerance.csv"));

  const wheelset::results::FleetCsv f = wheelset::results::read_fleet_csv((out / "fleet.csv").string());
  for (const auto& [id, name] : {std::pair{"both-1", "both"}, std::pair{"both-2", "both"}, std::pair{"left-1", "left"},
                                  std::pair{"left-2", "left"}}) {
    const auto& row = row_of(f, id);
    ASSERT_EQ(row.status, "ok") << id << ": " << row.reason;
    const wheelset::io::CsvTable& nodes = nodes_of.at(name);
    const std::vector<std::size_t> k = nodes.column_indices({"speed", "e_tol"});
    const double speed = std::stod(row.input[3]), e = std::max(std::stod(row.input[1]), std::stod(row.input[2]));
    bool found = false;
    for (std::size_t i = 0; i < nodes.rows(); ++i) {
      if (nodes.number(i, k[0]) != speed) continue;
      found = true;
      EXPECT_EQ(row.e_tol_mm, nodes.number(i, k[1]) * 1e3) << id;
      EXPECT_EQ(row.admissible, e <= nodes.number(i, k[1]) * 1e3) << id;
    }
    EXPECT_TRUE(found) << id;
  }
  EXPECT_EQ(row_of(f, "missing").reason.rfind("column 'wheel_L': no file", 0), 0u) << row_of(f, "missing").reason;
  EXPECT_EQ(row_of(f, "malformed").reason.rfind("column 'wheel_R': ", 0), 0u) << row_of(f, "malformed").reason;
  EXPECT_NE(row_of(f, "malformed").reason.find("geometry_wheel_nonmonotonic.csv"), std::string::npos);

  // the good rows as in the run without the bad ones
  const auto rows = wheelset::input::split_csv_records(read(out / "fleet.csv"), "with");
  const auto expected = wheelset::input::split_csv_records(read(clean / "fleet.csv"), "without");
  ASSERT_EQ(rows.size(), expected.size() + 2);
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(rows[k].raw, expected[k].raw) << "row " << k;
}
