#pragma once
// A result file's rows in memory, as typed columns instead of text: what one of this layer's
// CSV writers puts in its file, for a front end that hands results on without writing a file
// (the Python module, docs/python.md). A file kind fills its rows once, by a fill function
// generic over the row (CsvRow or TableRow, the same four calls), and gets its file
// (write_csv, CsvWriter) and its table (make_table, TableWriter) from that one function, so
// the two cannot differ in columns or values. A table holds what reading the file back would
// give: every number is its double (the file's text is the shortest round trip, csv.hpp),
// integers and 0/1 flags as doubles, a NaN as the quiet NaN that "nan" reads back as.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wheelset::results {

// One column: numbers (number, integer and flag cells) or words (text cells). The first row
// decides which; a column of no rows holds numbers.
struct TableColumn {
  std::string name;
  bool words = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

struct Table {
  std::vector<std::string> comments;  // the file's comment lines, without "# "
  std::vector<TableColumn> columns;
  std::size_t rows = 0;
};

// One row being filled, field by field, with CsvRow's calls.
class TableRow {
 public:
  TableRow& number(double v);
  TableRow& integer(long long v);
  TableRow& flag(bool v);
  TableRow& text(std::string_view word);
  std::size_t fields() const noexcept { return cells_.size(); }
  void clear() noexcept { cells_.clear(); }

 private:
  friend class TableWriter;
  struct Cell {
    bool word = false;
    double number = 0.0;
    std::string text;
  };
  std::vector<Cell> cells_;
};

// Collects rows into a Table; the counterpart of CsvWriter.
class TableWriter {
 public:
  using Row = TableRow;
  explicit TableWriter(const std::vector<std::string>& columns, const std::vector<std::string>& comments = {});
  // Appends a row; throws std::invalid_argument if it has not one field per column, or puts
  // a word into a column of numbers or a number into a column of words.
  void write(const TableRow& row);
  Table take() && { return std::move(table_); }

 private:
  Table table_;
};

// The table of a file written by write_csv(path, columns, items, fill) (csv.hpp).
template <class Items, class Fill>
Table make_table(const std::vector<std::string>& columns, const Items& items, Fill fill) {
  TableWriter w(columns);
  TableRow r;
  for (const auto& item : items) {
    r.clear();
    fill(r, item);
    w.write(r);
  }
  return std::move(w).take();
}

// The table of a file written by write_csv_rows(path, columns, n, fill).
template <class Fill>
Table make_table_rows(const std::vector<std::string>& columns, std::size_t n, Fill fill) {
  TableWriter w(columns);
  TableRow r;
  for (std::size_t i = 0; i < n; ++i) {
    r.clear();
    fill(r, i);
    w.write(r);
  }
  return std::move(w).take();
}

}  // namespace wheelset::results
