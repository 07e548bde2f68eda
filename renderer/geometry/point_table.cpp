#include <ndrender/core/nearest_name.h>
#include <ndrender/core/number_text.h>
#include <ndrender/geometry/point_table.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace ndr {

namespace {

SourceLocation at(const SourceLocation& where, const std::string& key) {
  SourceLocation out = where;
  out.json_path += key;
  return out;
}

// A number as a category's name: an integer as such, otherwise all 17 digits (no two merge).
std::string category_name(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));
  return number_text(v, 17);
}

std::string label(const std::string& name) { return "\"" + printable(name, 40) + "\""; }

std::string names_of(const PointTable& table) {
  std::string s;
  for (std::size_t i = 0; i < table.columns.size() && i < 20; ++i) {
    s += (i ? ", " : "") + printable(table.columns[i].name, 40);
  }
  if (table.columns.size() > 20) s += ", …";
  return s.empty() ? "none (the shape has no \"data\")" : s;
}

const PointTableColumn& column_named(const PointTable& table, const ColumnName& wanted,
                                     const SourceLocation& where) {
  for (const PointTableColumn& c : table.columns) {
    if (c.name == wanted.name) return c;
  }
  std::vector<std::string> names;
  for (const PointTableColumn& c : table.columns) names.push_back(c.name);
  const auto near = nearest_name(wanted.name, names);
  throw InputError(wanted.where.json_path.empty() ? where : wanted.where,
                   "column " + label(wanted.name) + " is not in the shape's \"data\"" +
                       (near ? " (did you mean " + label(*near) + "?)" : "") +
                       "; expected one of its columns: " + names_of(table));
}

void check_length(const PointTableColumn& c, std::size_t count, const SourceLocation& where) {
  const std::size_t n = c.texts.empty() ? c.numbers.size() : c.texts.size();
  if (n != count) {
    throw InputError(at(where, "/data/" + c.name), "column " + label(c.name) + " has " +
                                                       std::to_string(n) + " values; expected " +
                                                       std::to_string(count) + ", one a point");
  }
}

const std::vector<double>& numbers_of(const PointTableColumn& c, const SourceLocation& where,
                                      const std::string& role) {
  if (!c.texts.empty()) {
    throw InputError(at(where, "/data/" + c.name),
                     "column " + label(c.name) + " holds text ('" + printable(c.texts.front(), 40) +
                         "' in row 1); expected numbers (" + role + ")");
  }
  for (std::size_t i = 0; i < c.numbers.size(); ++i) {
    if (!std::isfinite(c.numbers[i])) {
      throw InputError(at(where, "/data/" + c.name),
                       "column " + label(c.name) + " is " + number_text(c.numbers[i]) + " in row " +
                           std::to_string(i + 1) + "; expected a finite number (" + role + ")");
    }
  }
  return c.numbers;
}

void read_categories(const PointTableColumn& c, const SourceLocation& where, PointColumns& out) {
  const std::size_t count = c.texts.empty() ? c.numbers.size() : c.texts.size();
  std::unordered_map<std::string, std::uint32_t> category_of;
  out.color_category.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::string value = !c.texts.empty() ? c.texts[i] : category_name(c.numbers[i]);
    auto [it, added] =
        category_of.try_emplace(value, static_cast<std::uint32_t>(out.categories.size()));
    if (added) {
      if (out.categories.size() == PointColumns::kMaxCategories) {
        throw InputError(at(where, "/data/" + c.name),
                         "column " + label(c.name) + " has more than " +
                             std::to_string(PointColumns::kMaxCategories) +
                             " different values (row " + std::to_string(i + 1) +
                             " adds another); expected categories, or numbers for a colour map");
      }
      out.categories.push_back(std::move(value));
    }
    out.color_category.push_back(it->second);
  }
}

}  // namespace

PointColumns take_point_columns(PointTable& table, const PointColumnsRequest& request,
                                const SourceLocation& where) {
  if (table.points.rows() != request.dim) {
    throw InputError(at(where, "/points"),
                     "the points have " + std::to_string(table.points.rows()) +
                         " coordinates but the scene's dim is " + std::to_string(request.dim) +
                         "; expected an (N, " + std::to_string(request.dim) + ") array");
  }
  if (!request.coordinates.empty()) {
    throw InputError(request.coordinates.front().where,
                     "\"columns\" chooses the columns of a point file; expected no \"columns\" "
                     "with \"points\" (its array is the coordinates)");
  }
  if (!table.points.allFinite()) {
    throw InputError(at(where, "/points"),
                     "the points hold a value that is not finite; expected finite coordinates");
  }
  PointColumns out;
  const auto count = static_cast<std::size_t>(table.points.cols());
  for (const PointTableColumn& c : table.columns) {
    check_length(c, count, where);
    out.names.push_back(c.name);
  }
  out.points = std::move(table.points);
  for (int k = 0; k < request.dim; ++k)
    out.coordinate_names += (k ? ", x" : "x") + std::to_string(k);
  if (request.color_by) {
    const PointTableColumn& c = column_named(table, *request.color_by, where);
    if (request.color_categories || !c.texts.empty()) {
      read_categories(c, where, out);
    } else {
      out.color_values = numbers_of(c, where, "color_by, for a colour map");
    }
  }
  if (request.size_by) {
    out.size_values = numbers_of(column_named(table, *request.size_by, where), where, "size_by");
  }
  return out;
}

}  // namespace ndr
