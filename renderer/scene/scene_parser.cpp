#include <ndrender/core/join_names.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/nearest_name.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/scene_field_readers.h>
#include <ndrender/scene/scene_key_table.h>
#include <ndrender/scene/scene_keys.h>
#include <ndrender/scene/scene_parser.h>

#include <algorithm>
#include <tuple>
#include <type_traits>

namespace ndr {
namespace {

using namespace scene_fields;  // the value readers (scene_field_readers.h)

// One value, or a list of them with one per projection step (focal lengths, eye distances).
void per_step(const JsonValue& v, std::optional<NumberList>& out, bool& single,
              const SceneKey& key) {
  const std::string expected(key.type_expected);
  single = !v.is_array();
  out = single ? NumberList{v.where(), {number(expected)(v)}} : numbers(expected)(v);
}

void covariance(const JsonValue& v, MatrixDescription& cov, bool& diagonal) {
  const std::string expected =
      "a covariance: an n×n symmetric positive-definite matrix, or a list of n variances (its "
      "diagonal)";
  diagonal = v.is_array() && v.size() > 0 && !v[0].is_array();
  if (diagonal) {
    NumberList d = numbers(expected)(v);
    cov = MatrixDescription{d.where, {d}};
  } else {
    cov = matrix(expected)(v);
  }
}

// ---- motion: ease, turn, spin (motion_description.h) --------------------------------------------

EaseDescription ease(const JsonValue& v) {
  const std::string expected =
      "an easing: \"linear\", \"smooth\", \"ease-in\", \"ease-out\", \"ease-in-out\", or a "
      "cubic Bézier [x1, y1, x2, y2] as in CSS";
  EaseDescription e;
  e.where = v.where();
  if (v.is_string()) {
    e.name = v.string();
    return e;
  }
  if (!v.is_array()) v.wrong_type(expected);
  for (const Located<double>& x : numbers(expected)(v).values) e.bezier.push_back(x.value);
  return e;
}

// [[i, j, angle], …]; `angle` names the unit ("degrees", "turns").
auto plane_angles(std::string list_expected, std::string angle) {
  return [=](const JsonValue& v) {
    PlaneAngleListDescription list{v.where(), {}};
    list.planes = tuples<PlaneAngleDescription>(
        list_expected, "a plane [i, j, " + angle + "] (axes numbered from 0)", 3,
        [&](const JsonValue& e) {
          PlaneAngleDescription p;
          p.where = e.where();
          p.i = integer("the axis index i, an integer")(e[0]).value;
          p.i_where = e[0].where();
          p.j = integer("the axis index j, an integer")(e[1]).value;
          p.j_where = e[1].where();
          p.angle = number("the angle in " + angle)(e[2]).value;
          return p;
        })(v);
    return list;
  };
}

void motion_defaults(const JsonValue& v, std::optional<EaseDescription>& e,
                     std::optional<PlaneAngleListDescription>& spin) {
  read(v, "ease", e, ease);
  read(v, "spin", spin, plane_angles("a list of spins [[i, j, turns], …]", "turns"));
}

// ---- sections -----------------------------------------------------------------------------------

// A key's or a tour target's absolute pose: "matrix" or "rotations".
void absolute_pose(const JsonValue& v, PoseKeyDescription& k) {
  read(v, "matrix", k.matrix, matrix("an n×n rotation matrix [[…], …]"));
  if (const auto x = v.member("rotations")) {
    k.rotations_where = x->where();
    read(v, "rotations", k.rotations,
         tuples<PlaneRotationDescription>(
             "a list of plane rotations [[i, j, degrees], …]",
             "a plane rotation [i, j, degrees] (axes numbered from 0)", 3, [](const JsonValue& e) {
               return PlaneRotationDescription{e.where(),
                                               integer("the axis index i, an integer")(e[0]),
                                               integer("the axis index j, an integer")(e[1]),
                                               number("the angle in degrees")(e[2])};
             }));
  }
}

PoseKeyDescription key(const JsonValue& v) {
  v.as_object("key", "a key {\"frame\": …, \"rotations\": […]}");
  PoseKeyDescription k;
  k.where = v.where();
  read_required(v, "frame",
                "this key has no \"frame\"; expected \"frame\": the frame number of the key",
                k.frame, number("the key's frame number"));
  absolute_pose(v, k);
  read(v, "translation", k.translation, numbers("a translation [x, y, …] with n numbers"));
  read(v, "turn", k.turn, plane_angles("a list of relative turns [[i, j, degrees], …]", "degrees"));
  read(v, "ease", k.ease, ease);
  return k;
}

KeyListDescription keys(const JsonValue& v) {
  v.as_array("an array of keys [{\"frame\": …, \"rotations\": […]}, …]");
  KeyListDescription list{v.where(), {}};
  each(v, [&](const JsonValue& e) { list.keys.push_back(key(e)); });
  return list;
}

// A planned tour's target: a key without a frame.
PoseKeyDescription tour_target(const JsonValue& v) {
  v.as_object("tour target", "a target {\"rotations\": […]} or {\"matrix\": […]}");
  PoseKeyDescription k;
  k.where = v.where();
  k.frame.where = v.where();
  absolute_pose(v, k);
  return k;
}

TourSliceDescription tour_slice(const JsonValue& v) {
  v.as_object("tour slice", "a slice tour's slab {\"half_width\": h}");
  TourSliceDescription s;
  s.where = v.where();
  read_required(v, "half_width",
                "this slice has no \"half_width\"; expected \"half_width\": h, the largest "
                "distance from the projection plane of a point drawn",
                s.half_width, reader_for<Located<double>>(scene_key::kTourSliceHalfWidth));
  read(v, scene_key::kTourSliceOutsideOpacity, s.outside_opacity);
  read(v, "anchor", s.anchor, numbers("the slab's centre [a0, a1, …] with n numbers"));
  return s;
}

TourDescription tour(const JsonValue& v) {
  v.as_object("tour",
              "a tour {\"type\": \"grand\", \"planned\", \"guided\", \"little\" or \"local\", …}");
  TourDescription t;
  t.where = v.where();
  read_required(v, "type",
                "this tour has no \"type\"; expected \"type\": \"grand\", \"planned\", \"guided\", "
                "\"little\" or \"local\"",
                t.type, reader_for<Located<std::string>>(scene_key::kTourType));
  if (const auto x = v.member("targets")) {
    t.targets_where = x->where();
    if (x->is_array())
      each(*x, [&](const JsonValue& e) { t.targets.push_back(tour_target(e)); });
    else
      read(v, "targets", t.target_count, reader_for<Located<long long>>(scene_key::kTourTargets));
  }
  read(v, scene_key::kTourSeed, t.seed);
  read(v, scene_key::kFramesPerTarget, t.frames_per_target);
  read(v, scene_key::kTourPath, t.path);
  read(v, scene_key::kAngularSpeed, t.angular_speed);
  read(v, scene_key::kTourIndex, t.index);
  read(v, "class", t.class_column, string_value("a column name, a string"));
  read(v, scene_key::kTourAngle, t.angle);
  read(v, "slice", t.slice, tour_slice);
  return t;
}

GaussianKeyDescription gaussian_key(const JsonValue& v) {
  const std::string expected = "{\"frame\": …, \"mean\": […], \"cov\": [[…]]}";
  v.as_object("gaussian key", "a Gaussian key " + expected);
  const auto missing = [&](const char* key) {
    return std::string("this Gaussian key has no \"") + key + "\"; expected " + expected;
  };
  GaussianKeyDescription g;
  g.where = v.where();
  read_required(v, "frame", missing("frame"), g.frame, number("the key's frame number"));
  read_required(v, "mean", missing("mean"), g.mean, numbers("a mean [x, y, …] with n numbers"));
  if (const auto cov = required(v, "cov", missing("cov")))
    attempt(*cov, [&] { covariance(*cov, g.cov, g.cov_is_diagonal); });
  read(v, "ease", g.ease, ease);
  return g;
}

Located<ShapeType> shape_type(const JsonValue& v, const std::string& expected) {
  const std::string& name = v.as_string(expected);
  if (const auto type = parse_shape_type(name)) return {*type, v.where()};
  const auto suggestion =
      name.size() <= 64 ? nearest_name(name, shape_type_names()) : std::optional<std::string>{};
  v.fail("unknown shape type \"" + printable(name) + "\"" +
         (suggestion ? " (did you mean \"" + *suggestion + "\"?)" : "") + "; expected one of " +
         join_names(shape_type_names()));
}

// What a shape that is more than its name needs, for the message on "shape": "off".
std::string parameters_of(ShapeType type) {
  switch (type) {
    case ShapeType::kOff:
    case ShapeType::kPoints:
      return "a \"file\"";
    case ShapeType::kMesh:
      return "\"vertices\" and \"edges\"";
    default:
      return "\"keys\", or a \"mean\" and a \"cov\"";
  }
}

void gaussian_shape(const JsonValue& v, ShapeDescription& s) {
  if (const auto x = v.member("keys")) {
    s.gaussian_keys_where = x->where();
    attempt(*x, [&] {
      x->as_array("a list of Gaussian keys [{\"frame\": …, \"mean\": […], \"cov\": [[…]]}, …]");
      s.gaussian_keys.emplace();
      each(*x, [&](const JsonValue& e) { s.gaussian_keys->push_back(gaussian_key(e)); });
    });
  }
  read(v, "mean", s.mean, numbers("a mean [x, y, …] with n numbers"));
  if (const auto x = v.member("cov"))
    attempt(*x, [&] { covariance(*x, s.cov.emplace(), s.cov_is_diagonal); });
  read(v, "method", s.method, string_value("a Gaussian interpolation method name"));
  read(v, scene_key::kSigma, s.sigma);
  read(v, scene_key::kSegments, s.segments);
}

// A list of strings, each located ("order", "classes").
void string_list(const JsonValue& v, const char* key, const char* expected,
                 std::optional<std::vector<Located<std::string>>>& out, SourceLocation& where) {
  const auto x = v.member(key);
  if (!x) return;
  where = x->where();
  attempt(*x, [&] {
    x->as_array(expected);
    const auto name = string_value("a name, a string");
    out.emplace();
    each(*x, [&](const JsonValue& e) { out->push_back(name(e)); });
  });
}

// The keys of a point file with named columns.
void point_columns(const JsonValue& v, ShapeDescription& s) {
  if (const auto x = v.member("columns")) {
    attempt(*x, [&] {
      x->as_array("a list of column names [\"x0\", \"x1\", …]");
      const auto name = string_value("a column name, a string");
      s.columns.emplace();
      each(*x, [&](const JsonValue& e) { s.columns->push_back(name(e)); });
    });
  }
  read(v, "color_by", s.color_by, string_value("a column name, a string"));
  string_list(v, "classes", "a list of the color_by column's categories [\"name\", …]", s.classes,
              s.classes_where);
  read(v, "color_map", s.color_map,
       string_value("a colour map name: okabe-ito, viridis, magma or cividis"));
  read(v, "color_range", s.color_range, numbers("a range [low, high] of color_by's values"));
  read(v, scene_key::kClip, s.clip);
  read(v, "size_by", s.size_by, string_value("a column name, a string"));
  read(v, scene_key::kSizeRange, s.size_range);
}

// A decimal element index as a map's key: digits only, no leading zero (so that no two keys name
// one element).
bool is_decimal_index(const std::string& key) {
  if (key.empty() || (key.size() > 1 && key[0] == '0')) return false;
  return std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "per_vertex_colors" and "per_edge_colors" of a mesh or an OFF shape: a list or a map.
void element_colors(const JsonValue& v, ShapeDescription& s) {
  for (const auto& [key, out, element] :
       {std::tuple{"per_vertex_colors", &s.per_vertex_colors, "vertex"},
        std::tuple{"per_edge_colors", &s.per_edge_colors, "edge"}}) {
    const auto x = v.member(key);
    if (!x) continue;
    ElementColorsDescription& d = out->emplace();
    d.where = x->where();
    if (x->is_object()) {
      d.is_map = true;
      each(*x, [&, key = key, element = element](const JsonValue& m) {
        const std::string index(m.key());
        if (!is_decimal_index(index))
          throw InputError(m.key_where(),
                           "\"" + std::string(key) + "\" has the key \"" + printable(index) +
                               "\"; expected " + element +
                               " indices as keys, written in decimal (\"0\", \"12\": no sign, no "
                               "leading zero)");
        const Located<SrgbColor> c = color(m);
        d.indices.push_back({index, m.key_where()});
        d.colors.push_back(c);
      });
      continue;
    }
    attempt(*x, [&, element = element] {
      x->as_array(std::string("a list of colours [\"#rrggbb\", …], one per ") + element +
                  ", or a map {\"<" + element + " index>\": \"#rrggbb\", …}");
      each(*x, [&](const JsonValue& e) { d.colors.push_back(color(e)); });
    });
  }
}

// A "mesh" shape's lists, each read into a NumberTable (16 bytes a number, number_table.h).
void mesh_lists(const JsonValue& v, ShapeDescription& s) {
  const std::string vertices = "a list of vertices [[x, y, …], …]";
  const std::string row = "a row of numbers (in " + vertices + ")";
  if (const auto x = v.member("vertices")) {
    attempt(*x, [&] {
      if (!x->is_array() || x->size() == 0 || !(*x)[0].is_array()) x->wrong_type(vertices);
      s.vertices = number_table({vertices, row, "a number (in " + row + ")"})(*x);
    });
  }
  const std::string index = "a vertex index, an integer ≥ 0";
  read(v, "edges", s.edges,
       number_table({"a list of edges [[a, b], …] (0-based vertex indices)",
                     "an edge [a, b] of two vertex indices", index, 2, 2, true}));
  read(v, "faces", s.faces,
       number_table({"a list of faces [[a, b, c, …], …] (0-based vertex indices)",
                     "a face [a, b, c, …] of at least three vertex indices in cyclic order", index,
                     3, static_cast<std::size_t>(-1), true}));
}

ShapeDescription shape(const JsonValue& v) {
  const std::string types = join_names(shape_type_names());
  ShapeDescription s;
  s.where = v.where();
  if (v.is_string()) {  // "shape": "hypercube"
    s.type = shape_type(v, "a shape name");
    if (!is_named_shape(s.type.value)) {
      const std::string name = to_string(s.type.value);
      v.fail("\"shape\": \"" + name +
             "\" needs more than its name; expected an object {\"type\": \"" + name +
             "\", …} with " + parameters_of(s.type.value));
    }
    return s;
  }
  v.as_object("shape", "a shape name (" + types + ") or an object {\"type\": …}");
  // Without its type, nothing else of a shape can be read: the error stops the shape.
  const auto type = v.member("type");
  if (!type) v.fail("this shape has no \"type\"; expected \"type\": one of " + types);
  s.type = shape_type(*type, "a shape type: one of " + types);
  v.as_object("shape " + to_string(s.type.value), "");
  switch (s.type.value) {
    case ShapeType::kOff:
      read(v, "file", s.file, string_value("a file name, relative to the scene file's folder"));
      element_colors(v, s);
      break;
    case ShapeType::kPoints:
      read(v, "file", s.file, string_value("a file name, relative to the scene file's folder"));
      point_columns(v, s);
      break;
    case ShapeType::kMesh:
      mesh_lists(v, s);
      element_colors(v, s);
      break;
    case ShapeType::kGaussian:
      gaussian_shape(v, s);
      return s;  // a Gaussian has no "scale": its size is its covariance
    default:
      break;
  }
  read(v, scene_key::kShapeScale, s.scale);
  return s;
}

StyleDescription style(const JsonValue& v) {
  v.as_object("style", "an object with the style's keys");
  StyleDescription s;
  s.where = v.where();
  read(v, "edge_color", s.edge_color, color);
  read(v, "vertex_color", s.vertex_color, color);
  read(v, scene_key::kOpacity, s.opacity);
  read(v, scene_key::kEdgeWidth, s.edge_width);
  read(v, scene_key::kVertexRadius, s.vertex_radius);
  read(v, scene_key::kDepthCue, s.depth_cue);
  read(v, scene_key::kDepthCueStrength, s.depth_cue_strength);
  read(v, "depth_color", s.depth_color, color);
  read(v, "face_color", s.face_color, color);
  read(v, scene_key::kFaceOpacity, s.face_opacity);
  read(v, scene_key::kCellShrink, s.cell_shrink);
  read(v, scene_key::kHidden, s.hidden);
  read(v, scene_key::kHiddenDash, s.hidden_dash);
  read(v, scene_key::kEdgeDash, s.edge_dash);
  read(v, scene_key::kCull, s.cull);
  read(v, scene_key::kFaceShading, s.face_shading);
  if (const auto x = v.member("cell_colors")) {
    s.cell_colors_where = x->where();
    attempt(*x, [&] {
      x->as_array("a list of colours [\"#rrggbb\", …] (a palette, or one per cell)");
      s.cell_colors.emplace();
      each(*x, [&](const JsonValue& e) { s.cell_colors->push_back(color(e)); });
    });
  }
  if (const auto x = v.member("cells")) {
    s.cells_where = x->where();
    attempt(*x, [&] {
      x->as_array("a list of cell indices [i, …]");
      const auto index = integer("a cell index, an integer ≥ 0");
      s.cells.emplace();
      each(*x, [&](const JsonValue& e) { s.cells->push_back(index(e)); });
    });
  }
  return s;
}

TrailDescription trail(const JsonValue& v) {
  v.as_object("trail", "a trail {\"vertices\": […], …}");
  TrailDescription t;
  t.where = v.where();
  if (const auto vertices = required(v, "vertices",
                                     "this trail has no \"vertices\"; expected \"vertices\": "
                                     "[index, …], the vertices to follow")) {
    t.vertices_where = vertices->where();
    attempt(*vertices, [&] {
      vertices->as_array("a list of vertex indices [i, …]");
      const auto index = integer("a vertex index, an integer ≥ 0");
      each(*vertices, [&](const JsonValue& e) { t.vertices.push_back(index(e)); });
    });
  }
  read(v, "color", t.color, color);
  read(v, scene_key::kDotRadius, t.dot_radius);
  read(v, scene_key::kTrailEvery, t.every);
  read(v, scene_key::kTrailLength, t.length);
  return t;
}

// ---- views: a moving cut, a Schlegel eye
// ---------------------------------------------------------

SliceDescription slice(const JsonValue& v) {
  v.as_object("slice", "a slice {\"normal\": [...], \"offset\": d} or {\"keys\": [...]}");
  SliceDescription s;
  s.where = v.where();
  const auto normal = numbers("the hyperplane's normal [n0, n1, …] with n numbers");
  read(v, "normal", s.normal, normal);
  read(v, scene_key::kSliceOffset, s.offset);
  read(v, "ease", s.ease, ease);
  read(v, scene_key::kSliceThickness, s.thickness);
  read(v, scene_key::kSliceFade, s.fade);
  if (const auto x = v.member("keys")) {
    const std::size_t n =
        x->as_array("a list of slice keys [{\"frame\": …, \"normal\": […], \"offset\": d}, …]");
    s.keys_where = x->where();
    s.keys.emplace();
    for (std::size_t i = 0; i < n; ++i) {
      const JsonValue k = (*x)[i];
      k.as_object("slice key", "a slice key {\"frame\": …, \"normal\": […], \"offset\": d}");
      SliceKeyDescription key{k.where(), {}, {}, {}, {}};
      read_required(k, "frame",
                    "this key has no \"frame\"; expected \"frame\": the frame number of the key",
                    key.frame, number("the key's frame number"));
      read(k, "normal", key.normal, normal);
      read(k, scene_key::kSliceKeyOffset, key.offset);
      read(k, "ease", key.ease, ease);
      s.keys->push_back(std::move(key));
    }
  }
  return s;
}

SchlegelDescription schlegel(const JsonValue& v) {
  v.as_object("schlegel", "a Schlegel view {\"facet\": k}");
  SchlegelDescription s;
  s.where = v.where();
  read_required(v, "facet",
                "this Schlegel view has no \"facet\"; expected \"facet\": the facet's index",
                s.facet, reader_for<Located<long long>>(scene_key::kSchlegelFacet));
  read(v, "object", s.object, string_value("an object's name"));
  return s;
}

// ---- overlay: text and legends (scene/overlay.h) ------------------------------------------------

LabelDescription label(const JsonValue& v) {
  v.as_object("label", "a label {\"vertex\": i, \"text\": \"…\"}");
  LabelDescription l;
  l.where = v.where();
  read_required(v, "vertex", "this label has no \"vertex\"; expected \"vertex\": the vertex index",
                l.vertex, integer("a vertex index, an integer ≥ 0"));
  read_required(v, "text", "this label has no \"text\"; expected \"text\": the label's text",
                l.text, string_value("the label's text, a string"));
  read(v, scene_key::kLabelAnchor, l.anchor);
  read(v, scene_key::kLabelOffset, l.offset);
  read(v, scene_key::kLabelZ, l.z);
  return l;
}

ArrowDescription arrow(const JsonValue& v) {
  v.as_object("arrow", "an arrow {\"from\": […], \"to\": […]}");
  ArrowDescription a;
  a.where = v.where();
  const auto point = numbers("a point [x₀, x₁, …], one coordinate per dimension");
  read(v, "from", a.from, point);
  read(v, "to", a.to, point);
  read(v, "vector", a.vector, point);
  read(v, "color", a.color, color);
  read(v, scene_key::kArrowWidth, a.width);
  read(v, "label", a.label, string_value("the arrow's label, a string"));
  read(v, scene_key::kArrowZ, a.z);
  return a;
}

// The keys every item has: where it sits and its font size.
void placement(const JsonValue& v, OverlayItemDescription& item) {
  read(v, scene_key::kAnchor, item.anchor);
  read(v, scene_key::kOffset, item.offset);
  read(v, scene_key::kItemSize, item.size);
  read(v, scene_key::kItemZ, item.z);
}

enum class ItemKind { kTitle, kCounter, kAxes, kLegend, kColorBar };

// An item: true or false, the title as a string, or an object with the item's keys.
OverlayItemDescription overlay_item(const JsonValue& v, ItemKind kind) {
  static const char* const kSection[] = {"overlay title", "overlay counter", "overlay axes",
                                         "overlay legend", "overlay color bar"};
  OverlayItemDescription item;
  item.where = v.where();
  if (v.is_boolean()) {
    item.on = v.boolean();
    return item;
  }
  if (kind == ItemKind::kTitle && v.is_string()) {
    item.text = Located<std::string>{v.string(), v.where()};
    return item;
  }
  v.as_object(kSection[static_cast<int>(kind)],
              kind == ItemKind::kTitle ? "the title's text, or an object {\"text\": …}"
                                       : "true, false, or an object with the item's keys");
  placement(v, item);
  switch (kind) {
    case ItemKind::kTitle:
      read_required(v, "text", "this title has no \"text\"; expected \"text\": the title",
                    item.text, string_value("the title's text, a string"));
      break;
    case ItemKind::kCounter:
      read(v, "format", item.format,
           string_value("a counter format, text with {frame}, {frames} or {time}"));
      break;
    case ItemKind::kAxes:
      read(v, scene_key::kAxesLength, item.length);
      read(v, "object", item.object, string_value("an object's name"));
      if (const auto x = v.member("names")) {
        item.names_where = x->where();
        attempt(*x, [&] {
          x->as_array("a list of axis names [\"x\", \"y\", …], one per axis");
          const auto name = string_value("an axis name, a string");
          item.names.emplace();
          each(*x, [&](const JsonValue& e) { item.names->push_back(name(e)); });
        });
      }
      break;
    case ItemKind::kLegend:
      string_list(v, "order", "a list of legend entries [\"name\", …]", item.order,
                  item.order_where);
      read(v, scene_key::kLegendPosition, item.position);
      read(v, scene_key::kLegendColumns, item.columns);
      break;
    case ItemKind::kColorBar:
      read(v, scene_key::kColorBarLength, item.length);
      read(v, "object", item.object, string_value("an object's name"));
      read(v, "label", item.label, string_value("the colour bar's label, a string"));
      break;
  }
  return item;
}

OverlayDescription overlay(const JsonValue& v) {
  v.as_object("overlay", "an object {\"title\": …, \"counter\": …, …}");
  OverlayDescription o;
  o.where = v.where();
  read(v, scene_key::kFontSize, o.font_size);
  read(v, scene_key::kOverlayMargin, o.margin);
  read(v, "color", o.color, color);
  read(v, scene_key::kLabelPlacement, o.label_placement);
  read(v, scene_key::kLatex, o.latex);
  read(v, "latex_preamble", o.latex_preamble,
       string_value("LaTeX preamble lines (\\usepackage{…}), a string"));
  read(v, "font", o.font, string_value("a font family, e.g. \"DejaVu Serif\""));
  const auto item = [&](const char* key, std::optional<OverlayItemDescription>& out,
                        ItemKind kind) {
    read(v, key, out, [kind](const JsonValue& x) { return overlay_item(x, kind); });
  };
  item("title", o.title, ItemKind::kTitle);
  item("counter", o.counter, ItemKind::kCounter);
  item("axes", o.axes, ItemKind::kAxes);
  item("legend", o.legend, ItemKind::kLegend);
  item("color_bar", o.color_bar, ItemKind::kColorBar);
  return o;
}

ObjectDescription object(const JsonValue& v) {
  v.as_object("object", "an object {\"shape\": …}");
  ObjectDescription o;
  o.where = v.where();
  read(v, "name", o.name, string_value("the object's name, a string"));
  read_required(v, "shape",
                "this object has no \"shape\"; expected \"shape\": one of " +
                    join_names(shape_type_names()) + ", or {\"type\": …}",
                o.shape, shape);
  read(v, "style", o.style, style);
  if (const auto x = v.member("trails")) {
    attempt(*x, [&] {
      x->as_array("a list of trails [{\"vertices\": […]}, …]");
      each(*x, [&](const JsonValue& e) { o.trails.push_back(trail(e)); });
    });
  }
  read(v, "keys", o.keys, keys);
  read(v, scene_key::kObjectInterpolation, o.interpolation);
  motion_defaults(v, o.ease, o.spin);
  read(v, "tour", o.tour, tour);
  read(v, "slice", o.slice, slice);
  if (const auto x = v.member("labels")) {
    o.labels_where = x->where();
    attempt(*x, [&] {
      x->as_array("a list of labels [{\"vertex\": i, \"text\": \"…\"}, …]");
      each(*x, [&](const JsonValue& e) { o.labels.push_back(label(e)); });
    });
  }
  if (const auto x = v.member("arrows")) {
    attempt(*x, [&] {
      x->as_array("a list of arrows [{\"from\": […], \"to\": […]}, …]");
      each(*x, [&](const JsonValue& e) { o.arrows.push_back(arrow(e)); });
    });
  }
  return o;
}

AnimationDescription animation(const JsonValue& v) {
  v.as_object("animation", "an object {\"frames\": …, \"fps\": …}");
  AnimationDescription a{v.where(), {}, {}, {}};
  read(v, scene_key::kFrames, a.frames);
  read(v, scene_key::kFps, a.fps);
  read(v, scene_key::kLoop, a.loop);
  return a;
}

ImageDescription image(const JsonValue& v) {
  v.as_object("image", "an object {\"width\": …, \"height\": …}");
  ImageDescription im;
  im.where = v.where();
  read(v, scene_key::kWidth, im.width);
  read(v, scene_key::kHeight, im.height);
  read(v, "background", im.background, color);
  read(v, scene_key::kBackgroundAlpha, im.background_alpha);
  read(v, scene_key::kAntialias, im.antialias);
  return im;
}

CameraDescription camera(const JsonValue& v) {
  v.as_object("camera", "an object with the camera's keys");
  CameraDescription c;
  c.where = v.where();
  read(v, scene_key::kProjection, c.projection);
  if (const auto x = v.member(scene_key::kFocalLength.name))
    per_step(*x, c.focal_length, c.focal_length_single, scene_key::kFocalLength);
  if (const auto x = v.member(scene_key::kEyeDistance.name))
    per_step(*x, c.eye_distance, c.eye_distance_single, scene_key::kEyeDistance);
  // "fit" (the default) frames the whole animation; a number is an explicit scale.
  if (const auto x = v.member(scene_key::kCameraScale.name);
      x && !(x->is_string() && x->string() == "fit"))
    c.scale = reader_for<Located<double>>(scene_key::kCameraScale)(*x);
  read(v, scene_key::kCameraMargin, c.margin);
  read(v, "keys", c.keys, keys);
  read(v, scene_key::kCameraInterpolation, c.interpolation);
  motion_defaults(v, c.ease, c.spin);
  read(v, "schlegel", c.schlegel, schlegel);
  return c;
}

SceneDescription scene(const JsonValue& root) {
  root.as_object("scene", "an object {\"dim\": …, \"objects\": […]}");
  SceneDescription d;
  d.where = root.where();
  if (const auto v = root.member("$schema"))
    attempt(*v, [&] { v->as_string("the schema's path or URL, a string"); });
  read(root, "name", d.name, string_value("the scene's name, a string"));
  const SceneKey& dim = scene_key::kDim;
  read_required(root, dim.name,
                "the scene has no \"dim\"; expected \"dim\": n, the number of dimensions (" +
                    number_text(dim.low->value) + " … " + number_text(dim.high->value) + ")",
                d.dim, reader_for<Located<long long>>(dim));
  read(root, "animation", d.animation, animation);
  read(root, "image", d.image, image);
  read(root, "camera", d.camera, camera);
  read(root, "overlay", d.overlay, overlay);
  const auto objects =
      required(root, "objects",
               "the scene has no \"objects\"; expected \"objects\": [ { \"shape\": … }, … ]");
  if (!objects) return d;
  d.objects_where = objects->where();
  attempt(*objects, [&] {
    if (!objects->is_array() || objects->size() == 0)
      objects->wrong_type("a non-empty array of objects");
    each(*objects, [&](const JsonValue& e) { d.objects.push_back(object(e)); });
  });
  return d;
}

}  // namespace

namespace {

// The heap a SourceLocation holds beyond its own size (strings past the short-string buffer).
double heap_bytes(const SourceLocation& where) {
  const auto heap = [](const std::string& t) { return t.size() > 15 ? t.capacity() + 1.0 : 0.0; };
  return heap(where.file) + heap(where.json_path);
}
template <class T>
double located_bytes(const std::vector<Located<T>>& list) {
  double bytes = static_cast<double>(list.capacity() * sizeof(Located<T>));
  for (const Located<T>& x : list) bytes += heap_bytes(x.where);
  return bytes;
}

// The description's lists that grow with the file: the mesh tables, and the lists of one value
// per element (colours, trail vertices), a SourceLocation each.
double list_bytes(const SceneDescription& d) {
  double bytes = 0;
  for (const ObjectDescription& o : d.objects) {
    for (const auto* t : {&o.shape.vertices, &o.shape.edges, &o.shape.faces})
      if (*t) bytes += (*t)->memory_bytes();
    for (const auto* c : {&o.shape.per_vertex_colors, &o.shape.per_edge_colors})
      if (*c) bytes += located_bytes((*c)->colors) + located_bytes((*c)->indices);
    if (o.style && o.style->cell_colors) bytes += located_bytes(*o.style->cell_colors);
    for (const TrailDescription& t : o.trails) bytes += located_bytes(t.vertices);
  }
  return bytes;
}

}  // namespace

SceneDescription parse_scene(const std::string& text, const std::string& file,
                             const std::string& directory) {
  const JsonDocument document = JsonDocument::parse(text, file, "the scene");
  SceneDescription d = scene(document.root());
  document.report_unused();
  d.read_bytes = static_cast<double>(text.size()) + document.memory_bytes() + list_bytes(d);
  d.file = file;
  d.directory = directory;
  return d;
}

SceneDescription parse_scene_file(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, "scene file", {}, kMaxSceneFileBytes);
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parse_scene(text, path.string(), dir.string());
}

std::map<std::string, std::vector<std::string>> scene_keys_read(const std::string& text) {
  const JsonDocument document = JsonDocument::parse(text, "<scene>", "the scene");
  scene(document.root());
  return document.keys_asked();
}

}  // namespace ndr
