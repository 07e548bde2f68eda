#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/latex_sources.h>
#include <ndrender/scene/overlay_builder.h>
#include <ndrender/scene/overlay_text.h>
#include <ndrender/scene/scene_key_table.h>

#include <cmath>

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

// The anchor's index in kAnchorNames, which are in the order of Anchor.
Anchor anchor(const Located<std::string>& v) {
  const SceneKey& key = scene_key::kAnchor;
  for (std::size_t i = 0; i < key.names.size(); ++i)
    if (v.value == key.names[i]) return static_cast<Anchor>(i);
  std::string names;
  for (std::size_t i = 0; i < key.names.size(); ++i)
    names += (i ? ", " : "") + std::string(key.names[i]);
  throw InputError(v.where, "unknown " + std::string(key.what) + " \"" + printable(v.value) +
                                "\"; expected one of " + names);
}

OverlayPlacement placement(const OverlayItemDescription& d, Anchor fallback) {
  OverlayPlacement p{fallback};
  if (d.anchor) p.anchor = anchor(*d.anchor);
  if (d.offset) {
    if (d.offset->values.size() != 2)
      throw InputError(d.offset->where, JsonDocument::value_name(d.offset->where) + " has " +
                                            std::to_string(d.offset->values.size()) +
                                            " numbers; expected " +
                                            std::string(scene_key::kOffset.type_expected));
    p.dx = in_range(d.offset->values[0], scene_key::kOffset);
    p.dy = in_range(d.offset->values[1], scene_key::kOffset);
  }
  if (d.size) p.size = in_range(*d.size, scene_key::kItemSize);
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
      object.labels.push_back(
          {static_cast<std::uint32_t>(l.vertex.value), text(l.text, kMaxLabelChars, "the label")});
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
    ov.legend = OverlayLegend{placement(*od.legend, Anchor::kTopRight)};
    check_legend_entries(d, scene);
  }
  if (od.color_bar && od.color_bar->on) ov.color_bar = overlay_color_bar(*od.color_bar, scene);
}

}  // namespace

void build_overlay(const SceneDescription& d, Scene& scene) {
  vertex_labels(d, scene);
  if (d.overlay) build_overlay_items(d, scene);
  collect_latex_sources(d, scene);
}

}  // namespace ndr
