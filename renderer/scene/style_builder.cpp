#include <ndrender/core/json_reader.h>
#include <ndrender/scene/faces_and_cells.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/style_builder.h>

namespace ndr {
namespace {

// The file's colours, each element without one in the style's colour; none when the file has
// none (the style's colour for every element).
std::vector<LinearRgb> file_colors(const std::vector<std::optional<OffColor>>& colors,
                                   const LinearRgb& style_color) {
  std::vector<LinearRgb> out;
  out.reserve(colors.size());
  for (const std::optional<OffColor>& c : colors)
    out.push_back(c ? linear_from_srgb({c->r, c->g, c->b}) : style_color);
  return out;
}

struct ElementKind {
  const char* key;
  const char* element;   // "vertex"
  const char* elements;  // "vertices"
};

// A map's key: a decimal element index below `count`.
std::size_t element_index(const Located<std::string>& index, std::size_t count,
                          const ElementKind& kind) {
  const std::string key = kind.key, element = kind.element, elements = kind.elements;
  // At most 18 digits fit in an unsigned long long; more are out of range anyway.
  const unsigned long long k =
      index.value.size() > 18 ? ~0ull : std::stoull(index.value);  // decimal (parser)
  if (k >= count)
    fail(index.where, "\"" + key + "\" has the key \"" + printable(index.value) + "\"; expected " +
                          (count == 0 ? "no keys"
                                      : (element == "edge" ? "an " : "a ") + element +
                                            " index 0 … " + std::to_string(count - 1)) +
                          " (the object has " + std::to_string(count) + " " + elements + ")");
  return static_cast<std::size_t>(k);
}

// per_vertex_colors or per_edge_colors over `colors` (the file's, or empty): a list replaces
// them all; a map sets the elements it lists, the others keeping the file's or the style's.
void scene_colors(const ElementColorsDescription& d, std::size_t count, const ElementKind& kind,
                  const LinearRgb& style_color, std::vector<LinearRgb>& colors) {
  if (!d.is_map) {
    if (d.colors.size() != count)
      fail(d.where, "\"" + std::string(kind.key) + "\" has " + std::to_string(d.colors.size()) +
                        " colours; expected one per " + kind.element + " (" +
                        std::to_string(count) +
                        "), or a map {\"<index>\": colour, …} for some of them");
    colors.clear();
    colors.reserve(count);
    for (const Located<SrgbColor>& c : d.colors) colors.push_back(checked_color(c));
    return;
  }
  if (colors.empty()) colors.assign(count, style_color);
  for (std::size_t i = 0; i < d.indices.size(); ++i) {
    const std::size_t k = element_index(d.indices[i], count, kind);
    colors[k] = checked_color(d.colors[i]);
  }
}

// A dash pattern [on, off]: two lengths in the key's range, not both 0.
DashPattern dash_pattern(const NumberList& list, const SceneKey& key) {
  const std::string name = JsonDocument::value_name(list.where);
  if (list.values.size() != 2)
    fail(list.where, name + " has " + std::to_string(list.values.size()) + " numbers; expected " +
                         std::string(key.type_expected));
  const double on = checked(list.values[0], key), off = checked(list.values[1], key);
  if (!(on + off > 0))
    fail(list.where, name + " is [0, 0]; expected a dash or a gap longer than 0 pixels");
  return {static_cast<float>(on), static_cast<float>(off)};
}

}  // namespace

ObjectStyle style(const std::optional<StyleDescription>& sd) {
  ObjectStyle s;
  if (!sd) return s;
  const auto color = [](const Field<SrgbColor>& c, LinearRgb& out) {
    if (c) out = checked_color(*c);
  };
  color(sd->edge_color, s.edge_color);
  color(sd->vertex_color, s.vertex_color);
  color(sd->depth_color, s.depth_color);
  color(sd->face_color, s.face_color);
  s.face_opacity = value_or<float>(sd->face_opacity, scene_key::kFaceOpacity);
  s.opacity = value_or<float>(sd->opacity, scene_key::kOpacity);
  s.edge_width_px = value_or<float>(sd->edge_width, scene_key::kEdgeWidth);
  s.vertex_radius_px = value_or<float>(sd->vertex_radius, scene_key::kVertexRadius);
  s.depth_cue_strength = value_or<float>(sd->depth_cue_strength, scene_key::kDepthCueStrength);
  s.depth_cue = static_cast<DepthCue>(name_index_or(sd->depth_cue, scene_key::kDepthCue));
  s.hidden = static_cast<HiddenLines>(name_index_or(sd->hidden, scene_key::kHidden));
  if (sd->hidden_dash) s.hidden_dash = dash_pattern(*sd->hidden_dash, scene_key::kHiddenDash);
  if (sd->edge_dash) s.edge_dash = dash_pattern(*sd->edge_dash, scene_key::kEdgeDash);
  s.cull = static_cast<Culling>(name_index_or(sd->cull, scene_key::kCull));
  s.face_shading =
      static_cast<FaceShading>(name_index_or(sd->face_shading, scene_key::kFaceShading));
  return s;
}

Trail trail(const TrailDescription& td, Eigen::Index vertex_count) {
  Trail t;
  if (td.vertices.empty())
    fail(td.vertices_where, "\"vertices\" is empty; expected at least one vertex index to follow");
  for (const auto& v : td.vertices) {
    if (v.value < 0 || v.value >= vertex_count)
      fail(v.where, "trail vertex " + std::to_string(v.value) + " is out of range; expected 0 … " +
                        std::to_string(vertex_count - 1) + " (the object has " +
                        std::to_string(vertex_count) + " vertices)");
    t.vertices.push_back(static_cast<std::uint32_t>(v.value));
  }
  if (td.color) t.color = checked_color(*td.color);
  t.dot_radius_px = value_or<float>(td.dot_radius, scene_key::kDotRadius);
  t.every = value_or<int>(td.every, scene_key::kTrailEvery);
  t.length = value_or<int>(td.length, scene_key::kTrailLength);
  return t;
}

void per_element_colors(const ShapeDescription& shape, const ObjectDescription& od,
                        const OffPolytope& file, SceneObject& o) {
  if (draws_cells(od.style)) {
    if (shape.per_vertex_colors || shape.per_edge_colors)
      fail(shape.per_vertex_colors ? shape.per_vertex_colors->where : shape.per_edge_colors->where,
           "colours per vertex or edge cannot colour drawn cells (the shrunk cells replace the "
           "mesh); expected cell_colors instead");
    return;
  }
  // (Only an OFF shape has file colours; a point file's colours from data are set already.)
  if (!file.vertex_colors.empty())
    o.vertex_colors = file_colors(file.vertex_colors, o.style.vertex_color);
  if (!file.edge_colors.empty()) o.edge_colors = file_colors(file.edge_colors, o.style.edge_color);
  // Face colours only for an object that draws its faces (face_opacity > 0), as faces are built
  // and drawn only then.
  if (!file.face_colors.empty() && o.style.face_opacity > 0)
    o.face_colors = file_colors(file.face_colors, o.style.face_color);
  if (shape.per_vertex_colors)
    scene_colors(*shape.per_vertex_colors, static_cast<std::size_t>(o.mesh.vertices.cols()),
                 {"per_vertex_colors", "vertex", "vertices"}, o.style.vertex_color,
                 o.vertex_colors);
  if (shape.per_edge_colors)
    scene_colors(*shape.per_edge_colors, o.mesh.edges.size(), {"per_edge_colors", "edge", "edges"},
                 o.style.edge_color, o.edge_colors);
}

}  // namespace ndr
