#pragma once
// FrameRenderer: one frame of the animation, from the built scene to a finished framebuffer.
//
// Construction prepares what is fixed for the whole animation: the projection chain (eqs. 14-15),
// the framing (one scale and centre for every frame), the trail paths and the stroke profiles.
// render(frame) is then the per-frame pipeline:
//
//   poses at t = frame → view_from_object → image2_from_view → pixel_from_image   (FrameGeometry)
//   → trails → edges and vertex dots, far to near, over the background             (rasterize)
//   → the overlay's text and legends, over everything                 (overlay_raster.h)
//
// The rasteriser works tile by tile (kTile × kTile pixels, kFaceTile in a scene with faces): every
// stroke is first binned into the tiles it may touch, in drawing order; then each tile is cleared
// and its strokes drawn while its pixels stay in cache. The picture is the same as drawing every
// stroke over the whole frame in order (each pixel sees the same strokes in the same order), only
// the memory traffic differs. "Cleared" means restored from the framebuffer's previous frame: only
// the pixels that frame drew are written (the dirty set, framebuffer.h), so the picture is the same
// whatever the framebuffer held before. A frame of more than kPreparedLimit strokes (a 15-cube and
// up) is binned and drawn in passes of that many, in drawing order, each over every tile: each
// pixel still sees its strokes in order, and memory stays bounded. Binning runs on the tile
// threads, each binning one contiguous part of the pass, so the order is kept there too; each
// pass after the first is binned in parts, tasks beside the tiles of the pass before.
//
// Strokes of one straight colour (stroke_transmittance.h; one_stroke_color, decided once at
// construction, and no face in the frame): "over" then commutes, so the draw list is not sorted
// (scene order), and a tile with more than kMarkTileStrokes strokes keeps one transmittance per
// pixel, which every stroke multiplies by 1 − α·coverage, and composites once — the picture of
// the ordered path within float rounding ((7n + 4)·2⁻²⁴ per channel for n strokes at a pixel).
// Not with a depth plane (EXR), whose tiles draw "over" as below. Past one pass (a 20-cube's
// ten million edges), three things keep a dense frame cheap, none of them changing the picture
// beyond that rounding:
//   - the draw list is dealt out to the passes in blocks (dealt_position), so that every pass
//     spreads over every tile the object covers and the threads share the drawing;
//   - each tile carries its transmittance and its opaque blocks (T < 2⁻²⁴, OpaqueBlocks) from
//     pass to pass and composites once, in its last pass (CarriedTransmittance): a pixel opaque
//     after a few passes skips the strokes of all the others, scanline by scanline;
//   - binning skips a stroke whose every pixel was opaque when the pass before the one being
//     drawn ended (OpaqueBlockMap): it is neither prepared nor binned.
// The skips depend only on the draw list and the pass structure, never on the threads.
//
// Drawing order: objects' trails first (the path lies under the object), then every edge and
// vertex dot of every object in one order, farthest first by depth (edge: the mean of its two
// ends), ties in scene order — so nearer strokes are composited over farther ones. The order
// depends only on the frame, never on threads: frames are reproducible bit for bit.
//
// Faces (objects with face_opacity > 0, issue 14) are projected and clipped like edges
// (FrameGeometry::face) and binned into tiles by their bounds. A tile that no face touches is
// drawn as above, so scenes without faces are unchanged to the bit. A tile with faces is drawn
// through an A-buffer (fragment_buffer.h): after its trail dots, every face and every stroke of
// the tile becomes fragments, and each pixel composites its fragments sorted by depth, far to
// near — exact transparency whatever the order of the faces, with edges and dots in depth order
// among the faces. A stroke's sort key is its depth less kStrokeDepthBias of the animation's depth
// range, so that an edge on a face's boundary (at the face's own depth) stays on top of it. The
// A-buffer holds one band of the tile at a time, at most FragmentBuffer::kMaxBandFragments: a
// band that would hold more is halved and filled again, so memory stays bounded for any depth
// complexity.
//
// The fast path (face_transmittance.h): when every face of the scene has one straight colour
// (one_face_color, decided once at construction), the order of the faces' fragments does not
// matter, so a band keeps only each pixel's transmittance T = Π(1 − αᵢ) and composites once.
// The band's strokes are collected first; the pixels they touch keep the A-buffer (their face
// fragments are stored and sorted with the strokes' as above), every other pixel is drawn from T.
// The picture is the A-buffer's within float rounding ((7n + 4)·2⁻²⁴ per channel for n faces at
// a pixel; face_transmittance.h). FastPaths::kNone turns the fast paths off (tests, benchmarks).
//
// A FrameRenderer is immutable after construction and shared by all worker threads; each worker
// owns its FrameWorkspace and Framebuffer.

#include <ndrender/core/scratch_array.h>
#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/trail.h>
#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/stroke_transmittance.h>
#include <ndrender/scene/scene.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace ndr {

// One trail dot of the frame being drawn.
struct TrailDot {
  StrokeEnd centre;
  const CoverageProfile* profile = nullptr;
};

// A worker's per-frame scratch, reused from frame to frame.
struct FrameWorkspace {
  FrameGeometry geometry;
  std::vector<std::pair<float, std::uint32_t>> draw_order;  // (depth key, item), sorted far → near
  // Set by project(…, kAny) when the order does not change the picture: draw_order is left empty
  // and the draw list is every drawable item in scene order (FrameRenderer::draw_count and
  // draw_item read either).
  bool scene_order = false;
  std::vector<TrailDot> trail_dots;                   // this frame's, oldest first
  std::vector<std::vector<std::uint32_t>> tile_dots;  // per tile: indices into trail_dots
  // The strokes of one pass (FrameRenderer::rasterize) binned into tiles, tile after tile, each
  // tile's in drawing order: tile t's are entries tile_start[t] … tile_start[t + 1] − 1 of
  // binned_positions (their positions in draw_order). When `strokes_kept`, the strokes as
  // prepared are pass_strokes (the pass's, in drawing order from pass_first): a tile reads its
  // strokes there through their positions, in increasing order, each prepared once and stored
  // once however many tiles it touches. Only when a tile with faces needs more than
  // kPreparedLimit strokes at once are they not kept: such a tile prepares its strokes again,
  // which costs time but no memory per edge.
  struct BinnedStroke {
    PreparedStroke stroke;
    const CoverageProfile* profile = nullptr;  // null: the stroke draws nothing
  };
  struct BinnedPass {
    std::vector<std::size_t> tile_start;
    // Not zeroed when they grow (scratch_array.h): the binning threads write every entry first.
    ScratchArray<std::uint32_t> binned_positions;
    ScratchArray<BinnedStroke> pass_strokes;
    std::size_t pass_first = 0;
    bool strokes_kept = true;
    // Binning's scratch: per binning worker and tile, the count and then the next entry.
    std::vector<std::vector<std::size_t>> tile_next;
    // Per binning worker: the strokes not binned because every pixel they touch was opaque.
    std::vector<std::size_t> hidden;
  };
  // Two passes, each binned in parts (contiguous runs of the pass, in order: a tile's strokes are
  // part 0's, then part 1's, …): the tiles draw binned[drawing] while the next pass's parts are
  // binned into the other, each part a task of its own beside the tiles.
  std::vector<BinnedPass> binned[2];
  int drawing = 0;
  const std::vector<BinnedPass>& drawn() const { return binned[drawing]; }
  // The order the tiles of a pass are handed to the threads: most strokes first.
  std::vector<std::uint32_t> tile_order;
  std::vector<double> scratch;
  // Strokes of one straight colour (stroke_transmittance.h): per drawing thread, the two factors
  // of a tile's transmittance (TransmittancePlanes, kTile² floats each), all 1 between tiles.
  std::vector<std::vector<float>> stroke_transmittance;
  // The same in a frame of several passes, per tile instead: a tile's transmittance and opaque
  // blocks are carried from pass to pass and composited once, by its last pass, so that a pixel
  // opaque after one pass skips the strokes of every later one. Only tiles on this path get
  // planes: two floats a pixel of the tiles they cover, 20 MiB for every tile at 1080p.
  struct CarriedTransmittance {
    std::vector<float> planes;  // 2·kTile² floats once used, all 1 between frames
    std::optional<OpaqueBlocks> opaque;
    bool pending = false;          // a pass has multiplied `planes` since they were composited
    bool onto_background = false;  // the tile was not restored: the composite writes every pixel
  };
  std::vector<CarriedTransmittance> carried_transmittance;
  // Their opaque blocks as the pass before the one being drawn left them: binning skips a stroke
  // that would only touch pixels opaque there.
  OpaqueBlockMap opaque_before;
  std::size_t strokes_hidden = 0;  // the frame's strokes so skipped (for tests and benchmarks)
  // Faces: this frame's, ready to fill, with their sides and tie-break order ((object, face) in
  // scene order), the faces of each tile, an A-buffer per drawing thread, and projection scratch.
  std::vector<PreparedFace> faces;
  std::vector<std::uint32_t> face_order;
  std::vector<std::uint32_t> faces_by_depth;  // far to near by mean depth: the binning order
  std::vector<FaceSide> face_sides;
  std::vector<std::vector<std::uint32_t>> tile_faces;
  std::vector<FragmentBuffer> fragments;
  std::vector<FaceTransmittance> transmittance;  // per drawing thread, for the one-colour path
  std::vector<PixelPoint> polygon;
  std::vector<ProjectedPoint> polygon_image;
  std::vector<double> polygon_view, polygon_scratch;
};

class FrameRenderer {
 public:
  // 256 × 256 pixels: 1 MiB of float RGBA, 256 KiB of transmittance. Measured on 2026-12-23
  // against 128 (bench_render, one core): 8.44× cairo for the 12-cube against 7.70×, 3.38× for
  // the default scene against 3.31× — a stroke is cut into fewer tiles' pieces, each of which
  // repeats the stroke's set-up.
  static constexpr int kTile = 256;
  // Tiles of a scene that draws faces: the A-buffer's bands span a tile, and at 256 px the
  // general path (faces of several colours) measured 0.21× cairo against 0.35× at 128.
  static constexpr int kFaceTile = 128;
  // A tile with more strokes (and trail dots) than this is marked dirty whole, not stroke by
  // stroke (draw_tile): so many strokes cover most of it anyway. (24 for tiles of 128 px.)
  static constexpr std::size_t kMarkTileStrokes = 96;  // for kTile; a quarter for kFaceTile
  // Tiles drawn on different threads mark and restore different cells of the dirty set.
  static_assert(kTile % Framebuffer::kDirtyRows == 0 && kTile % Framebuffer::kDirtyColumns == 0);
  static_assert(kFaceTile % Framebuffer::kDirtyRows == 0 &&
                kFaceTile % Framebuffer::kDirtyColumns == 0 && kTile % kFaceTile == 0);
  // The most strokes binned and kept prepared at once (FrameWorkspace::pass_strokes): 2^17
  // strokes of 80 bytes (with their profiles), 10 MiB, and 4 bytes more for every tile a stroke
  // touches (binned_positions). A frame with more strokes and no faces is drawn in passes of this
  // many, in drawing order (each pass over every tile), so that no stroke is prepared twice.
  // Measured on 2026-12-24 for the 20-cube (80 passes): 1.68 s a frame from cold memory against
  // 1.89 s with passes of 2^18 (memory a fresh process touches costs about 1 ms per MiB on this
  // virtual machine, and the opaque blocks binning skips by are a pass fresher); 2^16 gained
  // nothing more.
  static constexpr std::size_t kPreparedLimit = std::size_t{1} << 17;
  // A tile on the strokes' transmittance path looks for pixels opaque to float rounding
  // (OpaqueBlocks) every this many strokes: a scan costs about as much as a few strokes (it
  // skips the blocks already opaque). 256 measured no faster for the 20-cube.
  static constexpr std::size_t kOpaqueRescan = 1024;
  static_assert(kTile <= 64 * OpaqueBlocks::kBlock);
  // Below this many strokes a pass is binned on one thread: starting a second costs more.
  static constexpr std::size_t kParallelBinning = std::size_t{1} << 14;
  // A stroke's A-buffer sort key is its depth less this fraction of the depth range (see above).
  static constexpr double kStrokeDepthBias = 0.02;

  // Whether the exact fast paths of one straight colour may be taken: kAll takes the faces'
  // transmittance path whenever one_face_color(scene) holds, and the strokes' whenever
  // one_stroke_color(scene) does (same picture within float rounding, see above); kNone always
  // stores and sorts every face fragment and draws every stroke "over" in depth order (for tests
  // and benchmarks to compare).
  enum class FastPaths { kAll, kNone };

  explicit FrameRenderer(const Scene& scene, const FramingOptions& framing_options = {},
                         FastPaths fast_paths = FastPaths::kAll);

  const Scene& scene() const { return scene_; }
  const ProjectionChain& chain() const { return chain_; }
  const Framing& framing() const { return framing_; }
  Rgba background() const;
  // The straight colour of every face when the fast path is taken (face_transmittance.h);
  // nullopt: every tile with faces goes through the A-buffer.
  const std::optional<LinearRgb>& transmittance_color() const { return one_face_color_; }
  // The same for strokes (stroke_transmittance.h): the one straight colour of every edge and dot.
  const std::optional<LinearRgb>& stroke_transmittance_color() const { return one_stroke_color_; }

  // The whole pipeline for one frame. `framebuffer` is (re)allocated to the scene's size if it
  // has another size; `with_depth` asks for its depth plane (the EXR Z channel).
  // `threads` > 1 draws the tiles of this one frame on that many threads (for a single frame, or
  // fewer frames than cores); the picture is the same for any count.
  void render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
              bool with_depth = false, int threads = 1) const;

  // The stages, for tests and benchmarks: project (and sort), then clear the framebuffer to the
  // background and draw what was projected. kAny: draw_order need not be sorted by depth when
  // the order does not change the picture (strokes of one straight colour and no face in the
  // frame; stroke_transmittance.h), and is then left in scene order.
  enum class DrawOrder { kDepth, kAny };
  // `threads`: for projecting the vertices (the same points for any count).
  void project(int frame, FrameWorkspace& workspace, DrawOrder order = DrawOrder::kDepth,
               int threads = 1) const;
  void rasterize(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
                 int threads = 1) const;

  // The frame's draw list, in drawing order: every trail dot (oldest first), then every item of
  // draw_order (far → near), as fn(kind, index, a, b, profile) with index into
  // workspace.trail_dots or draw_order, the stroke's ends (a == b for a dot) and its profile.
  // Items with nothing in front of the eyes are left out. project(frame, workspace) must have run.
  // The rasteriser bins this list into tiles; the vector writer (vector_frame_writer.h) strokes
  // it with cairo: one list, so both draw the same strokes in the same order.
  enum class StrokeKind { kTrailDot, kItem };
  template <class Fn>
  void for_each_stroke(int frame, FrameWorkspace& workspace, Fn&& fn) const {
    collect_trail_dots(frame, workspace);
    for (std::size_t i = 0; i < workspace.trail_dots.size(); ++i) {
      const TrailDot& dot = workspace.trail_dots[i];
      fn(StrokeKind::kTrailDot, i, dot.centre, dot.centre, *dot.profile);
    }
    for (std::size_t pos = 0; pos < draw_count(workspace); ++pos) {
      const CoverageProfile* profile = nullptr;
      const auto ends =
          item_stroke(draw_item(workspace, pos), workspace, workspace.scratch, profile);
      if (ends) fn(StrokeKind::kItem, pos, ends->first, ends->second, *profile);
    }
  }

  // The draw list's length, and the item at position `pos` of it (draw_order's, or in scene
  // order every edge and every vertex with a dot, object by object).
  std::size_t draw_count(const FrameWorkspace& workspace) const {
    return workspace.scene_order ? drawable_first_.back() : workspace.draw_order.size();
  }
  std::uint32_t draw_item(const FrameWorkspace& workspace, std::size_t pos) const {
    if (!workspace.scene_order) return workspace.draw_order[pos].second;
    pos = dealt_position(pos);
    // The object: the last whose first drawable position is ≤ pos (few objects).
    const std::size_t o = static_cast<std::size_t>(
        std::upper_bound(drawable_first_.begin(), drawable_first_.end(), pos) -
        drawable_first_.begin() - 1);
    return item_offsets_[o] + static_cast<std::uint32_t>(pos - drawable_first_[o]);
  }
  // Draw item `item` (draw_order's second) as a stroke: its ends and its profile; nullopt if
  // nothing of it is in front of the eyes.
  // `scratch`: for edges that cross an eye's near plane (one per thread).
  std::optional<std::pair<StrokeEnd, StrokeEnd>> item_stroke(std::uint32_t item,
                                                             const FrameWorkspace& workspace,
                                                             std::vector<double>& scratch,
                                                             const CoverageProfile*& profile) const;

 private:
  struct ObjectProfiles {
    CoverageProfile edge;
    CoverageProfile vertex;
    std::vector<CoverageProfile> trails;
    // With per-vertex radii (SceneObject::vertex_radii_px): one profile per radius that occurs,
    // and each vertex's index into them.
    std::vector<CoverageProfile> vertex_sizes;
    std::vector<std::uint16_t> vertex_size_of;
  };

  void collect_trail_dots(int frame, FrameWorkspace& workspace) const;
  // A worker's compositing buffers: for tiles with faces, and the strokes' transmittance plane
  // (shared: tiles write disjoint pixels of it).
  struct TileBuffers {
    FragmentBuffer& fragments;
    FaceTransmittance& transmittance;
    // The thread's FrameWorkspace::stroke_transmittance, when the strokes' path is taken.
    float* stroke_transmittance;
    // The tile's FrameWorkspace::carried_transmittance in a frame of several passes, else null.
    FrameWorkspace::CarriedTransmittance* carried;
  };
  // Bins the strokes at positions [first, last) of draw_order into `out` (tile_start and
  // binned_positions; if `keep`, pass_strokes too), on up to `threads` threads, the binning
  // worker w using *scratch[w] for item_stroke (scratch.size() ≥ threads).
  void bin_strokes(std::size_t first, std::size_t last, bool keep, int tiles_x, int tiles_y,
                   const FrameWorkspace& workspace, FrameWorkspace::BinnedPass& out,
                   std::span<std::vector<double>* const> scratch, int threads) const;
  // One pass's strokes in one tile; the first pass also restores the tile and draws its trail
  // dots and faces, and the last composites a transmittance carried from pass to pass.
  void draw_tile(int tx, int ty, bool first_pass, bool last_pass, const FrameWorkspace& workspace,
                 Framebuffer& framebuffer, std::vector<double>& scratch,
                 const TileBuffers& buffers) const;
  // fn(position, stroke, profile) for every stroke binned into `tile` in this pass, in drawing
  // order (prepared again here if the pass did not keep them). `scratch`: for item_stroke.
  template <class Fn>
  void for_each_binned(const FrameWorkspace& workspace, std::size_t tile,
                       std::vector<double>& scratch, Fn&& fn) const;
  // The same for one part of the pass.
  template <class Fn>
  void for_each_binned_in(const FrameWorkspace::BinnedPass& part, const FrameWorkspace& workspace,
                          std::size_t tile, std::vector<double>& scratch, Fn& fn) const;
  // kMarkTileStrokes scaled to the area of this renderer's tiles.
  std::size_t mark_tile_strokes() const {
    return kMarkTileStrokes * std::size_t(tile_) * tile_ / (std::size_t(kTile) * kTile);
  }
  static std::size_t binned_count(const FrameWorkspace& workspace, std::size_t tile) {
    std::size_t count = 0;
    for (const FrameWorkspace::BinnedPass& part : workspace.drawn())
      count += part.tile_start[tile + 1] - part.tile_start[tile];
    return count;
  }
  // A tile with faces: its faces and strokes through the A-buffer (or, with one face colour,
  // through the transmittance where no stroke is), band by band.
  void draw_tile_fragments(std::size_t tile, const PixelRect& rect, const FrameWorkspace& workspace,
                           Framebuffer& framebuffer, std::vector<double>& scratch,
                           const TileBuffers& buffers) const;
  // Fills `fragments` with the band's fragments; false (and stops) when they exceed the limit.
  bool fill_band(std::size_t tile, const PixelRect& band, const FrameWorkspace& workspace,
                 Framebuffer& framebuffer, std::vector<double>& scratch,
                 FragmentBuffer& fragments) const;
  // The one-colour path's band: the strokes' fragments first, then the faces into the
  // transmittance (and into `fragments` where a stroke is); false when over the limit.
  bool fill_band_transmittance(std::size_t tile, const PixelRect& band,
                               const FrameWorkspace& workspace, Framebuffer& framebuffer,
                               std::vector<double>& scratch, const TileBuffers& buffers) const;
  // Adds the band's strokes to `fragments` (after every face at equal keys); false when over
  // the limit.
  bool add_band_strokes(std::size_t tile, const PixelRect& band, const FrameWorkspace& workspace,
                        Framebuffer& framebuffer, std::vector<double>& scratch,
                        FragmentBuffer& fragments) const;
  // draw_order: every visible item, sorted far to near unless `sort` is false (scene order).
  void collect_draw_order(FrameWorkspace& workspace, bool sort) const;
  void collect_faces(FrameWorkspace& workspace) const;

  const Scene& scene_;
  ProjectionChain chain_;
  Framing framing_;
  TrailPaths trails_;
  std::optional<LinearRgb> one_face_color_;    // set: the fast path (face_transmittance.h)
  int tile_ = kTile;                           // kTile, or kFaceTile when the scene draws faces
  std::optional<LinearRgb> one_stroke_color_;  // set: the strokes' (stroke_transmittance.h)
  std::vector<ObjectProfiles> profiles_;
  std::vector<std::uint32_t>
      item_offsets_;  // first draw item of each object; items: edges, then vertices
  // The first position of each object's items in the draw list in scene order (its edges, then
  // its vertices if it draws dots), and the list's length last.
  std::vector<std::size_t> drawable_first_;
  // A draw list in scene order of more than one pass (kPreparedLimit) is dealt out to the passes
  // in blocks of kDealBlock items: position block k draws scene block k·deal_step_ mod
  // deal_blocks_ (deal_step_ coprime to deal_blocks_, about the blocks' count over a pass's), so
  // that each pass samples the whole object, spreads over every tile it covers, and the tiles'
  // work is shared among the threads. Scene order only where the order does not change the
  // picture; the full blocks are permuted, the last few items stay last.
  static constexpr std::size_t kDealBlock = 1024;
  std::size_t deal_blocks_ = 0, deal_step_ = 1;
  std::size_t dealt_position(std::size_t pos) const {
    const std::size_t block = pos / kDealBlock;
    if (block >= deal_blocks_) return pos;
    return (block * deal_step_ % deal_blocks_) * kDealBlock + pos % kDealBlock;
  }
};

}  // namespace ndr
