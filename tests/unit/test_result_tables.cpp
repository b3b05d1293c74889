// A file kind's table (results/table.hpp) holds what its file reads back: the same column
// names, every number the same double to the bit (any NaN equal), the same words, for the
// edge values of results_test_support.hpp. These are the tables the Python module hands to
// NumPy instead of reading the file (docs/python.md); python/tests/test_in_memory.py checks
// the kinds its commands produce against files from real runs, this the remaining ones with
// values no run gives (NaN, infinities, denormals, -0).
#include <gtest/gtest.h>

#include "results_test_support.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/reprofiling_csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset {
namespace {

using namespace results_test;

void expect_table_is_file(const results::Table& table, const std::string& path) {
  const io::CsvTable csv = io::read_csv(path);
  ASSERT_EQ(csv.columns().size(), table.columns.size());
  ASSERT_EQ(csv.rows(), table.rows);
  for (std::size_t k = 0; k < table.columns.size(); ++k) {
    const results::TableColumn& c = table.columns[k];
    EXPECT_EQ(c.name, csv.columns()[k]);
    if (c.words) {
      EXPECT_EQ(c.texts, csv.texts(c.name)) << c.name;
      continue;
    }
    const std::vector<double> file = csv.numbers(c.name);
    ASSERT_EQ(c.numbers.size(), file.size()) << c.name;
    for (std::size_t i = 0; i < file.size(); ++i) EXPECT_TRUE(same(c.numbers[i], file[i])) << c.name << " row " << i;
  }
}

TEST(ResultTables, ReprofilingRowsAreTheFiles) {
  std::vector<wear::Reprofiling> rows(5);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    wear::Reprofiling& e = rows[i];
    e.step = static_cast<long>(10 * i + 3);
    e.trigger = i % 2 ? wear::WearEnd::LimitHarmonic : wear::WearEnd::LimitOor;
    e.distance = value(i), e.interval = value(i + 1), e.worn_mass[0] = value(i + 2), e.worn_mass[1] = value(i + 3);
    e.machined_mass[0] = value(i + 4), e.machined_mass[1] = value(i + 5), e.radius_after = value(i + 6);
  }
  results::write_reprofiling_csv(file("reprofiling.csv"), rows);
  const results::Table t = results::reprofiling_table(rows);
  expect_table_is_file(t, file("reprofiling.csv"));
  EXPECT_EQ(t.columns[0].numbers, (std::vector<double>{1, 2, 3, 4, 5}));  // the turnings counted from 1
}

TEST(ResultTables, GrowthRowsAreTheFiles) {
  std::vector<results::GrowthRow> rows;
  for (std::size_t i = 0; i < 2 * n_edge; ++i) {
    results::GrowthRow g{static_cast<int>(i % 2), static_cast<int>(i / 2 % 9), {}};
    g.fit.model = i % 3 ? wear::GrowthModel::Exponential : wear::GrowthModel::Linear;
    g.fit.coefficients = {value(i), value(i + 1), value(i + 2)};
    g.fit.rms_residual = value(i + 3), g.fit.growth_rate = value(i + 4), g.fit.exponential_rate = value(i + 5);
    g.fit.doubling_distance_km = value(i + 6), g.fit.runaway_onset_km = value(i + 7);
    g.fit.points = static_cast<int>(i);
    rows.push_back(g);
  }
  results::write_growth_csv(file("growth.csv"), rows);
  expect_table_is_file(results::growth_table(rows), file("growth.csv"));
}

TEST(ResultTables, RefinedMapWithUnloadingIsTheFile) {
  std::vector<sweeps::MapPoint> map(n_edge);
  for (std::size_t i = 0; i < map.size(); ++i) {
    sweeps::MapPoint& q = map[i];
    q.speed = value(i), q.gpe = value(i + 1), q.beta = value(i + 2);
    q.map_class = i % 2 ? sweeps::MapClass::hunting : sweeps::MapClass::stable;
    q.from_rest.max_abs_y = value(i + 3), q.from_rest.max_SumY = value(i + 4);
    q.from_hunting_state.max_YQ = value(i + 5), q.from_hunting_state.wheel_lift = i % 3 == 0;
    q.has_unloading = true, q.max_unloading = value(i + 6), q.flag_unloading = i % 2 == 0;
    q.in_refined_map = true, q.inferred = i % 4 == 0;
  }
  results::write_map_csv(file("map.csv"), map);
  const results::Table t = results::map_table(map);
  expect_table_is_file(t, file("map.csv"));
  EXPECT_EQ(t.columns.back().name, "inferred");
  EXPECT_TRUE(t.columns[3].words);  // class
}

TEST(ResultTables, AnEmptyFileIsATableOfNoRows) {
  results::write_reprofiling_csv(file("none.csv"), {});
  const results::Table t = results::reprofiling_table({});
  expect_table_is_file(t, file("none.csv"));
  EXPECT_EQ(t.rows, 0u);
  for (const results::TableColumn& c : t.columns) EXPECT_FALSE(c.words);  // as the file reads back: numbers
}

TEST(ResultTables, AWriterThatMixesWordsAndNumbersInAColumnIsRefused) {
  results::TableWriter w({"a"});
  results::TableRow r;
  w.write(r.number(1.0));
  r.clear();
  EXPECT_THROW(w.write(r.text("x")), std::invalid_argument);
  r.clear();
  EXPECT_THROW(w.write(r.number(1.0).number(2.0)), std::invalid_argument);
}

}  // namespace
}  // namespace wheelset
