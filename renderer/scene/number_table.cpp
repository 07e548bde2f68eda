#include <ndrender/scene/number_table.h>

#include <string>

namespace ndr {

void NumberTable::add_row(TextPlace row_place) {
  row_places.push_back(row_place);
  row_end.push_back(static_cast<std::uint32_t>(values.size()));
}

void NumberTable::add_value(double value, TextPlace place) {
  values.push_back(value);
  places.push_back(place);
  ++row_end.back();
}

SourceLocation NumberTable::row_where(std::size_t r) const {
  const TextPlace p = row_places[r];
  return {where.file, p.line, p.column, where.json_path + "/" + std::to_string(r)};
}

SourceLocation NumberTable::element_where(std::size_t r, std::size_t k) const {
  const TextPlace p = places[row_begin(r) + k];
  return {where.file, p.line, p.column,
          where.json_path + "/" + std::to_string(r) + "/" + std::to_string(k)};
}

double NumberTable::memory_bytes() const {
  return static_cast<double>(
      values.capacity() * sizeof(double) + places.capacity() * sizeof(TextPlace) +
      row_end.capacity() * sizeof(std::uint32_t) + row_places.capacity() * sizeof(TextPlace));
}

}  // namespace ndr
