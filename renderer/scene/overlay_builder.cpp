#include <ndrender/core/json_reader.h>
#include <ndrender/core/nearest_name.h>
#include <ndrender/core/number_text.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/latex_sources.h>
#include <ndrender/scene/overlay_builder.h>
#include <ndrender/scene/overlay_text.h>
#include <ndrender/scene/scene_key_table.h>
#include <ndrender/scene/scene_value_check.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ndr {

namespace {

// The value of a key of the table (scene_key_table.h), checked against its bounds.
float in_range(const Located<double>& v, const SceneKey& key) {
  if (!key.admits(v.value))
    throw InputError(v.where, JsonDocument::value_name(v.where) + " is " +
                                  number_text(v.value, 10) + "; expected " +
                                  std::string(key.range_expected));
  return static_cast<float>(v.value);
}

// The index of the name `v` among the key's names (kAnchorNames are in the order of Anchor).
std::size_t key_name_index(const Located<std::string>& v, const SceneKey& key) {
  for (std::size_t i = 0; i < key.names.size(); ++i)
    if (v.value == key.names[i]) return i;
  std::string names;
  for (std::size_t i = 0; i < key.names.size(); ++i)
    names += (i ? ", " : "") + std::string(key.names[i]);
  throw InputError(v.where, "unknown " + std::string(key.what) + " \"" + printable(v.value) +
                                "\"; expected one of " + names);
}
Anchor anchor(const Located<std::string>& v, const SceneKey& key = scene_key::kAnchor) {
  return static_cast<Anchor>(key_name_index(v, key));
}

// [dx, dy] of an offset key.
std::pair<float, float> offset_pair(const NumberList& offset, const SceneKey& key) {
  if (offset.values.size() != 2)
    throw InputError(offset.where, JsonDocument::value_name(offset.where) + " has " +
                                       std::to_string(offset.values.size()) +
                                       " numbers; expected " + std::string(key.type_expected));
  return {in_range(offset.values[0], key), in_range(offset.values[1], key)};
}

OverlayPlacement placement(const OverlayItemDescription& d, Anchor fallback) {
  OverlayPlacement p{fallback};
  if (d.anchor) p.anchor = anchor(*d.anchor);
  if (d.offset) std::tie(p.dx, p.dy) = offset_pair(*d.offset, scene_key::kOffset);
  if (d.size) p.size = in_range(*d.size, scene_key::kItemSize);
  if (d.z) p.z = in_range(*d.z, scene_key::kItemZ);
  return p;
}

std::string text(const Located<std::string>& v, std::size_t max_chars, const std::string& what) {
  check_overlay_text(v.value, max_chars, v.where, what);
  return v.value;
}

// "frame {frame} of {frames}" → pieces; "{{" and "}}" are braces.
std::vector<CounterPiece> counter_format(const Located<std::string>& v) {
  check_overlay_text(v.value, kMaxTitleChars, v.where, "the counter's format");
  const std::string& s = v.value;
  std::vector<CounterPiece> pieces;
  std::string literal;
  const auto expected = [&](const std::string& what) {
    throw InputError(
        v.where, "the counter's format \"" + printable(s) + "\" " + what +
                     "; expected text with {frame}, {frames} or {time}, and {{ or }} for a brace");
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '{' && i + 1 < s.size() && s[i + 1] == '{') {
      literal += '{';
      ++i;
    } else if (s[i] == '}' && i + 1 < s.size() && s[i + 1] == '}') {
      literal += '}';
      ++i;
    } else if (s[i] == '{') {
      const std::size_t close = s.find('}', i);
      if (close == std::string::npos) expected("has a '{' without its '}'");
      const std::string field = s.substr(i + 1, close - i - 1);
      CounterPiece piece;
      if (field == "frame") {
        piece.kind = CounterPiece::kFrame;
      } else if (field == "frames") {
        piece.kind = CounterPiece::kFrames;
      } else if (field == "time") {
        piece.kind = CounterPiece::kTime;
      } else {
        expected("has the unknown field {" + printable(field, 20) + "}");
      }
      if (!literal.empty()) pieces.push_back({CounterPiece::kText, std::move(literal)});
      literal.clear();
      pieces.push_back(piece);
      i = close;
    } else if (s[i] == '}') {
      expected("has a '}' without its '{'");
    } else {
      literal += s[i];
    }
  }
  if (!literal.empty()) pieces.push_back({CounterPiece::kText, std::move(literal)});
  return pieces;
}

int object_named(const Scene& scene, const Located<std::string>& name) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name.value) return static_cast<int>(i);
  std::string names;
  for (std::size_t i = 0; i < scene.objects.size() && i < 8; ++i)
    names += (i ? ", " : "") + printable(scene.objects[i].name, 30);
  throw InputError(
      name.where, "no object is named \"" + printable(name.value) + "\"; expected one of " + names);
}

// x₀, x₁, …, x₁₂: "x" and the index in subscript digits.
std::string default_axis_name(int i) {
  static const char* const kSubscript[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string digits = std::to_string(i), name = "x";
  for (const char d : digits) name += kSubscript[d - '0'];
  return name;
}

}  // namespace

std::vector<LegendEntry> legend_entries(const Scene& scene) {
  std::vector<LegendEntry> entries;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    const ColorKey& key = object.color_key;
    if (!key.categories.empty()) {
      for (std::size_t c = 0; c < key.categories.size(); ++c)
        entries.push_back(
            {key.categories[c], key.category_colors[c], static_cast<int>(o), static_cast<int>(c)});
      continue;
    }
    LinearRgb color =
        object.mesh.edges.empty() ? object.style.vertex_color : object.style.edge_color;
    if (key.map) color = sample_color_map(*key.map, 0.5);
    entries.push_back({object.name, color, static_cast<int>(o), -1});
  }
  return entries;
}

namespace {

// Each object's "labels", checked against its vertices.
void vertex_labels(const SceneDescription& d, Scene& scene) {
  for (std::size_t o = 0; o < d.objects.size(); ++o) {
    const ObjectDescription& od = d.objects[o];
    SceneObject& object = scene.objects[o];
    const auto vertices = object.mesh.vertices.cols();
    for (const LabelDescription& l : od.labels) {
      if (l.vertex.value < 0 || l.vertex.value >= vertices)
        throw InputError(l.vertex.where, "vertex index " + std::to_string(l.vertex.value) +
                                             " is out of range; expected 0 … " +
                                             std::to_string(vertices - 1) + " (the shape has " +
                                             std::to_string(vertices) + " vertices)");
      VertexLabel label{static_cast<std::uint32_t>(l.vertex.value),
                        text(l.text, kMaxLabelChars, "the label")};
      label.fixed = l.anchor || l.offset;
      if (l.anchor) label.side = anchor(*l.anchor);
      if (l.offset) {
        const auto [dx, dy] = offset_pair(*l.offset, scene_key::kLabelOffset);
        label.dx = dx;
        label.dy = dy;
      }
      if (l.z) label.z = in_range(*l.z, scene_key::kLabelZ);
      object.labels.push_back(std::move(label));
    }
  }
}

// An arrow's point: dim coordinates, finite.
std::vector<double> arrow_point(const NumberList& list, int dim) {
  if (list.values.size() != static_cast<std::size_t>(dim))
    throw InputError(list.where, JsonDocument::value_name(list.where) + " has " +
                                     std::to_string(list.values.size()) +
                                     " coordinates; expected " + std::to_string(dim) +
                                     ", one per dimension (dim)");
  std::vector<double> out;
  for (const Located<double>& x : list.values) {
    if (!std::isfinite(x.value) || std::abs(x.value) > scene_key::kMaxLength)
      throw InputError(x.where, JsonDocument::value_name(x.where) + " is " +
                                    number_text(x.value, 10) +
                                    "; expected a coordinate within ±1e12");
    out.push_back(x.value);
  }
  return out;
}

// Each object's "arrows": "from" (default the origin) and "to" or "vector" (one of them).
void object_arrows(const SceneDescription& d, Scene& scene) {
  for (std::size_t o = 0; o < d.objects.size(); ++o) {
    for (const ArrowDescription& a : d.objects[o].arrows) {
      ObjectArrow arrow;
      arrow.from = a.from ? arrow_point(*a.from, scene.dim)
                          : std::vector<double>(static_cast<std::size_t>(scene.dim), 0.0);
      if (a.to.has_value() == a.vector.has_value())
        throw InputError(a.where, std::string(a.to ? "this arrow has both \"to\" and \"vector\""
                                                   : "this arrow has no \"to\" or \"vector\"") +
                                      "; expected one of them: its tip, or the tip minus \"from\"");
      if (a.to) {
        arrow.to = arrow_point(*a.to, scene.dim);
      } else {
        arrow.to = arrow_point(*a.vector, scene.dim);
        for (std::size_t i = 0; i < arrow.to.size(); ++i) arrow.to[i] += arrow.from[i];
      }
      if (a.color) {
        const LinearRgb c = checked_color(*a.color);
        arrow.color_given = true;
        arrow.r = c.r;
        arrow.g = c.g;
        arrow.b = c.b;
      }
      if (a.width) arrow.width = in_range(*a.width, scene_key::kArrowWidth);
      if (a.label) arrow.label = text(*a.label, kMaxLabelChars, "the arrow's label");
      if (a.z) arrow.z = in_range(*a.z, scene_key::kArrowZ);
      scene.objects[o].arrows.push_back(std::move(arrow));
    }
  }
}

OverlayAxes overlay_axes(const OverlayItemDescription& a, const Scene& scene) {
  OverlayAxes axes;
  axes.place = placement(a, Anchor::kBottomLeft);
  if (a.length) axes.length = in_range(*a.length, scene_key::kAxesLength);
  if (a.object) axes.object = object_named(scene, *a.object);
  if (a.names) {
    if (a.names->size() != static_cast<std::size_t>(scene.dim))
      throw InputError(a.names_where, JsonDocument::value_name(a.names_where) + " lists " +
                                          std::to_string(a.names->size()) + " names; expected " +
                                          std::to_string(scene.dim) + ", one per axis (dim)");
    for (const Located<std::string>& n : *a.names)
      axes.names.push_back(text(n, kMaxLabelChars, "the axis name"));
  } else {
    for (int i = 0; i < scene.dim; ++i) axes.names.push_back(default_axis_name(i));
  }
  return axes;
}

// The legend's entries must be short printable text: InputError at the name or column otherwise.
void check_legend_entries(const SceneDescription& d, const Scene& scene) {
  for (const LegendEntry& e : legend_entries(scene)) {
    const ObjectDescription& object = d.objects[static_cast<std::size_t>(e.object)];
    const std::string problem = overlay_text_problem(e.text, kMaxLabelChars);
    if (problem.empty()) continue;
    if (e.category >= 0) {
      throw InputError(
          object.shape.color_by->where,
          "category \"" + overlay_text_echo(e.text) + "\" of column \"" +
              printable(scene.objects[e.object].color_key.column) + "\" " + problem +
              " and cannot be a legend entry; expected short printable categories, or no "
              "legend");
    }
    throw InputError(
        object.name ? object.name->where : object.where,
        "the object's name \"" + overlay_text_echo(e.text) + "\" " + problem +
            " and cannot be a legend entry; expected a short printable \"name\", or no "
            "legend");
  }
}

// The legend: its place ("position" an anchor, or "best"), columns and order.
OverlayLegend overlay_legend(const OverlayItemDescription& l, const Scene& scene) {
  OverlayLegend legend{placement(l, Anchor::kTopRight)};
  if (l.position) {
    if (l.anchor)
      throw InputError(l.position->where,
                       "the legend has both \"anchor\" and \"position\"; expected one of them");
    const std::size_t index = key_name_index(*l.position, scene_key::kLegendPosition);
    legend.best = index == 9;  // "best", after the nine anchors
    if (!legend.best) legend.place.anchor = static_cast<Anchor>(index);
  }
  if (l.columns) {
    if (!scene_key::kLegendColumns.admits(static_cast<double>(l.columns->value)))
      throw InputError(l.columns->where, JsonDocument::value_name(l.columns->where) + " is " +
                                             std::to_string(l.columns->value) + "; expected " +
                                             std::string(scene_key::kLegendColumns.range_expected));
    legend.columns = static_cast<int>(l.columns->value);
  }
  const std::vector<LegendEntry> entries = legend_entries(scene);
  std::vector<bool> listed(entries.size(), false);
  if (l.order) {
    std::vector<std::string> names;
    for (const LegendEntry& e : entries) names.push_back(e.text);
    for (const Located<std::string>& name : *l.order) {
      const auto it = std::find(names.begin(), names.end(), name.value);
      if (it == names.end()) {
        const auto near = nearest_name(name.value, names);
        throw InputError(name.where,
                         "\"" + printable(name.value) + "\" is not a legend entry" +
                             (near ? " (did you mean \"" + printable(*near) + "\"?)" : "") +
                             "; expected one of " + join_names(names, ", "));
      }
      const std::size_t i = static_cast<std::size_t>(it - names.begin());
      if (listed[i])
        throw InputError(name.where, "\"" + printable(name.value) +
                                         "\" is listed twice; expected each entry once");
      listed[i] = true;
      legend.order.push_back(static_cast<int>(i));
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!listed[i]) legend.order.push_back(static_cast<int>(i));
  return legend;
}

OverlayColorBar overlay_color_bar(const OverlayItemDescription& c, const Scene& scene) {
  OverlayColorBar bar;
  bar.place = placement(c, Anchor::kRight);
  if (c.length) bar.length = in_range(*c.length, scene_key::kColorBarLength);
  if (c.object) {
    bar.object = object_named(scene, *c.object);
    if (!scene.objects[bar.object].color_key.map)
      throw InputError(c.object->where,
                       "object \"" + printable(c.object->value) +
                           "\" takes no colours from numbers; expected an object with "
                           "\"color_by\" a numeric column");
  } else {
    bar.object = -1;
    for (std::size_t o = 0; o < scene.objects.size() && bar.object < 0; ++o)
      if (scene.objects[o].color_key.map) bar.object = static_cast<int>(o);
    if (bar.object < 0)
      throw InputError(c.where,
                       "no object takes colours from numbers, so there is no colour bar to draw; "
                       "expected a points object with \"color_by\" a numeric column");
  }
  const ColorKey& key = scene.objects[bar.object].color_key;
  bar.label = c.label ? text(*c.label, kMaxLabelChars, "the colour bar's label") : key.column;
  check_overlay_text(bar.label, kMaxLabelChars, c.where, "the colour bar's label");
  return bar;
}

void build_overlay_items(const SceneDescription& d, Scene& scene) {
  const OverlayDescription& od = *d.overlay;
  Overlay& ov = scene.overlay;
  if (od.font_size) ov.font_size = in_range(*od.font_size, scene_key::kFontSize);
  if (od.margin) ov.margin = in_range(*od.margin, scene_key::kOverlayMargin);
  if (od.label_placement)
    ov.fixed_labels = key_name_index(*od.label_placement, scene_key::kLabelPlacement) == 1;
  if (od.color) {
    for (const double x : {od.color->value.r, od.color->value.g, od.color->value.b})
      if (!(x >= 0 && x <= 1))
        throw InputError(od.color->where, JsonDocument::value_name(od.color->where) +
                                              " has the component " + number_text(x, 10) +
                                              "; expected sRGB components 0 … 1");
    ov.color_given = true;
    ov.r = srgb_decode(od.color->value.r);
    ov.g = srgb_decode(od.color->value.g);
    ov.b = srgb_decode(od.color->value.b);
  }
  if (od.title && od.title->on) {
    if (!od.title->text)
      throw InputError(od.title->where,
                       "\"title\": true has no text; expected the title's text, a string");
    ov.title = OverlayTitle{placement(*od.title, Anchor::kTop),
                            text(*od.title->text, kMaxTitleChars, "the title")};
  }
  if (od.counter && od.counter->on) {
    ov.counter = OverlayCounter{placement(*od.counter, Anchor::kBottomRight), {}};
    ov.counter->pieces = od.counter->format ? counter_format(*od.counter->format)
                                            : counter_format({"frame {frame}", od.counter->where});
  }
  if (od.axes && od.axes->on) ov.axes = overlay_axes(*od.axes, scene);
  if (od.legend && od.legend->on) {
    ov.legend = overlay_legend(*od.legend, scene);
    check_legend_entries(d, scene);
  }
  if (od.color_bar && od.color_bar->on) ov.color_bar = overlay_color_bar(*od.color_bar, scene);
}

}  // namespace

void build_overlay(const SceneDescription& d, Scene& scene) {
  vertex_labels(d, scene);
  object_arrows(d, scene);
  if (d.overlay) build_overlay_items(d, scene);
  collect_latex_sources(d, scene);
}

}  // namespace ndr
