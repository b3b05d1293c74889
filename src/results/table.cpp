#include "wheelset/results/table.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wheelset::results {

TableRow& TableRow::number(double v) {
  // the file writes every NaN as "nan", which reads back as the quiet NaN
  cells_.push_back({false, std::isnan(v) ? std::numeric_limits<double>::quiet_NaN() : v, {}});
  return *this;
}

TableRow& TableRow::integer(long long v) {
  // as the file's digits read back: the double nearest to v
  cells_.push_back({false, static_cast<double>(v), {}});
  return *this;
}

TableRow& TableRow::flag(bool v) {
  cells_.push_back({false, v ? 1.0 : 0.0, {}});
  return *this;
}

TableRow& TableRow::text(std::string_view word) {
  cells_.push_back({true, 0.0, std::string(word)});
  return *this;
}

TableWriter::TableWriter(const std::vector<std::string>& columns, const std::vector<std::string>& comments) {
  table_.comments = comments;
  table_.columns.resize(columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k) table_.columns[k].name = columns[k];
}

void TableWriter::write(const TableRow& row) {
  if (row.cells_.size() != table_.columns.size())
    throw std::invalid_argument("a table row has " + std::to_string(row.cells_.size()) + " values for " +
                                std::to_string(table_.columns.size()) + " columns");
  for (std::size_t k = 0; k < row.cells_.size(); ++k) {
    TableColumn& c = table_.columns[k];
    const TableRow::Cell& cell = row.cells_[k];
    if (table_.rows == 0) c.words = cell.word;
    if (cell.word != c.words)
      throw std::invalid_argument("column '" + c.name + "' mixes words and numbers");
    if (cell.word) c.texts.push_back(cell.text);
    else c.numbers.push_back(cell.number);
  }
  ++table_.rows;
}

}  // namespace wheelset::results
