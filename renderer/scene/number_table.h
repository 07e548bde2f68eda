#pragma once
// NumberTable: a list of lists of numbers as a scene file writes it ([[x, y, …], …]: a mesh's
// vertices, edges and faces), stored flat: per number its value and its line and column, 16
// bytes, and per row where it starts. The rows may differ in length (a mesh's faces).
//
// Why not a Located<double> per number: a SourceLocation holds the file name and the JSON pointer
// as strings, about 170 bytes a number with their heap blocks, so a mesh of 200 000 vertices in
// 5-D took 395 MB to read from 13 MB of JSON. Here the places of a row and of a number are made
// again when a message needs them: the table's file, the text position, and its JSON pointer
// with "/row" or "/row/k" appended. A table holds fewer than 2³² numbers: the JSON tree it is
// read from is limited far below that (core/json_reader.h, kMaxJsonTreeBytes).

#include <ndrender/core/error.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ndr {

struct TextPlace {
  std::int32_t line = 0, column = 0;
};

struct NumberTable {
  SourceLocation where;                // the list's
  std::vector<double> values;          // row after row
  std::vector<TextPlace> places;       // each value's
  std::vector<std::uint32_t> row_end;  // row r is values[row_begin(r) … row_end[r])
  std::vector<TextPlace> row_places;   // each row's

  std::size_t rows() const { return row_end.size(); }
  std::size_t row_begin(std::size_t r) const { return r == 0 ? 0 : row_end[r - 1]; }
  std::size_t row_size(std::size_t r) const { return row_end[r] - row_begin(r); }
  double at(std::size_t r, std::size_t k) const { return values[row_begin(r) + k]; }

  // Appends a row of `values`, at `row_place`, each value at its place in `places`.
  void add_row(TextPlace row_place);
  void add_value(double value, TextPlace place);

  SourceLocation row_where(std::size_t r) const;
  SourceLocation element_where(std::size_t r, std::size_t k) const;
  // The bytes the table holds (its vectors' contents).
  double memory_bytes() const;
};

}  // namespace ndr
