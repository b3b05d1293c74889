// CsvWriter's rows of numbers: the same text as CsvRow (which formats every field on its
// own) across buffer refills, with rows of other kinds in between, and with values that
// repeat in their column (copied from the text above them) or change only in their bits
// (0 and -0, NaN payloads).
#include <gtest/gtest.h>

#include "results_test_support.hpp"

#include <bit>
#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "wheelset/results/csv.hpp"

using namespace wheelset;
using namespace wheelset::io;
using namespace wheelset::results_test;

namespace {

std::vector<std::string> numbered_columns(std::size_t n) {
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < n; ++i) columns.push_back(std::string(1, 'c').append(std::to_string(i)));  // not "c" + ...: a false -Wrestrict of g++ 12
  return columns;
}

// The data lines of a file (after its header, which must be that of columns).
std::vector<std::string> data_lines(const std::string& path, const std::vector<std::string>& columns) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, csv_header(columns));
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace

TEST(Csv, NumberRowsAreCsvRowTextAcrossBufferRefills) {
  // rows of numbers go straight into the writer's buffer; they must read as CsvRow's text,
  // stay in order with rows of other kinds, and survive the buffer being handed over
  // (2e5 rows of the longest numbers are several buffers of 1 MiB)
  const std::string p = file("numbers.csv");
  std::vector<double> values(std::begin(edge), std::end(edge));
  for (double v : {0.0, -0.0, 66670.0, 0.001, -2.2250738585072014e-308}) values.push_back(v);
  const std::vector<std::string> columns = numbered_columns(values.size());
  CsvRow expected;
  for (double v : values) expected.number(v);
  const long rows = 200000;
  {
    CsvWriter w(p, columns);
    for (long i = 0; i < rows; ++i) {
      if (i % 1000 == 0) w.write(expected);
      else w.write_numbers(values);
    }
    EXPECT_THROW(w.write_numbers(std::span<const double>(values).first(1)), std::invalid_argument);
    w.commit();
  }
  const std::vector<std::string> lines = data_lines(p, columns);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(rows));
  for (std::size_t i = 0; i < lines.size(); ++i) ASSERT_EQ(lines[i], expected.line()) << "row " << i;
}

TEST(Csv, RepeatedAndChangedNumbersAreCsvRowText) {
  // column c holds its value for c % 5 + 1 rows, then takes the next of a sequence that
  // has values equal but for their bits next to each other (0 / -0, two NaN payloads)
  const double other_nan = std::bit_cast<double>(std::bit_cast<std::uint64_t>(nan_) | 1u);
  std::vector<double> sequence(std::begin(edge), std::end(edge));
  for (double v : {0.0, -0.0, 0.0, nan_, other_nan, -nan_, 66670.0, 66670.0, 0.001, 19.999})
    sequence.push_back(v);
  const std::vector<std::string> columns = numbered_columns(24);
  const std::string p = file("repeats.csv");
  std::vector<std::string> expected;
  {
    CsvWriter w(p, columns);
    std::vector<double> row(columns.size());
    for (std::size_t i = 0; i < 5000; ++i) {
      CsvRow r;
      for (std::size_t c = 0; c < row.size(); ++c) {
        row[c] = sequence[(i / (c % 5 + 1) + c) % sequence.size()];
        r.number(row[c]);
      }
      w.write_numbers(row);
      expected.push_back(r.line());
    }
    w.commit();
  }
  const std::vector<std::string> lines = data_lines(p, columns);
  ASSERT_EQ(lines.size(), expected.size());
  for (std::size_t i = 0; i < lines.size(); ++i) ASSERT_EQ(lines[i], expected[i]) << "row " << i;
}
