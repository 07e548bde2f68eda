// viewer_data: a built scene as the HTML viewer's data (viewer_data.h).
#include <ndrender/core/srgb.h>
#include <ndrender/export/face_drawing.h>
#include <ndrender/export/json_object.h>
#include <ndrender/export/viewer_blob.h>
#include <ndrender/export/viewer_data.h>
#include <ndrender/export/viewer_motion.h>
#include <ndrender/export/viewer_overlay.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace ndr {
namespace {

using json = nlohmann::ordered_json;

// A colour component rounded to 7 decimals: as exact as 8-bit output needs, and short in JSON.
double short_value(double v) { return std::round(v * 1e7) / 1e7; }

json color_json(const LinearRgb& c) {
  return std::vector<double>{short_value(c.r), short_value(c.g), short_value(c.b)};
}

// Colours per element: {"palette": [linear colours], "index": u8} for at most 256 distinct
// colours, else {"srgb": 3 bytes per element}; null when there are none.
json color_list(const std::vector<LinearRgb>& colors, ViewerBlob& blob) {
  if (colors.empty()) return nullptr;
  std::map<std::array<float, 3>, std::uint8_t> index_of;
  json palette = json::array();
  std::vector<std::uint8_t> index;
  index.reserve(colors.size());
  for (const LinearRgb& c : colors) {
    const auto [it, added] =
        index_of.try_emplace({c.r, c.g, c.b}, static_cast<std::uint8_t>(index_of.size()));
    if (added) palette.push_back(color_json(c));
    if (index_of.size() > 256) break;
    index.push_back(it->second);
  }
  if (index_of.size() <= 256)
    return json_object({{"palette", palette}, {"index", blob.add(index)}});
  std::vector<std::uint8_t> srgb;
  srgb.reserve(3 * colors.size());
  for (const LinearRgb& c : colors) {
    for (const float v : {c.r, c.g, c.b})
      srgb.push_back(static_cast<std::uint8_t>(std::lround(255.0f * srgb_encode(v))));
  }
  return json_object({{"srgb", blob.add(srgb)}});
}

// n-D points (columns): float32, or 16-bit per coordinate over its range for large sets.
json points_json(const Eigen::MatrixXd& p, ViewerBlob& blob) {
  const Eigen::Index n = p.rows(), count = p.cols();
  if (count <= kViewerQuantizeAbove) {
    std::vector<float> values(static_cast<std::size_t>(p.size()));
    for (Eigen::Index j = 0; j < count; ++j)
      for (Eigen::Index i = 0; i < n; ++i) values[j * n + i] = static_cast<float>(p(i, j));
    return json_object({{"count", count}, {"f32", blob.add(values)}});
  }
  const Eigen::VectorXd low = p.rowwise().minCoeff(), high = p.rowwise().maxCoeff();
  const Eigen::VectorXd step = (high - low) / 65535.0;
  std::vector<std::uint16_t> values(static_cast<std::size_t>(p.size()));
  for (Eigen::Index j = 0; j < count; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double q = step(i) > 0 ? (p(i, j) - low(i)) / step(i) : 0.0;
      values[j * n + i] = static_cast<std::uint16_t>(std::clamp(std::lround(q), 0L, 65535L));
    }
  }
  return json_object({{"count", count},
                      {"u16", blob.add(values)},
                      {"low", std::vector<double>(low.data(), low.data() + n)},
                      {"step", std::vector<double>(step.data(), step.data() + n)}});
}

// Indices into `points` points: 16-bit when they fit, else 32-bit.
json indices_json(const std::vector<std::uint32_t>& index, Eigen::Index points, ViewerBlob& blob) {
  if (points <= 65536) {
    return json_object({{"u16", blob.add(std::vector<std::uint16_t>(index.begin(), index.end()))}});
  }
  return json_object({{"u32", blob.add(index)}});
}

const char* depth_cue_name(DepthCue cue) {
  switch (cue) {
    case DepthCue::kNone:
      return "none";
    case DepthCue::kFade:
      return "fade";
    case DepthCue::kHue:
      return "hue";
  }
  return "none";
}

json style_json(const SceneObject& o) {
  const ObjectStyle& s = o.style;
  return json_object({{"edge_color", color_json(s.edge_color)},
                      {"vertex_color", color_json(s.vertex_color)},
                      {"opacity", short_value(s.opacity)},
                      {"edge_width", short_value(s.edge_width_px)},
                      {"vertex_radius", short_value(s.vertex_radius_px)},
                      {"dots", o.draws_dots()},
                      {"depth_cue", depth_cue_name(s.depth_cue)},
                      {"depth_cue_strength", short_value(s.depth_cue_strength)},
                      {"depth_color", color_json(s.depth_color)},
                      {"face_color", color_json(s.face_color)}});
}

json faces_json(const SceneObject& o, ViewerBlob& blob) {
  if (!o.draws_faces()) return nullptr;
  const FaceDrawing d = face_drawing(o);
  if (d.empty()) return nullptr;
  std::vector<std::uint32_t> corners;
  corners.reserve(3 * d.triangles.size());
  for (const Triangle& t : d.triangles) corners.insert(corners.end(), t.begin(), t.end());
  return json_object({{"points", points_json(d.points, blob)},
                      {"colors", color_list(d.colors, blob)},
                      {"triangles", indices_json(corners, d.points.cols(), blob)},
                      {"opacity", short_value(o.style.face_opacity)}});
}

json trails_json(const SceneObject& o) {
  json out = json::array();
  for (const Trail& t : o.trails) {
    out.push_back(json_object({{"vertices", t.vertices},
                               {"color", color_json(t.color)},
                               {"radius", short_value(t.dot_radius_px)},
                               {"every", t.step()},
                               {"length", t.length}}));
  }
  return out;
}

// A Gaussian's template map per frame: linear n×n (row-major) then the offset μ, float64.
json gaussian_json(const SceneObject& o, int n, int first, int last, ViewerBlob& blob) {
  std::vector<double> maps;
  for (int f = first; f <= last; ++f) {
    const GaussianFrame g = o.gaussian->frame_at(f);
    const Eigen::MatrixXd linear = g.axes * (o.gaussian_scale * g.axis_lengths).asDiagonal();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) maps.push_back(linear(i, j));
    maps.insert(maps.end(), g.mean.data(), g.mean.data() + n);
  }
  return json_object({{"first", first}, {"count", last - first + 1}, {"maps", blob.add(maps)}});
}

json object_json(const SceneObject& o, int n, int bake_first, int last, ViewerBlob& blob) {
  std::vector<std::uint32_t> edges;
  edges.reserve(2 * o.mesh.edges.size());
  for (const Edge& e : o.mesh.edges) edges.insert(edges.end(), e.begin(), e.end());
  std::vector<std::uint16_t> radii;
  for (const float r : o.vertex_radii_px)
    radii.push_back(static_cast<std::uint16_t>(std::lround(r / SceneObject::kVertexRadiusStep)));
  json labels = json::array();
  for (const VertexLabel& l : o.labels)
    labels.push_back(json_object({{"vertex", l.vertex}, {"text", l.text}}));
  json out = json_object({{"name", o.name},
                          {"vertices", points_json(o.mesh.vertices, blob)},
                          {"edges", indices_json(edges, o.mesh.vertices.cols(), blob)},
                          {"edge_count", o.mesh.edges.size()},
                          {"style", style_json(o)},
                          {"faces", faces_json(o, blob)},
                          {"vertex_colors", color_list(o.vertex_colors, blob)},
                          {"edge_colors", color_list(o.edge_colors, blob)},
                          {"trails", trails_json(o)},
                          {"labels", labels},
                          {"motion", viewer_path(o.motion, n, bake_first, last, blob)}});
  if (!radii.empty())
    out["vertex_radii"] =
        json_object({{"step", SceneObject::kVertexRadiusStep}, {"u16", blob.add(radii)}});
  if (o.gaussian) out["gaussian"] = gaussian_json(o, n, bake_first, last, blob);
  return out;
}

json camera_json(const Scene& scene, int bake_first, int last, ViewerBlob& blob) {
  const ProjectionChain chain(scene.camera, scene.dim);
  const Framing framing = fit_framing(scene, chain);
  json steps = json::array();
  for (int s = 0; s < chain.step_count(); ++s)
    steps.push_back(
        std::vector<double>{chain.focal_length(s), chain.eye_distance(s), chain.near_distance(s)});
  return json_object(
      {{"projection",
        chain.kind() == ProjectionKind::kPerspective ? "perspective" : "orthographic"},
       {"steps", steps},
       {"framing",
        json_object({{"scale", framing.scale},
                     {"centre", std::vector<double>{framing.centre.x(), framing.centre.y()}},
                     {"depth_near", framing.depth_near},
                     {"depth_far", framing.depth_far}})},
       {"motion", viewer_path(scene.camera.motion, scene.dim, bake_first, last, blob)}});
}

// The first frame whose pose the page needs: the selection's, or an older trail dot's.
int first_needed_frame(const Scene& scene, int first) {
  int needed = first;
  for (const SceneObject& o : scene.objects)
    for (const Trail& t : o.trails) needed = std::min(needed, t.oldest_shown(first));
  return std::max(0, needed);
}

}  // namespace

json viewer_data(const Scene& scene, const FrameRange& frames, ViewerBlob& blob) {
  const int bake_first = first_needed_frame(scene, frames.first);
  json objects = json::array();
  for (const SceneObject& o : scene.objects)
    objects.push_back(object_json(o, scene.dim, bake_first, frames.last, blob));
  const ImageSettings& im = scene.image;
  return json_object({{"version", 1},
                      {"name", scene.name},
                      {"dim", scene.dim},
                      {"frames", json_object({{"first", frames.first},
                                              {"last", frames.last},
                                              {"count", scene.animation.frame_count},
                                              {"fps", scene.animation.fps},
                                              {"loop", scene.animation.loop}})},
                      {"image", json_object({{"width", im.width},
                                             {"height", im.height},
                                             {"background", color_json(im.background)},
                                             {"background_alpha", short_value(im.background_alpha)},
                                             {"antialias", im.antialias}})},
                      {"camera", camera_json(scene, bake_first, frames.last, blob)},
                      {"objects", objects},
                      {"overlay", viewer_overlay(scene)}});
}

}  // namespace ndr
