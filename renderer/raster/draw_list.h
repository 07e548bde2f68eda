#pragma once
// DrawList: one frame of the scene as the things to draw, in drawing order, each projected to
// pixels with its colour and its coverage profile:
//
//   trail dots (oldest first)  →  edges and vertex dots (far to near)  ·  faces (with the strokes)
//
// The rasteriser (frame_rasterizer.h), the vector writer (vector/vector_frame_writer.h) and the
// overlay (overlay/overlay_layout.h) all read this one list, so PNG, EXR, SVG and PDF draw the
// same strokes in the same order, and labels sit on the vertices the strokes end at.
//
// DrawItems is what is fixed for the whole animation: the projection chain (eqs. 14-15), the
// framing (one scale and centre for every frame), the trail paths, each object's coverage
// profiles, and the numbering of the draw items (an object's edges, then its vertices).
// DrawItems::build(frame, list) then fills a DrawList, per frame:
//
//   poses at t = frame → view_from_object → image2_from_view → pixel_from_image   (FrameGeometry)
//   → faces, clipped and prepared (face_rasterizer.h) → the drawing order → the trail dots
//
// Drawing order: trails first (the path lies under the object), then every edge and vertex dot of
// every object in one order, farthest first by depth (edge: the mean of its two ends), ties in
// scene order — so nearer strokes are composited over farther ones. The order depends only on the
// frame, never on threads: frames are reproducible bit for bit. When the order does not change
// the picture (DrawOrder::kAny: strokes of one straight colour and no face in the frame,
// stroke_transmittance.h), the list is left in scene order, implicitly (no sort, no storage); a
// list of more than kDealLimit items is then dealt out in blocks (dealt_position), so that every
// part of the list a rasteriser's pass takes spreads over the whole object. A frame of dots only
// (no edge, face or curve: a point cloud) is left in scene order too under DrawOrder::kAny when
// `dots_in_tiles` was given (DrawList::dots_unsorted): the rasteriser sorts each tile's dots
// itself (dot_splats.h), which is the same order restricted to the tile.
//
// Items are projected when they are read (stroke()): only the vertices are stored, so a 20-cube's
// ten million edges cost nothing per frame beyond the mesh itself (frame_geometry.h). Items with
// nothing in front of the eyes are left out of the drawing.
//
// Edges in pieces (edge_pieces.h). An edge that is dashed (edge_dash), split where it passes
// behind faces (hidden lines, hidden_lines.h) or drawn as a curve of short strokes is stored as
// its pieces, each a draw item of its own numbered after the mesh's items (piece k is item
// item_count() + k), sorted among the others by its own mean depth. Each piece carries its phase
// along its edge (EdgePiece::phase), so dashes continue from piece to piece. The rasteriser draws
// each dash as a piece (Dashes::kCut); the vector writer takes the undashed pieces and writes
// their pattern and phase as a dash array (Dashes::kPatterns). A scene with pieces, or with
// culled facets (facet_culling.h: a culled facet's faces, edges and dots are not listed), is
// always sorted.
//
// The views beyond the paper:
//  - A sliced object draws its section (projection/drawn_mesh.h), whose size changes from frame
//    to frame: its items are numbered up to the most it can have (drawn_capacity), and the ones
//    beyond this frame's section are left out like items behind an eye. A section is drawn in
//    the style's colours; a sliced point set's dots fade by their distance from the hyperplane.
//  - Under a stereographic camera every edge is a curve (projection/arc_curve.h): the frame's
//    pieces of curve are items of their own after the edge pieces (`curves`, from curve_first),
//    each a short stroke in its edge's colour, sorted by depth with the rest; the edges
//    themselves are left out, so dashes and hidden lines do not apply to arcs.

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/trail.h>
#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/raster/edge_pieces.h>
#include <ndrender/raster/face_lighting.h>
#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/facet_culling.h>
#include <ndrender/raster/hidden_lines.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/stroke_tone.h>
#include <ndrender/scene/scene.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace ndr {

class DrawItems;

// One trail dot of the frame being drawn.
struct TrailDot {
  StrokeEnd centre;
  const CoverageProfile* profile = nullptr;
};

// One piece of an edge's curve (stereographic camera).
struct CurvePiece {
  PixelSegment segment;
  std::uint32_t object = 0;
  std::uint32_t edge = 0;  // in the object's drawn mesh
};

// One frame's draw list; its storage is reused from frame to frame (one per worker thread).
struct DrawList {
  const DrawItems* items = nullptr;  // the DrawItems that built it
  FrameGeometry geometry;
  // (depth key, item), sorted far → near; empty when `scene_order`.
  std::vector<std::pair<float, std::uint32_t>> draw_order;
  // Every drawable item in scene order (dealt out, see above) instead of draw_order.
  bool scene_order = false;
  // The list is dots only and in scene order, though their order changes the picture: whoever
  // draws it sorts them far to near, ties in scene order (dot_splats.h).
  bool dots_unsorted = false;
  std::vector<TrailDot> trail_dots;  // oldest first
  std::vector<CurvePiece> curves;    // the items after every object's (stereographic camera)
  std::vector<PixelSegment> curve_scratch;
  // Faces ready to fill, with their sides and tie-break order ((object, face) in scene order).
  std::vector<PreparedFace> faces;
  std::vector<std::uint32_t> face_order;
  std::vector<FaceSide> face_sides;
  // Scratch for the projection of edges that cross an eye's near plane (stroke()) and of faces.
  std::vector<double> scratch;
  std::vector<PixelPoint> polygon;
  std::vector<ProjectedPoint> polygon_image;
  std::vector<double> polygon_view, polygon_scratch;
  // The frame's edge pieces (items from DrawItems::item_count() on), and whether their dashes
  // were left as patterns (Dashes::kPatterns) instead of cut into pieces.
  std::vector<EdgePiece> pieces;
  bool dash_patterns = false;
  // Per object: its culled facets (empty for an object without "cull") and its faces' shades.
  std::vector<FacetCulling> culling;
  const DrawItems* culling_from = nullptr;  // the DrawItems `culling` was copied from
  std::vector<FaceShades> shades;
  FaceOcclusion occlusion;  // the frame's faces, for hidden lines
  // Scratch for the pieces and the shades.
  std::vector<EdgePiece> piece_scratch;
  std::vector<std::pair<double, double>> hidden_scratch;
  std::vector<Eigen::Vector3d> shade_scratch;

  // The number of strokes in the drawing order (not counting trail dots), and the item at
  // position `pos` (draw_order's, or in scene order every edge and every vertex with a dot,
  // object by object).
  std::size_t size() const;
  std::uint32_t item(std::size_t pos) const;
  // Position `pos` as a stroke: its ends and its profile; nullopt if nothing of it is in front
  // of the eyes. `scratch`: for edges that cross an eye's near plane (one per thread).
  std::optional<std::pair<StrokeEnd, StrokeEnd>> stroke(std::size_t pos,
                                                        std::vector<double>& scratch,
                                                        const CoverageProfile*& profile) const;
  // The edge piece at position `pos`, or null when the item there is a whole edge or a dot.
  const EdgePiece* piece_at(std::size_t pos) const;

  // The list in drawing order, as fn(kind, index, a, b, profile): every trail dot (index into
  // trail_dots), then every stroke (index: its position), with its ends (a == b for a dot) and
  // its profile. Items with nothing in front of the eyes are left out.
  enum class StrokeKind { kTrailDot, kItem };
  template <class Fn>
  void for_each_stroke(Fn&& fn);
};

class DrawItems {
 public:
  // The list in drawing order (kDepth), or in any order that gives the same picture (kAny: scene
  // order when `order_free` was given and the frame has no face), or that its rasteriser orders
  // (kAny: a frame of dots only when `dots_in_tiles` was given, DrawList::dots_unsorted).
  enum class DrawOrder { kDepth, kAny };

  // `order_free`: the picture does not depend on the order of the strokes (one straight colour,
  // stroke_transmittance.h), so DrawOrder::kAny may leave them in scene order.
  // `dots_in_tiles`: the rasteriser orders a frame of dots only itself (dot_splats.h).
  DrawItems(const Scene& scene, const FramingOptions& framing_options, bool order_free,
            bool dots_in_tiles = false);

  const Scene& scene() const { return scene_; }
  const ProjectionChain& chain() const { return chain_; }
  const Framing& framing() const { return framing_; }
  // The scene's background, premultiplied.
  Rgba background() const;
  // Every drawable item: the length of the draw list in scene order (before the frame's curves).
  std::size_t drawable_count() const { return drawable_first_.back(); }

  // Dashed pieces: cut into dashes, each a piece (the rasteriser), or left whole with their
  // pattern (dash()) and phase (the vector writer's dash arrays).
  enum class Dashes { kCut, kPatterns };

  // One frame's list. `threads`: for projecting the vertices (the same points for any count).
  void build(int frame, DrawList& list, DrawOrder order = DrawOrder::kDepth, int threads = 1,
             Dashes dashes = Dashes::kCut) const;

  // The draw items of the mesh (edges, then vertices, object by object): edge pieces come after.
  std::uint32_t item_count() const { return item_offsets_.back(); }
  // The dash pattern a piece is drawn with (not dashed() when solid).
  DashPattern dash(const EdgePiece& piece) const;

  // A list in scene order longer than this is dealt out in blocks of kDealBlock items (the
  // rasteriser's passes take parts of this length: FrameRasterizer::kPassStrokes).
  static constexpr std::size_t kDealLimit = std::size_t{1} << 17;
  static constexpr std::size_t kDealBlock = 1024;

  // DrawList's accessors (draw_list.h).
  std::uint32_t item(const DrawList& list, std::size_t pos) const {
    if (!list.scene_order) return list.draw_order[pos].second;
    if (pos >= drawable_count())  // a piece of curve (a list with edge pieces is always sorted)
      return curve_first(list) + static_cast<std::uint32_t>(pos - drawable_count());
    pos = dealt_position(pos);
    // The object: the last whose first drawable position is ≤ pos (few objects).
    const std::size_t o = static_cast<std::size_t>(
        std::upper_bound(drawable_first_.begin(), drawable_first_.end(), pos) -
        drawable_first_.begin() - 1);
    return item_offsets_[o] + static_cast<std::uint32_t>(pos - drawable_first_[o]);
  }
  std::optional<std::pair<StrokeEnd, StrokeEnd>> item_stroke(std::uint32_t item,
                                                             const DrawList& list,
                                                             std::vector<double>& scratch,
                                                             const CoverageProfile*& profile) const;
  // Vertex v of object o (< list.geometry.vertices(o).size()) as the dot it draws: its centre,
  // colour and profile; nullopt when it is behind an eye. The dots of item_stroke.
  std::optional<StrokeEnd> vertex_dot(const DrawList& list, int o, std::size_t v,
                                      const CoverageProfile*& profile) const;
  // fn(v, dot, profile) for each vertex first ≤ v < last of object o in front of the eyes, in
  // order: vertex_dot's dots, the object's constants taken once.
  template <class Fn>
  void for_each_vertex_dot(const DrawList& list, int o, std::size_t first, std::size_t last,
                           Fn&& fn) const;

 private:
  struct ObjectProfiles {
    CoverageProfile edge;
    CoverageProfile vertex;
    std::vector<CoverageProfile> trails;
    // With a depth cue: the edges' and dots' profiles per depth level, their tone made for the
    // cue there (stroke_tone.h: tone_level); empty where the tone is the identity.
    std::vector<CoverageProfile> edge_levels, vertex_levels;
    // With per-vertex radii (SceneObject::vertex_radii_px): one profile per radius that occurs,
    // and each vertex's index into them.
    std::vector<CoverageProfile> vertex_sizes;
    std::vector<std::uint16_t> vertex_size_of;
  };

  void collect_faces(DrawList& list) const;
  // The shades of object o's faces (none when it is unlit), for prepare_face.
  std::span<const float> face_shades(const DrawList& list, int o, std::size_t face) const;
  void collect_curves(DrawList& list) const;
  // The item number of the frame's first piece of curve: after the mesh's items and the pieces.
  std::uint32_t curve_first(const DrawList& list) const {
    return item_count() + static_cast<std::uint32_t>(list.pieces.size());
  }
  // Whether object o's facets are culled this frame (not when it is sliced: its section is drawn).
  bool culled(const DrawList& list, int o) const;
  // draw_order: every visible item, sorted far to near unless `sort` is false (scene order).
  void collect_draw_order(DrawList& list, bool sort) const;
  // Edge e of object o as pieces (dashes, hidden-line splits) into list.pieces and draw_order.
  void collect_edge_pieces(DrawList& list, int o, std::size_t e, const PixelSegment& s) const;
  void collect_trail_dots(int frame, DrawList& list) const;
  // The object owning draw item `item` (< item_count()).
  int object_of(std::uint32_t item) const {
    return static_cast<int>(std::upper_bound(item_offsets_.begin(), item_offsets_.end(), item) -
                            item_offsets_.begin()) -
           1;
  }
  // Edge `local` of object o between the pixel points a and b, as a stroke in its colour.
  std::pair<StrokeEnd, StrokeEnd> edge_stroke(const DrawList& list, int o, std::size_t local,
                                              const PixelPoint& a, const PixelPoint& b,
                                              const CoverageProfile*& profile) const;
  // Whether object o is drawn in pieces this frame.
  bool in_pieces(const DrawList& list, int o) const;
  // Whether the frame draws dots only (besides trail dots): no face, edge, piece or curve.
  bool dots_only(const DrawList& list) const;

  const Scene& scene_;
  ProjectionChain chain_;
  Framing framing_;
  TrailPaths trails_;
  bool order_free_ = false;
  bool dots_in_tiles_ = false;
  // Every object is points only (no edge, no face): with dots_in_tiles, an orthographic frame's
  // vertices take FrameGeometry's affine map.
  bool points_only_ = false;
  // Some object has pieces or culled facets: the list is always sorted.
  bool always_sorted_ = false;
  std::vector<ObjectProfiles> profiles_;
  // Per object: its facets' incidence for "cull": "back" (copied into each DrawList), or empty.
  std::vector<FacetCulling> culling_;
  // The first draw item of each object (items: edges, then vertices, as many as it can draw:
  // drawn_capacity), and their count last.
  std::vector<std::uint32_t> item_offsets_;
  std::vector<DrawnCapacity> capacity_;
  // The first position of each object's items in the draw list in scene order (its edges, then
  // its vertices if it draws dots), and the list's length last.
  std::vector<std::size_t> drawable_first_;
  // Position block k draws scene block k·deal_step_ mod deal_blocks_ (deal_step_ coprime to
  // deal_blocks_, about the blocks' count over kDealLimit's), so that each part of kDealLimit
  // samples the whole object. The full blocks are permuted, the last few items stay last.
  std::size_t deal_blocks_ = 0, deal_step_ = 1;
  std::size_t dealt_position(std::size_t pos) const {
    const std::size_t block = pos / kDealBlock;
    if (block >= deal_blocks_) return pos;
    return (block * deal_step_ % deal_blocks_) * kDealBlock + pos % kDealBlock;
  }
};

template <class Fn>
void DrawItems::for_each_vertex_dot(const DrawList& list, int o, std::size_t first,
                                    std::size_t last, Fn&& fn) const {
  const SceneObject& object = scene_.objects[o];
  const ObjectStyle& style = object.style;
  // A section's vertices are not the object's: they take the style's colour and radius.
  const bool own = !list.geometry.sectioned(o);
  const auto vertices = list.geometry.vertices(o);
  const ObjectProfiles& profiles = profiles_[o];
  const bool sizes = own && !profiles.vertex_size_of.empty();
  const bool colors = own && !object.vertex_colors.empty();
  const auto fade = list.geometry.fade(o);  // a sliced point set's slab
  last = std::min(last, vertices.size());
  for (std::size_t v = first; v < last; ++v) {
    if (!vertices[v].visible) continue;
    const PixelPoint& p = vertices[v].point;
    const float f = framing_.depth_fraction(p.depth);
    const CoverageProfile& profile = sizes ? profiles.vertex_sizes[profiles.vertex_size_of[v]]
                                     : profiles.vertex_levels.empty()
                                         ? profiles.vertex
                                         : profiles.vertex_levels[tone_level(f)];
    const LinearRgb& color = colors ? object.vertex_colors[v] : style.vertex_color;
    StrokeEnd dot{p.x, p.y, depth_cued_color(color, style, f), static_cast<float>(p.depth)};
    if (!fade.empty()) {
      const float k = fade[v];
      dot.color = {dot.color.r * k, dot.color.g * k, dot.color.b * k, dot.color.a * k};
    }
    fn(v, dot, profile);
  }
}

inline std::size_t DrawList::size() const {
  return scene_order ? items->drawable_count() + curves.size() : draw_order.size();
}
inline std::uint32_t DrawList::item(std::size_t pos) const { return items->item(*this, pos); }
inline const EdgePiece* DrawList::piece_at(std::size_t pos) const {
  const std::uint32_t i = item(pos);
  if (i < items->item_count() || i >= items->item_count() + pieces.size()) return nullptr;
  return &pieces[i - items->item_count()];
}
inline std::optional<std::pair<StrokeEnd, StrokeEnd>> DrawList::stroke(
    std::size_t pos, std::vector<double>& stroke_scratch, const CoverageProfile*& profile) const {
  return items->item_stroke(item(pos), *this, stroke_scratch, profile);
}

template <class Fn>
void DrawList::for_each_stroke(Fn&& fn) {
  for (std::size_t i = 0; i < trail_dots.size(); ++i) {
    const TrailDot& dot = trail_dots[i];
    fn(StrokeKind::kTrailDot, i, dot.centre, dot.centre, *dot.profile);
  }
  for (std::size_t pos = 0; pos < size(); ++pos) {
    const CoverageProfile* profile = nullptr;
    const auto ends = stroke(pos, scratch, profile);
    if (ends) fn(StrokeKind::kItem, pos, ends->first, ends->second, *profile);
  }
}

}  // namespace ndr
