#include <ndrender/core/error.h>
#include <ndrender/projection/arc_curve.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/fragment_compositor.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace ndr {

namespace {
StrokeEnd stroke_end(const PixelPoint& p, const Rgba& color) {
  return {p.x, p.y, color, static_cast<float>(p.depth)};
}
}  // namespace

DrawItems::DrawItems(const Scene& scene, const FramingOptions& framing_options, bool order_free,
                     bool dots_in_tiles)
    : scene_(scene),
      chain_(scene.camera, scene.dim),
      framing_(fit_framing(scene, chain_, framing_options)),
      trails_(scene, chain_, framing_),
      order_free_(order_free),
      dots_in_tiles_(dots_in_tiles) {
  points_only_ = std::all_of(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) {
    return o.mesh.edges.empty() && o.mesh.faces.empty();
  });
  const int quality = scene.image.antialias;
  std::uint64_t items = 0;
  for (const SceneObject& object : scene.objects) {
    // Edges and dots anti-alias as viewers do (stroke_tone.h); trail dots stay linear.
    const StrokeTone edge_tone = stroke_tone(object.style.edge_color, object.style, scene.image);
    const StrokeTone dot_tone = stroke_tone(object.style.vertex_color, object.style, scene.image);
    ObjectProfiles p{CoverageProfile(0.5f * object.style.edge_width_px, quality, edge_tone),
                     CoverageProfile(object.style.vertex_radius_px, quality, dot_tone),
                     {},
                     {},
                     {}};
    for (const Trail& trail : object.trails) p.trails.emplace_back(trail.dot_radius_px, quality);
    if (object.style.depth_cue != DepthCue::kNone) {
      // The tone follows the cue: one profile per depth level (stroke_tone.h).
      for (int level = 0; level < kToneLevels; ++level) {
        const float f = tone_level_depth(level);
        if (!edge_tone.identity())
          p.edge_levels.emplace_back(
              0.5f * object.style.edge_width_px, quality,
              stroke_tone_at(object.style.edge_color, object.style, scene.image, f));
        if (!dot_tone.identity())
          p.vertex_levels.emplace_back(
              object.style.vertex_radius_px, quality,
              stroke_tone_at(object.style.vertex_color, object.style, scene.image, f));
      }
    }
    if (!object.vertex_radii_px.empty()) {
      // Radii come in steps of kVertexRadiusStep up to 64 px: at most 257 profiles.
      std::map<long, std::uint16_t> index_of_step;
      p.vertex_size_of.reserve(object.vertex_radii_px.size());
      for (const float r : object.vertex_radii_px) {
        const long step = std::lround(r / SceneObject::kVertexRadiusStep);
        auto [it, added] =
            index_of_step.try_emplace(step, static_cast<std::uint16_t>(p.vertex_sizes.size()));
        if (added) p.vertex_sizes.emplace_back(r, quality, dot_tone);
        p.vertex_size_of.push_back(it->second);
      }
    }
    profiles_.push_back(std::move(p));
    item_offsets_.push_back(static_cast<std::uint32_t>(items));
    capacity_.push_back(drawn_capacity(object));
    items += capacity_.back().edges + static_cast<std::uint64_t>(capacity_.back().vertices);
  }
  drawable_first_.push_back(0);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    drawable_first_.push_back(drawable_first_.back() + capacity_[o].edges +
                              (scene.objects[o].draws_dots() ? capacity_[o].vertices : 0));
  }
  if (items > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError(
        "scene '" + scene.name + "': " + std::to_string(items) +
        " edges and vertices are more than one frame can draw (the limit is 2^32 − 1)");
  }
  item_offsets_.push_back(static_cast<std::uint32_t>(items));
  culling_.resize(scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const ObjectStyle& style = scene.objects[o].style;
    if (style.cull == Culling::kBack) culling_[o] = FacetCulling(scene.objects[o].mesh, scene.dim);
    always_sorted_ = always_sorted_ || style.cull == Culling::kBack || style.edge_dash.dashed() ||
                     style.hidden != HiddenLines::kShow;
  }
  if (drawable_first_.back() > kDealLimit) {
    deal_blocks_ = drawable_first_.back() / kDealBlock;
    deal_step_ = std::max<std::size_t>(1, deal_blocks_ / (kDealLimit / kDealBlock));
    while (std::gcd(deal_step_, deal_blocks_) != 1) ++deal_step_;
  }
}

Rgba DrawItems::background() const {
  const ImageSettings& im = scene_.image;
  return premultiplied(im.background, std::clamp(im.background_alpha, 0.0f, 1.0f));
}

void DrawItems::build(int frame, DrawList& list, DrawOrder order, int threads,
                      Dashes dashes) const {
  list.items = this;
  // Times are in frames.
  list.geometry.compute(scene_, chain_, framing_, frame, threads,
                        order == DrawOrder::kAny && dots_in_tiles_ && points_only_);
  list.dash_patterns = dashes == Dashes::kPatterns;
  if (list.culling_from != this) list.culling = culling_, list.culling_from = this;
  list.shades.resize(scene_.objects.size());
  for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
    const SceneObject& object = scene_.objects[o];
    const int i = static_cast<int>(o);
    const AffineMap& map = list.geometry.view_from_object(i);
    // Culling reads the whole object's facets: a sliced object's section is not culled.
    if (culled(list, i)) list.culling[o].update(map, chain_);
    list.shades[o] = {};
    if (object.style.face_shading != FaceShading::kNone && object.draws_faces())
      shade_faces(list.geometry.mesh(i), map, chain_,
                  object.style.face_shading == FaceShading::kSmooth, list.shades[o],
                  list.shade_scratch);
  }
  collect_curves(list);
  collect_faces(list);
  const double bias =
      FragmentCompositor::kStrokeDepthBias * (framing_.depth_far - framing_.depth_near);
  list.occlusion.build(list.faces, list.face_sides, scene_.image.width, scene_.image.height,
                       std::max(0.0, bias));
  const bool sort =
      order == DrawOrder::kDepth || !order_free_ || !list.faces.empty() || always_sorted_;
  list.dots_unsorted = sort && order == DrawOrder::kAny && dots_in_tiles_ && dots_only(list);
  collect_draw_order(list, sort && !list.dots_unsorted);
  collect_trail_dots(frame, list);
}

DashPattern DrawItems::dash(const EdgePiece& piece) const {
  const ObjectStyle& style = scene_.objects[object_of(piece.item)].style;
  if (!piece.hidden) return style.edge_dash;
  return style.hidden == HiddenLines::kDashed ? style.hidden_dash : DashPattern{};
}

std::span<const float> DrawItems::face_shades(const DrawList& list, int o, std::size_t face) const {
  const SceneObject& object = scene_.objects[o];
  const FaceShades& shades = list.shades[o];
  if (object.style.face_shading == FaceShading::kNone || shades.flat.empty()) return {};
  const auto corners = list.geometry.mesh(o).faces[face];
  const auto vertices = list.geometry.vertices(o);
  const bool whole = std::all_of(corners.begin(), corners.end(),
                                 [&](std::uint32_t v) { return vertices[v].visible; });
  if (!shades.corners.empty() && whole)  // smooth, and not clipped at a near plane
    return {shades.corners.data() + list.geometry.mesh(o).faces.start[face], corners.size()};
  return {shades.flat.data() + face, 1};
}

bool DrawItems::culled(const DrawList& list, int o) const {
  return list.culling[o].facet_count() > 0 && !list.geometry.sectioned(o);
}

bool DrawItems::in_pieces(const DrawList& list, int o) const {
  const ObjectStyle& style = scene_.objects[o].style;
  return style.edge_dash.dashed() ||
         (style.hidden != HiddenLines::kShow && !list.occlusion.empty());
}

bool DrawItems::dots_only(const DrawList& list) const {
  if (!list.faces.empty() || !list.curves.empty() || always_sorted_) return false;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    if (!list.geometry.mesh(o).edges.empty() || culled(list, o)) return false;
  }
  return true;
}

void DrawItems::collect_faces(DrawList& list) const {
  list.faces.clear();
  list.face_order.clear();
  list.face_sides.clear();
  std::uint32_t order = 0;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    const std::size_t count = list.geometry.mesh(o).faces.size();
    if (!(object.style.face_opacity > 0) || count == 0) continue;
    const bool own_colors = !object.face_colors.empty() && !list.geometry.sectioned(o);
    ObjectStyle style = object.style;
    style.opacity =
        std::clamp(style.opacity, 0.0f, 1.0f) * std::clamp(style.face_opacity, 0.0f, 1.0f);
    Rgba near_color = depth_cued_color(style.face_color, style, 0.0f);
    Rgba far_color = depth_cued_color(style.face_color, style, 1.0f);
    const FacetCulling& culling = list.culling[o];
    const bool culled_faces = culled(list, o);
    for (std::size_t f = 0; f < count; ++f, ++order) {
      if (culled_faces && !culling.face_drawn(f)) continue;
      if (own_colors) {
        near_color = depth_cued_color(object.face_colors[f], style, 0.0f);
        far_color = depth_cued_color(object.face_colors[f], style, 1.0f);
      }
      list.geometry.face(scene_, chain_, framing_, o, f, list.polygon_scratch, list.polygon_view,
                         list.polygon_image, list.polygon);
      const auto face =
          prepare_face(list.polygon, scene_.image.width, scene_.image.height, framing_, near_color,
                       far_color, list.face_sides, face_shades(list, o, f));
      if (!face) continue;
      list.faces.push_back(*face);
      list.face_order.push_back(order);
    }
  }
}

void DrawItems::collect_curves(DrawList& list) const {
  list.curves.clear();
  if (!chain_.stereographic()) return;
  const FrameGeometry& geometry = list.geometry;
  Eigen::VectorXd a(scene_.dim), b(scene_.dim);
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const WireMesh& mesh = geometry.mesh(o);
    const AffineMap& map = geometry.view_from_object(o);
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
      a.noalias() = map.linear * mesh.vertices.col(mesh.edges[e][0]) + map.offset;
      b.noalias() = map.linear * mesh.vertices.col(mesh.edges[e][1]) + map.offset;
      list.curve_scratch.clear();
      arc_pieces(chain_, framing_, a, b, ArcOptions{}, list.scratch, list.curve_scratch);
      for (const PixelSegment& piece : list.curve_scratch)
        list.curves.push_back(
            {piece, static_cast<std::uint32_t>(o), static_cast<std::uint32_t>(e)});
    }
  }
  if (item_offsets_.back() + list.curves.size() > std::numeric_limits<std::uint32_t>::max())
    throw InputError("scene '" + scene_.name + "': " + std::to_string(list.curves.size()) +
                     " pieces of curve are more than one frame can draw (the limit is 2^32 − 1 "
                     "items)");
}

void DrawItems::collect_draw_order(DrawList& list, bool sort) const {
  auto& order = list.draw_order;
  order.clear();
  list.pieces.clear();
  // In scene order the list is implicit (draw_item): items with nothing in front of the eyes
  // are left out when they are drawn (item_stroke).
  list.scene_order = !sort;
  if (!sort) return;
  const FrameGeometry& geometry = list.geometry;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    const std::uint32_t first = item_offsets_[o];
    const FacetCulling& culling = list.culling[o];
    const bool culled = this->culled(list, o);
    const bool pieces = in_pieces(list, o);
    const bool hidden_dots = object.style.hidden != HiddenLines::kShow && !list.occlusion.empty();
    // Under a stereographic camera the edges are drawn as curves (collect_curves).
    const std::size_t edges = chain_.stereographic() ? 0 : geometry.mesh(o).edges.size();
    for (std::size_t e = 0; e < edges; ++e) {
      if (culled && !culling.edge_drawn(e)) continue;
      const auto s = geometry.edge(scene_, chain_, framing_, o, e, list.scratch);
      if (!s) continue;
      if (pieces) {
        collect_edge_pieces(list, o, e, *s);
      } else {
        order.emplace_back(static_cast<float>(0.5 * (s->a.depth + s->b.depth)),
                           first + static_cast<std::uint32_t>(e));
      }
    }
    if (object.draws_dots()) {
      const auto vertices = geometry.vertices(o);
      const auto vertex_first = first + static_cast<std::uint32_t>(capacity_[o].edges);
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        if (!vertices[v].visible || (culled && !culling.vertex_drawn(v))) continue;
        if (hidden_dots && list.occlusion.hides(vertices[v].point)) continue;
        order.emplace_back(static_cast<float>(vertices[v].point.depth),
                           vertex_first + static_cast<std::uint32_t>(v));
      }
    }
  }
  // Pieces of curve after the edge pieces (curve_first).
  const std::uint32_t curves = curve_first(list);
  for (std::size_t c = 0; c < list.curves.size(); ++c) {
    const PixelSegment& piece = list.curves[c].segment;
    order.emplace_back(static_cast<float>(0.5 * (piece.a.depth + piece.b.depth)),
                       curves + static_cast<std::uint32_t>(c));
  }
  // Far to near; equal depths in scene order, so the order is a function of the frame alone.
  std::sort(order.begin(), order.end(), [](const auto& p, const auto& q) {
    return p.first > q.first || (p.first == q.first && p.second < q.second);
  });
}

void DrawItems::collect_edge_pieces(DrawList& list, int o, std::size_t e,
                                    const PixelSegment& s) const {
  const ObjectStyle& style = scene_.objects[o].style;
  const EdgePiece whole{s.a, s.b, 0.0f, item_offsets_[o] + static_cast<std::uint32_t>(e), false};
  list.piece_scratch.clear();
  if (style.hidden != HiddenLines::kShow && !list.occlusion.empty()) {
    list.occlusion.hidden_intervals(s.a, s.b, list.hidden_scratch);
    split_at_intervals(whole, list.hidden_scratch, list.piece_scratch);
  } else {
    list.piece_scratch.push_back(whole);
  }
  // Dashes are cut inside the picture grown by the stroke's reach (the rest draws nothing).
  const double reach = profiles_[o].edge.reach() + 1.0;
  const PixelBox clip{-reach, -reach, scene_.image.width + reach, scene_.image.height + reach};
  const std::size_t first = list.pieces.size();
  for (const EdgePiece& piece : list.piece_scratch) {
    if (piece.hidden && style.hidden == HiddenLines::kHide) continue;
    const DashPattern pattern = dash(piece);
    if (pattern.dashed() && !list.dash_patterns)
      append_dashes(piece, pattern, clip, list.pieces);
    else
      list.pieces.push_back(piece);
  }
  if (std::uint64_t(item_count()) + list.pieces.size() > std::numeric_limits<std::uint32_t>::max())
    throw InputError("scene '" + scene_.name +
                     "': its edges' dashes and pieces are more than one "
                     "frame can draw (the limit is 2^32 − 1 items); expected longer dashes");
  for (std::size_t k = first; k < list.pieces.size(); ++k) {
    const EdgePiece& p = list.pieces[k];
    list.draw_order.emplace_back(static_cast<float>(0.5 * (p.a.depth + p.b.depth)),
                                 item_count() + static_cast<std::uint32_t>(k));
  }
}

void DrawItems::collect_trail_dots(int frame, DrawList& list) const {
  list.trail_dots.clear();
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    for (int t = 0; t < static_cast<int>(object.trails.size()); ++t) {
      const Trail& trail = object.trails[t];
      if (trail.dot_radius_px <= 0) continue;
      const Rgba color = premultiplied(trail.color, std::clamp(object.style.opacity, 0.0f, 1.0f));
      trails_.for_each_dot(scene_, o, t, frame, [&](const PixelPoint& p) {
        list.trail_dots.push_back({stroke_end(p, color), &profiles_[o].trails[t]});
      });
    }
  }
}

std::pair<StrokeEnd, StrokeEnd> DrawItems::edge_stroke(const DrawList& list, int o,
                                                       std::size_t local, const PixelPoint& a,
                                                       const PixelPoint& b,
                                                       const CoverageProfile*& profile) const {
  const SceneObject& object = scene_.objects[o];
  const ObjectStyle& style = object.style;
  // A section's edges are not the object's: they take the style's colour.
  const bool own = !object.edge_colors.empty() && !list.geometry.sectioned(o);
  const LinearRgb& color = own ? object.edge_colors[local] : style.edge_color;
  const float fa = framing_.depth_fraction(a.depth), fb = framing_.depth_fraction(b.depth);
  const std::vector<CoverageProfile>& levels = profiles_[o].edge_levels;
  profile = levels.empty() ? &profiles_[o].edge : &levels[tone_level(0.5f * (fa + fb))];
  return {stroke_end(a, depth_cued_color(color, style, fa)),
          stroke_end(b, depth_cued_color(color, style, fb))};
}

std::optional<std::pair<StrokeEnd, StrokeEnd>> DrawItems::item_stroke(
    std::uint32_t item, const DrawList& list, std::vector<double>& scratch,
    const CoverageProfile*& profile) const {
  if (item >= item_count()) {
    const std::size_t k = item - item_count();
    if (k < list.pieces.size()) {  // a piece of an edge
      const EdgePiece& p = list.pieces[k];
      const int o = object_of(p.item);
      return edge_stroke(list, o, p.item - item_offsets_[o], p.a, p.b, profile);
    }
    const CurvePiece& c = list.curves[k - list.pieces.size()];  // a piece of curve
    return edge_stroke(list, static_cast<int>(c.object), c.edge, c.segment.a, c.segment.b, profile);
  }
  // The object owning the item: the last offset ≤ item (few objects, so a short search).
  const int o = object_of(item);
  const std::size_t local = item - item_offsets_[o];
  if (local < capacity_[o].edges) {
    // Beyond this frame's section, or drawn as curves: nothing.
    if (local >= list.geometry.mesh(o).edges.size() || chain_.stereographic()) return std::nullopt;
    const auto s = list.geometry.edge(scene_, chain_, framing_, o, local, scratch);
    if (!s) return std::nullopt;
    return edge_stroke(list, o, local, s->a, s->b, profile);
  }
  const auto dot = vertex_dot(list, o, local - capacity_[o].edges, profile);
  if (!dot) return std::nullopt;
  return std::pair{*dot, *dot};
}

std::optional<StrokeEnd> DrawItems::vertex_dot(const DrawList& list, int o, std::size_t v,
                                               const CoverageProfile*& profile) const {
  std::optional<StrokeEnd> out;
  for_each_vertex_dot(list, o, v, v + 1,
                      [&](std::size_t, const StrokeEnd& dot, const CoverageProfile& p) {
                        out = dot;
                        profile = &p;
                      });
  return out;
}

}  // namespace ndr
