#include <ndrender/core/nearest_name.h>
#include <ndrender/geometry/mesh_file_limits.h>
#include <ndrender/geometry/point_columns_reader.h>
#include <ndrender/geometry/token_lines.h>

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace ndr {

namespace {

std::string column_label(const std::string& name) { return "\"" + printable(name) + "\""; }

std::string list_of(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 20; ++i) {
    s += (i ? ", " : "") + printable(names[i], 40);
  }
  if (names.size() > 20) s += ", …";
  return s;
}

std::size_t column_index(const std::vector<std::string>& names, const ColumnName& wanted,
                         const std::string& file) {
  const auto it = std::find(names.begin(), names.end(), wanted.name);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  const auto near = nearest_name(wanted.name, names);
  throw InputError(wanted.where, "column " + column_label(wanted.name) + " is not in '" +
                                     printable(file) + "'" +
                                     (near ? " (did you mean " + column_label(*near) + "?)" : "") +
                                     "; expected one of its columns: " + list_of(names));
}

[[noreturn]] void fail_at(const std::string& file, const TokenLine& row, std::size_t token,
                          const std::string& message) {
  throw InputError(SourceLocation{file, row.line, row.column_of(token), {}}, message);
}

double number_in(const std::string& file, const TokenLine& row, std::size_t rank,
                 std::size_t column, const std::string& name, const std::string& role) {
  const auto x = parse_finite_double(row.tokens[column].text);
  if (!x) {
    fail_at(file, row, column,
            "column " + column_label(name) + " is '" + printable(row.tokens[column].text) +
                "' in row " + std::to_string(rank) + "; expected a finite number (" + role + ")");
  }
  return *x;
}

// Each column's name is its own: a name given twice would make "columns", "color_by" and
// "size_by" ambiguous, so it is an error at the second one, naming the first.
void check_unique_names(const std::string& file, const TokenLine& header,
                        const std::vector<std::string>& names) {
  std::unordered_map<std::string_view, std::size_t> first;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto [it, fresh] = first.emplace(names[k], k);
    if (!fresh) {
      fail_at(file, header, k,
              "column " + column_label(names[k]) + " is named twice in the header (fields " +
                  std::to_string(it->second + 1) + " and " + std::to_string(k + 1) +
                  "); expected a name of its own for each column");
    }
  }
}

}  // namespace

PointColumns parse_point_columns(const std::string& text, const std::string& file,
                                 const PointColumnsRequest& request) {
  TokenLineReader lines(text, kPointFileSeparators);
  const TokenLine* row = lines.next();
  if (!row || !is_header_row(*row)) {
    throw InputError(SourceLocation{file, row ? row->line : 1, 1, {}},
                     "the point file has no header row; expected a first line that names the "
                     "columns (e.g. 'x0,x1,x2,x3,class'), for \"columns\", \"color_by\" and "
                     "\"size_by\"");
  }
  PointColumns out;
  for (const Token& t : row->tokens) out.names.emplace_back(t.text);
  const TokenLine header = *row;
  check_unique_names(file, header, out.names);
  row = lines.next();
  if (!row) {
    throw InputError(SourceLocation{file, header.line, 1, {}},
                     "the point file has a header but no points; expected one point a line "
                     "after it");
  }
  const std::size_t width = out.names.size();
  if (row->tokens.size() != width) {
    fail_at(file, *row, std::min(row->tokens.size(), width),
            "this row has " + std::to_string(row->tokens.size()) + " fields; expected " +
                std::to_string(width) + ", one for each column of the header (line " +
                std::to_string(header.line) + ")");
  }

  // Which columns hold the coordinates.
  std::vector<std::size_t> coords;
  if (!request.coordinates.empty()) {
    if (static_cast<int>(request.coordinates.size()) != request.dim) {
      throw InputError(request.coordinates.front().where,
                       "\"columns\" names " + std::to_string(request.coordinates.size()) +
                           " columns but the scene's dim is " + std::to_string(request.dim) +
                           "; expected " + std::to_string(request.dim) + " column names");
    }
    for (const ColumnName& c : request.coordinates) {
      coords.push_back(column_index(out.names, c, file));
    }
  } else {
    for (std::size_t k = 0; k < width && static_cast<int>(coords.size()) < request.dim; ++k) {
      if (parse_finite_double(row->tokens[k].text)) coords.push_back(k);
    }
    if (static_cast<int>(coords.size()) < request.dim) {
      throw InputError(SourceLocation{file, row->line, 1, {}},
                       "the first point has " + std::to_string(coords.size()) +
                           " numeric columns but the scene's dim is " +
                           std::to_string(request.dim) + "; expected at least " +
                           std::to_string(request.dim) + " (or name them with \"columns\")");
    }
  }
  for (std::size_t k = 0; k < coords.size(); ++k) {
    out.coordinate_names += (k ? ", " : "") + printable(out.names[coords[k]], 40);
  }
  const std::optional<std::size_t> color =
      request.color_by ? std::optional(column_index(out.names, *request.color_by, file))
                       : std::nullopt;
  const std::optional<std::size_t> size =
      request.size_by ? std::optional(column_index(out.names, *request.size_by, file))
                      : std::nullopt;
  // Numbers or categories: as asked, or by the first row's value.
  const bool categories =
      color && (request.color_categories || !parse_finite_double(row->tokens[*color].text));

  const std::size_t count =
      1 + count_token_lines(std::string_view(text).substr(text.size() - lines.bytes_left()),
                            kPointFileSeparators);
  check_declared_vertices(count, request.dim, "points", SourceLocation{file, row->line, 1, {}});
  out.points.resize(request.dim, static_cast<Eigen::Index>(count));
  if (color && !categories) out.color_values.reserve(count);
  if (categories) out.color_category.reserve(count);
  if (size) out.size_values.reserve(count);
  // Keyed by the categories' text in `text`, which outlives the map.
  std::unordered_map<std::string_view, std::uint32_t> category_of;

  for (std::size_t p = 0; p < count; ++p) {
    if (p > 0) row = lines.next();
    const std::size_t rank = p + 1;  // rows are counted from 1, after the header
    if (row->tokens.size() != width) {
      fail_at(file, *row, std::min(row->tokens.size(), width),
              "row " + std::to_string(rank) + " has " + std::to_string(row->tokens.size()) +
                  " fields; expected " + std::to_string(width) +
                  ", one for each column of the header (line " + std::to_string(header.line) + ")");
    }
    for (std::size_t k = 0; k < coords.size(); ++k) {
      out.points(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(p)) =
          number_in(file, *row, rank, coords[k], out.names[coords[k]], "a coordinate");
    }
    if (color && !categories) {
      out.color_values.push_back(
          number_in(file, *row, rank, *color, out.names[*color], "color_by, for a colour map"));
    } else if (categories) {
      const std::string_view value = row->tokens[*color].text;
      auto [it, added] =
          category_of.try_emplace(value, static_cast<std::uint32_t>(out.categories.size()));
      if (added) {
        if (out.categories.size() == PointColumns::kMaxCategories) {
          fail_at(file, *row, *color,
                  "column " + column_label(out.names[*color]) + " has more than " +
                      std::to_string(PointColumns::kMaxCategories) + " different values (row " +
                      std::to_string(rank) +
                      " adds another); expected categories, or numbers for a colour map");
        }
        out.categories.emplace_back(value);
      }
      out.color_category.push_back(it->second);
    }
    if (size) {
      out.size_values.push_back(number_in(file, *row, rank, *size, out.names[*size], "size_by"));
    }
  }
  return out;
}

bool point_file_has_header(const std::string& text) {
  TokenLineReader lines(text, kPointFileSeparators);
  const TokenLine* row = lines.next();
  return row && is_header_row(*row);
}

}  // namespace ndr
