#pragma once
// A CSV cell of a result file that holds one of the names of an enum (model/enum_names.hpp),
// for the readers of result files: the CSV table itself (io/csv.hpp) knows no enum.

#include <cstddef>
#include <optional>
#include <string>

#include "wheelset/io/csv.hpp"
#include "wheelset/model/enum_names.hpp"

namespace wheelset::results {

// The value named in cell (row, column); throws as the typed cells of io::CsvTable do,
// listing the names of E.
template <NamedEnum E>
E named_cell(const io::CsvTable& c, std::size_t row, std::size_t column) {
  if (const std::optional<E> e = parse<E>(c.cell(row, column))) return *e;
  c.bad_cell(row, column, ("one of '" + name_list<E>() + "'").c_str());
}

}  // namespace wheelset::results
