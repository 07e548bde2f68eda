#include <ndrender/core/join_names.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/nearest_name.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/point_data_style.h>
#include <ndrender/scene/scene_key_table.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ndr {

namespace {

ColumnName column(const Located<std::string>& name) { return {name.value, name.where}; }

std::optional<ColorMapKind> color_map_of(const ShapeDescription& shape) {
  if (!shape.color_map) return std::nullopt;
  if (const auto kind = parse_color_map(shape.color_map->value)) return kind;
  const auto near = nearest_name(shape.color_map->value, color_map_names());
  throw InputError(shape.color_map->where,
                   "unknown colour map \"" + printable(shape.color_map->value) + "\"" +
                       (near ? " (did you mean \"" + *near + "\"?)" : "") + "; expected one of " +
                       join_names(color_map_names()));
}

// [low, high] from a two-number list, low < high (sizes: low ≤ high, both admitted by
// size_range's bounds).
std::pair<double, double> range_of(const NumberList& list, bool sizes) {
  if (list.values.size() != 2) {
    throw InputError(list.where, JsonDocument::value_name(list.where) + " has " +
                                     std::to_string(list.values.size()) +
                                     " numbers; expected two, [low, high]");
  }
  const double lo = list.values[0].value, hi = list.values[1].value;
  const SceneKey& key = scene_key::kSizeRange;
  const bool ok = sizes ? (key.admits(lo) && key.admits(hi) && lo <= hi) : lo < hi;
  if (!ok) {
    throw InputError(list.where, JsonDocument::value_name(list.where) + " is [" + number_text(lo) +
                                     ", " + number_text(hi) + "]; expected " +
                                     (sizes ? std::string(key.range_expected) : "low < high"));
  }
  return {lo, hi};
}

std::pair<double, double> data_range(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi};
}

// t = (v − lo) / (hi − lo), clamped to [0, 1]; ½ when lo = hi. Finite values can span more than
// the largest double (−1e308 … 1e308), where hi − lo overflows: there the halves are taken, whose
// difference cannot overflow (halving is exact above the subnormals, which never span that much).
double position_in(double v, double lo, double hi) {
  if (!(hi > lo)) return 0.5;
  const double span = hi - lo;
  const double t =
      std::isfinite(span) ? (v - lo) / span : (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
  return std::clamp(t, 0.0, 1.0);
}

// The rank of each category (in order of first appearance) in the order of "classes": the listed
// ones first, as listed, then the others as they first appear. A listed name that is not a
// category, or one listed twice, is an error at it.
std::vector<std::uint32_t> category_ranks(const ShapeDescription& shape,
                                          const std::vector<std::string>& categories,
                                          const std::string& column) {
  std::vector<std::uint32_t> rank(categories.size(), 0);
  std::vector<bool> placed(categories.size(), false);
  std::uint32_t next = 0;
  if (shape.classes) {
    for (const Located<std::string>& name : *shape.classes) {
      const auto it = std::find(categories.begin(), categories.end(), name.value);
      if (it == categories.end()) {
        const auto near = nearest_name(name.value, categories);
        throw InputError(name.where,
                         "\"" + printable(name.value) + "\" is not a category of column " + column +
                             (near ? " (did you mean \"" + printable(*near) + "\"?)" : "") +
                             "; expected one of " + join_names(categories));
      }
      const std::size_t c = static_cast<std::size_t>(it - categories.begin());
      if (placed[c])
        throw InputError(name.where, "\"" + printable(name.value) +
                                         "\" is listed twice; expected each category once");
      placed[c] = true;
      rank[c] = next++;
    }
  }
  for (std::size_t c = 0; c < categories.size(); ++c)
    if (!placed[c]) rank[c] = next++;
  return rank;
}

}  // namespace

bool uses_point_columns(const ShapeDescription& shape) {
  return shape.columns || shape.color_by || shape.color_map || shape.color_range || shape.clip ||
         shape.size_by || shape.size_range || shape.classes;
}

PointColumnsRequest point_columns_request(const ShapeDescription& shape, int dim) {
  PointColumnsRequest r;
  r.dim = dim;
  if (shape.columns) {
    for (const auto& c : *shape.columns) r.coordinates.push_back(column(c));
  }
  if (shape.color_by) r.color_by = column(*shape.color_by);
  if (shape.size_by) r.size_by = column(*shape.size_by);
  const auto kind = color_map_of(shape);
  r.color_categories = kind && is_qualitative(*kind);
  for (const Field<std::string>* f : {&shape.color_map}) {
    if (*f && !shape.color_by) {
      throw InputError((*f)->where, JsonDocument::value_name((*f)->where) +
                                        " needs a column to colour by; expected \"color_by\": "
                                        "a column name as well");
    }
  }
  if (shape.classes && !shape.color_by) {
    throw InputError(shape.classes_where,
                     JsonDocument::value_name(shape.classes_where) +
                         " needs a column to colour by; expected \"color_by\": "
                         "a column name as well");
  }
  if ((shape.color_range || shape.clip) && !shape.color_by) {
    const SourceLocation where = shape.color_range ? shape.color_range->where : shape.clip->where;
    throw InputError(where, JsonDocument::value_name(where) +
                                " needs a column to colour by; expected \"color_by\": a column "
                                "name as well");
  }
  if (shape.size_range && !shape.size_by) {
    throw InputError(shape.size_range->where,
                     JsonDocument::value_name(shape.size_range->where) +
                         " needs a column to size by; expected \"size_by\": a column name as well");
  }
  return r;
}

void apply_point_data_style(const ShapeDescription& shape, const PointColumns& columns,
                            const std::string& file, SceneObject& object) {
  const std::size_t rows = static_cast<std::size_t>(columns.points.cols());
  if (shape.color_by) {
    const std::string column = "\"" + printable(shape.color_by->value) + "\"";
    const auto kind = color_map_of(shape);
    if (!columns.categories.empty() || (kind && is_qualitative(*kind))) {
      if (kind && !is_qualitative(*kind)) {
        throw InputError(shape.color_map->where,
                         "column " + column + " of '" + printable(file) + "' holds text ('" +
                             printable(columns.categories.front()) + "' in row 1), which " +
                             printable(shape.color_map->value) +
                             " cannot colour; expected numbers, or \"color_map\": \"okabe-ito\"");
      }
      if (shape.color_range) {
        throw InputError(shape.color_range->where,
                         JsonDocument::value_name(shape.color_range->where) +
                             " is for numbers, but column " + column +
                             " holds categories; expected no color_range");
      }
      const auto& palette = okabe_ito_palette();
      if (columns.categories.size() > palette.size()) {
        throw InputError(shape.color_by->where,
                         "column " + column + " of '" + printable(file) + "' has " +
                             std::to_string(columns.categories.size()) +
                             " categories; expected at most " + std::to_string(palette.size()) +
                             ", the colours of the Okabe–Ito palette");
      }
      const std::vector<std::uint32_t> rank = category_ranks(shape, columns.categories, column);
      object.vertex_colors.reserve(rows);
      for (std::uint32_t c : columns.color_category)
        object.vertex_colors.push_back(palette[rank[c]]);
      object.color_key.column = shape.color_by->value;
      object.color_key.categories.resize(columns.categories.size());
      for (std::size_t c = 0; c < rank.size(); ++c)
        object.color_key.categories[rank[c]] = columns.categories[c];
      object.color_key.category_colors.assign(palette.begin(),
                                              palette.begin() + columns.categories.size());
    } else {
      if (shape.classes)
        throw InputError(
            shape.classes_where,
            JsonDocument::value_name(shape.classes_where) + " orders categories, but column " +
                column + " holds numbers; expected no classes, or \"color_map\": \"okabe-ito\"");
      const ColorMapKind map = kind.value_or(ColorMapKind::kViridis);
      const auto [lo, hi] = shape.color_range ? range_of(*shape.color_range, false)
                                              : data_range(columns.color_values);
      const bool clip = !shape.clip || shape.clip->value;
      object.color_key.column = shape.color_by->value;
      object.color_key.map = map;
      object.color_key.low = lo;
      object.color_key.high = hi;
      object.vertex_colors.reserve(rows);
      for (std::size_t i = 0; i < rows; ++i) {
        const double v = columns.color_values[i];
        if (!clip && (v < lo || v > hi)) {
          throw InputError(SourceLocation{file, 0, 0, {}},
                           "column " + column + " is " + number_text(v) + " in row " +
                               std::to_string(i + 1) + ", outside color_range [" + number_text(lo) +
                               ", " + number_text(hi) +
                               "]; expected values in the range, or \"clip\": true");
        }
        object.vertex_colors.push_back(sample_color_map(map, position_in(v, lo, hi)));
      }
    }
  }
  if (shape.size_by) {
    const std::array<double, 2> fallback = *scene_key::kSizeRange.pair_default;
    const auto [r0, r1] =
        shape.size_range ? range_of(*shape.size_range, true) : std::pair{fallback[0], fallback[1]};
    const auto [lo, hi] = data_range(columns.size_values);
    const double step = SceneObject::kVertexRadiusStep;
    object.vertex_radii_px.reserve(rows);
    for (double v : columns.size_values) {
      const double r = r0 + (r1 - r0) * position_in(v, lo, hi);
      object.vertex_radii_px.push_back(
          static_cast<float>(std::max(step, std::round(r / step) * step)));
    }
  }
}

}  // namespace ndr
