#include <ndrender/core/error.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/overlay/overlay_raster.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/stroke_transmittance.h>
#include <ndrender/render/frame_renderer.h>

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

// An anti-aliased stroke of width 0 covers nothing: c(d) = ∫_{d−0}^{d+0} k(s) ds = 0 at every d
// (coverage_profile.h; only the aliased quality 0 draws it one pixel wide). Its pixels would get
// "over" with α = 0, which leaves them as they are, so the rasteriser need not bin it.
bool covers_nothing(const CoverageProfile& profile) {
  return profile.half_width() == 0 && profile.quality() != 0;
}

// Binning tests a stroke's reach against the opaque blocks from its ends in double, before
// prepare_stroke rounds them to float: this much more reach covers that rounding (< 10⁻³ px for
// any picture a float can address to a pixel).
constexpr double kReachMargin = 1.0 / 64;
}  // namespace

FrameRenderer::FrameRenderer(const Scene& scene, const FramingOptions& framing_options,
                             FastPaths fast_paths)
    : scene_(scene),
      chain_(scene.camera, scene.dim),
      framing_(fit_framing(scene, chain_, framing_options)),
      trails_(scene, chain_, framing_) {
  if (std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const SceneObject& o) { return o.draws_faces(); }))
    tile_ = kFaceTile;
  if (fast_paths == FastPaths::kAll) {
    one_face_color_ = one_face_color(scene);
    one_stroke_color_ = one_stroke_color(scene);
  }
  check_image_size(scene.image.width, scene.image.height);
  const int quality = scene.image.antialias;
  std::uint64_t items = 0;
  for (const SceneObject& object : scene.objects) {
    ObjectProfiles p{CoverageProfile(0.5f * object.style.edge_width_px, quality),
                     CoverageProfile(object.style.vertex_radius_px, quality),
                     {},
                     {},
                     {}};
    for (const Trail& trail : object.trails) p.trails.emplace_back(trail.dot_radius_px, quality);
    if (!object.vertex_radii_px.empty()) {
      // Radii come in steps of kVertexRadiusStep up to 64 px: at most 257 profiles.
      std::map<long, std::uint16_t> index_of_step;
      p.vertex_size_of.reserve(object.vertex_radii_px.size());
      for (const float r : object.vertex_radii_px) {
        const long step = std::lround(r / SceneObject::kVertexRadiusStep);
        auto [it, added] =
            index_of_step.try_emplace(step, static_cast<std::uint16_t>(p.vertex_sizes.size()));
        if (added) p.vertex_sizes.emplace_back(r, quality);
        p.vertex_size_of.push_back(it->second);
      }
    }
    profiles_.push_back(std::move(p));
    item_offsets_.push_back(static_cast<std::uint32_t>(items));
    items += object.mesh.edges.size() + static_cast<std::uint64_t>(object.mesh.vertices.cols());
  }
  drawable_first_.push_back(0);
  for (const SceneObject& object : scene.objects) {
    drawable_first_.push_back(
        drawable_first_.back() + object.mesh.edges.size() +
        (object.draws_dots() ? static_cast<std::size_t>(object.mesh.vertices.cols()) : 0));
  }
  if (items > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError(
        "scene '" + scene.name + "': " + std::to_string(items) +
        " edges and vertices are more than one frame can draw (the limit is 2^32 − 1)");
  }
  item_offsets_.push_back(static_cast<std::uint32_t>(items));
  if (drawable_first_.back() > kPreparedLimit) {
    deal_blocks_ = drawable_first_.back() / kDealBlock;
    deal_step_ = std::max<std::size_t>(1, deal_blocks_ / (kPreparedLimit / kDealBlock));
    while (std::gcd(deal_step_, deal_blocks_) != 1) ++deal_step_;
  }
}

Rgba FrameRenderer::background() const {
  const ImageSettings& im = scene_.image;
  return premultiplied(im.background, std::clamp(im.background_alpha, 0.0f, 1.0f));
}

void FrameRenderer::render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
                           bool with_depth, int threads) const {
  if (framebuffer.width() != scene_.image.width || framebuffer.height() != scene_.image.height ||
      framebuffer.has_depth() != with_depth) {
    // Filled with the background once: the first frame's clear then has nothing to do.
    framebuffer = Framebuffer(scene_.image.width, scene_.image.height, with_depth, background());
  }
  project(frame, workspace, DrawOrder::kAny, threads);  // poses at t → view → chain → framing
  rasterize(frame, workspace, framebuffer, threads);    // background, trails, edges and vertex dots
  if (scene_.has_overlay()) draw_overlay(overlay_marks(*this, frame, workspace), framebuffer);
}

void FrameRenderer::project(int frame, FrameWorkspace& workspace, DrawOrder order,
                            int threads) const {
  workspace.geometry.compute(scene_, chain_, framing_, frame, threads);  // times are in frames
  collect_faces(workspace);
  collect_draw_order(workspace,
                     order == DrawOrder::kDepth || !one_stroke_color_ || !workspace.faces.empty());
}

void FrameRenderer::collect_faces(FrameWorkspace& workspace) const {
  workspace.faces.clear();
  workspace.face_order.clear();
  workspace.face_sides.clear();
  std::uint32_t order = 0;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    const std::size_t count = object.mesh.faces.size();
    if (!object.draws_faces()) continue;
    ObjectStyle style = object.style;
    style.opacity =
        std::clamp(style.opacity, 0.0f, 1.0f) * std::clamp(style.face_opacity, 0.0f, 1.0f);
    Rgba near_color = depth_cued_color(style.face_color, style, 0.0f);
    Rgba far_color = depth_cued_color(style.face_color, style, 1.0f);
    for (std::size_t f = 0; f < count; ++f, ++order) {
      if (!object.face_colors.empty()) {
        near_color = depth_cued_color(object.face_colors[f], style, 0.0f);
        far_color = depth_cued_color(object.face_colors[f], style, 1.0f);
      }
      workspace.geometry.face(scene_, chain_, framing_, o, f, workspace.polygon_scratch,
                              workspace.polygon_view, workspace.polygon_image, workspace.polygon);
      const auto face = prepare_face(workspace.polygon, scene_.image.width, scene_.image.height,
                                     framing_, near_color, far_color, workspace.face_sides);
      if (!face) continue;
      workspace.faces.push_back(*face);
      workspace.face_order.push_back(order);
    }
  }
}

void FrameRenderer::collect_draw_order(FrameWorkspace& workspace, bool sort) const {
  auto& order = workspace.draw_order;
  order.clear();
  // In scene order the list is implicit (draw_item): items with nothing in front of the eyes
  // are left out when they are drawn (item_stroke).
  workspace.scene_order = !sort;
  if (!sort) return;
  const FrameGeometry& geometry = workspace.geometry;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    const std::uint32_t first = item_offsets_[o];
    for (std::size_t e = 0; e < object.mesh.edges.size(); ++e) {
      if (const auto s = geometry.edge(scene_, chain_, framing_, o, e, workspace.scratch)) {
        order.emplace_back(static_cast<float>(0.5 * (s->a.depth + s->b.depth)),
                           first + static_cast<std::uint32_t>(e));
      }
    }
    if (object.draws_dots()) {
      const auto vertices = geometry.vertices(o);
      const auto vertex_first = first + static_cast<std::uint32_t>(object.mesh.edges.size());
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        if (vertices[v].visible) {
          order.emplace_back(static_cast<float>(vertices[v].point.depth),
                             vertex_first + static_cast<std::uint32_t>(v));
        }
      }
    }
  }
  // Far to near; equal depths in scene order, so the order is a function of the frame alone.
  std::sort(order.begin(), order.end(), [](const auto& p, const auto& q) {
    return p.first > q.first || (p.first == q.first && p.second < q.second);
  });
}

void FrameRenderer::collect_trail_dots(int frame, FrameWorkspace& workspace) const {
  workspace.trail_dots.clear();
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    for (int t = 0; t < static_cast<int>(object.trails.size()); ++t) {
      const Trail& trail = object.trails[t];
      if (trail.dot_radius_px <= 0) continue;
      const Rgba color = premultiplied(trail.color, std::clamp(object.style.opacity, 0.0f, 1.0f));
      trails_.for_each_dot(scene_, o, t, frame, [&](const PixelPoint& p) {
        workspace.trail_dots.push_back({stroke_end(p, color), &profiles_[o].trails[t]});
      });
    }
  }
}

std::optional<std::pair<StrokeEnd, StrokeEnd>> FrameRenderer::item_stroke(
    std::uint32_t item, const FrameWorkspace& workspace, std::vector<double>& scratch,
    const CoverageProfile*& profile) const {
  // The object owning the item: the last offset ≤ item (few objects, so a short search).
  const int o =
      static_cast<int>(std::upper_bound(item_offsets_.begin(), item_offsets_.end(), item) -
                       item_offsets_.begin()) -
      1;
  const SceneObject& object = scene_.objects[o];
  const ObjectStyle& style = object.style;
  const std::size_t local = item - item_offsets_[o];
  if (local < object.mesh.edges.size()) {
    const auto s = workspace.geometry.edge(scene_, chain_, framing_, o, local, scratch);
    if (!s) return std::nullopt;
    profile = &profiles_[o].edge;
    const LinearRgb& color =
        object.edge_colors.empty() ? style.edge_color : object.edge_colors[local];
    return std::pair{
        stroke_end(s->a, depth_cued_color(color, style, framing_.depth_fraction(s->a.depth))),
        stroke_end(s->b, depth_cued_color(color, style, framing_.depth_fraction(s->b.depth)))};
  }
  const std::size_t v = local - object.mesh.edges.size();
  const PixelVertex& vertex = workspace.geometry.vertices(o)[v];
  if (!vertex.visible) return std::nullopt;
  const PixelPoint& p = vertex.point;
  const ObjectProfiles& profiles = profiles_[o];
  profile = profiles.vertex_size_of.empty() ? &profiles.vertex
                                            : &profiles.vertex_sizes[profiles.vertex_size_of[v]];
  const LinearRgb& color =
      object.vertex_colors.empty() ? style.vertex_color : object.vertex_colors[v];
  const StrokeEnd dot =
      stroke_end(p, depth_cued_color(color, style, framing_.depth_fraction(p.depth)));
  return std::pair{dot, dot};
}

void FrameRenderer::rasterize(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
                              int threads) const {
  const int width = framebuffer.width(), height = framebuffer.height();
  const int tiles_x = (width + tile_ - 1) / tile_, tiles_y = (height + tile_ - 1) / tile_;
  const std::size_t tiles = std::size_t(tiles_x) * tiles_y;
  workspace.tile_dots.resize(tiles);
  workspace.tile_faces.resize(tiles);
  for (auto& bin : workspace.tile_dots) bin.clear();
  for (auto& bin : workspace.tile_faces) bin.clear();
  // Faces are binned far to near by mean depth, so that each pixel's fragments arrive nearly in
  // depth order and the A-buffer's sort has little to do (the sort still decides the order).
  std::vector<std::uint32_t>& by_depth = workspace.faces_by_depth;
  by_depth.resize(workspace.faces.size());
  for (std::size_t f = 0; f < by_depth.size(); ++f) by_depth[f] = static_cast<std::uint32_t>(f);
  std::sort(by_depth.begin(), by_depth.end(), [&](std::uint32_t p, std::uint32_t q) {
    const float dp = workspace.faces[p].depth, dq = workspace.faces[q].depth;
    return dp > dq || (dp == dq && workspace.face_order[p] < workspace.face_order[q]);
  });
  for (const std::uint32_t f : by_depth) {
    const PreparedFace& face = workspace.faces[f];
    const int x0 = std::clamp(static_cast<int>(face.x0) / tile_, 0, tiles_x - 1);
    const int x1 = std::clamp(static_cast<int>(face.x1) / tile_, 0, tiles_x - 1);
    const int y0 = std::clamp(static_cast<int>(face.y0) / tile_, 0, tiles_y - 1);
    const int y1 = std::clamp(static_cast<int>(face.y1) / tile_, 0, tiles_y - 1);
    for (int ty = y0; ty <= y1; ++ty)
      for (int tx = x0; tx <= x1; ++tx)
        workspace.tile_faces[std::size_t(ty) * tiles_x + tx].push_back(f);
  }

  // Trail dots: binned here, drawn by the first pass.
  collect_trail_dots(frame, workspace);
  for (std::size_t i = 0; i < workspace.trail_dots.size(); ++i) {
    const TrailDot& dot = workspace.trail_dots[i];
    if (covers_nothing(*dot.profile)) continue;
    const auto s = prepare_stroke(width, height, *dot.profile, dot.centre, dot.centre);
    if (!s) continue;
    for_each_tile(*s, tile_, tiles_x, tiles_y, [&](int tx, int ty) {
      workspace.tile_dots[std::size_t(ty) * tiles_x + tx].push_back(static_cast<std::uint32_t>(i));
    });
  }

  // Draw: tile by tile (tiles share no pixel, so any number of threads may draw them). Worker 0
  // uses the workspace's scratch, the others one of their own. Each tile first restores the
  // pixels the framebuffer's previous frame drew there (its dirty set, framebuffer.h) to the
  // background; a new background makes every pixel dirty here, before the tiles start.
  framebuffer.set_background(background());
  const int workers = parallel_workers(tiles + 1, std::max(1, threads));  // + 1: the next pass
  std::vector<std::vector<double>> scratch(static_cast<std::size_t>(std::max(1, threads) - 1));
  std::vector<std::vector<double>*> worker_scratch{&workspace.scratch};
  for (auto& s : scratch) worker_scratch.push_back(&s);
  const bool faces = !workspace.faces.empty();
  if (faces && workspace.fragments.size() < static_cast<std::size_t>(workers))
    workspace.fragments.resize(static_cast<std::size_t>(workers));
  if (faces && one_face_color_ &&
      workspace.transmittance.size() < static_cast<std::size_t>(workers))
    workspace.transmittance.resize(static_cast<std::size_t>(workers));
  FragmentBuffer no_fragments;
  FaceTransmittance no_transmittance;
  const bool stroke_planes = one_stroke_color_ && !framebuffer.has_depth();
  if (stroke_planes) {
    const std::size_t floats = 2 * std::size_t(tile_) * tile_;
    if (workspace.stroke_transmittance.size() < static_cast<std::size_t>(workers))
      workspace.stroke_transmittance.resize(static_cast<std::size_t>(workers));
    for (auto& planes : workspace.stroke_transmittance)
      if (planes.size() != floats) planes.assign(floats, 1.0f);
    workspace.carried_transmittance.resize(tiles);  // each tile's planes: when first used
    for (auto& carried : workspace.carried_transmittance) {
      if (!carried.pending) continue;  // a frame that stopped part-way (an exception)
      std::fill(carried.planes.begin(), carried.planes.end(), 1.0f);
      carried.pending = false;
    }
  }
  workspace.opaque_before.reset(width, height);
  workspace.strokes_hidden = 0;
  // After each pass: the carried tiles' opaque blocks, for binning the pass after next (the next
  // is binned while this one is drawn, against what the one before left).
  const auto keep_opaque_blocks = [&] {
    if (!stroke_planes) return;
    for (const FrameWorkspace::CarriedTransmittance& carried : workspace.carried_transmittance)
      if (carried.pending && carried.opaque) workspace.opaque_before.add(*carried.opaque);
  };

  // The strokes in passes of kPreparedLimit, in drawing order, each binned and then drawn tile by
  // tile: every pixel still sees every stroke in drawing order. A tile with faces composites all
  // its strokes with its faces at once (the A-buffer), so with faces there is one pass, and past
  // kPreparedLimit its strokes are prepared again while drawing (for_each_binned).
  // The first pass is binned on every thread; each later one in parts, tasks among the tiles of
  // the pass before (into the other BinnedPass): while a thread draws a pass's heaviest tile, the
  // others bin the next pass. Binning's result does not depend on where or when it runs (the
  // opaque blocks it skips by are those the pass before the one being drawn left).
  const std::size_t count = draw_count(workspace);
  const std::size_t pass = faces ? std::max<std::size_t>(count, 1) : kPreparedLimit;
  const std::size_t passes = std::max<std::size_t>(1, (count + pass - 1) / pass);
  // Each later pass is binned in parts, a task each: while one thread draws the pass's heaviest
  // tile, the others bin, and every thread joins the binning when its tiles are done.
  const std::size_t parts = 2 * static_cast<std::size_t>(std::max(1, threads));
  const auto bin_part = [&](std::size_t first, std::size_t part, std::size_t of,
                            FrameWorkspace::BinnedPass& out,
                            std::span<std::vector<double>* const> own_scratch, int binners) {
    const std::size_t last = std::min(count, first + pass);
    const std::size_t length = (last - first + of - 1) / of;
    const std::size_t begin = std::min(last, first + part * length);
    bin_strokes(begin, std::min(last, begin + length), last - first <= kPreparedLimit, tiles_x,
                tiles_y, workspace, out, own_scratch, binners);
  };
  workspace.drawing = 0;
  workspace.binned[0].resize(1);
  bin_part(0, 0, 1, workspace.binned[0][0], worker_scratch, threads);
  for (std::size_t first = 0; first == 0 || first < count; first += pass) {
    const bool more = first + pass < count;
    std::vector<FrameWorkspace::BinnedPass>& next = workspace.binned[1 - workspace.drawing];
    if (more) next.resize(parts);
    // The tiles with the most strokes (and dots and faces) first, ties in index order: each
    // thread takes the next tile when it is free, so the last ones taken are the lightest and the
    // threads finish together (a longest-first schedule). Tiles share no pixel: the order does
    // not change the picture.
    std::vector<std::uint32_t>& order = workspace.tile_order;
    order.resize(tiles);
    std::vector<std::size_t> load(tiles);
    for (std::size_t t = 0; t < tiles; ++t) {
      order[t] = static_cast<std::uint32_t>(t);
      load[t] = binned_count(workspace, t) +
                (first == 0 ? workspace.tile_dots[t].size() + workspace.tile_faces[t].size() : 0);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t p, std::uint32_t q) { return load[p] > load[q]; });
    // Tasks 1 … parts (right after the heaviest tile) bin the next pass, if there is one.
    const std::size_t binning = more ? parts : 0;
    parallel_for(tiles + binning, std::max(1, threads), nullptr, [&](std::size_t i, int worker) {
      if (i >= 1 && i <= binning) {
        bin_part(first + pass, i - 1, parts, next[i - 1], std::span(&worker_scratch[worker], 1), 1);
        return;
      }
      const std::size_t t = order[i > binning ? i - binning : i];
      const TileBuffers buffers{
          faces ? workspace.fragments[worker] : no_fragments,
          faces && one_face_color_ ? workspace.transmittance[worker] : no_transmittance,
          stroke_planes ? workspace.stroke_transmittance[worker].data() : nullptr,
          stroke_planes && passes > 1 ? &workspace.carried_transmittance[t] : nullptr};
      draw_tile(static_cast<int>(t % tiles_x), static_cast<int>(t / tiles_x), first == 0, !more,
                workspace, framebuffer, *worker_scratch[worker], buffers);
    });
    workspace.drawing = 1 - workspace.drawing;
    if (!more) break;
    for (const FrameWorkspace::BinnedPass& part : workspace.drawn())  // the next pass's
      for (const std::size_t h : part.hidden) workspace.strokes_hidden += h;
    keep_opaque_blocks();
  }
}

void FrameRenderer::bin_strokes(std::size_t first, std::size_t last, bool keep, int tiles_x,
                                int tiles_y, const FrameWorkspace& workspace,
                                FrameWorkspace::BinnedPass& out,
                                std::span<std::vector<double>* const> scratch, int threads) const {
  const int width = scene_.image.width, height = scene_.image.height;
  const std::size_t tiles = std::size_t(tiles_x) * tiles_y;
  const auto prepare = [&](std::size_t pos, std::vector<double>& own_scratch,
                           const CoverageProfile*& profile,
                           std::size_t& hidden) -> std::optional<PreparedStroke> {
    const auto ends = item_stroke(draw_item(workspace, pos), workspace, own_scratch, profile);
    if (!ends || covers_nothing(*profile)) return std::nullopt;
    // Every pixel it could touch is opaque already (a frame of several passes): it is skipped.
    const StrokeEnd &a = ends->first, &b = ends->second;
    if (workspace.opaque_before.covers(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
                                       std::max(a.y, b.y), profile->reach() + kReachMargin)) {
      ++hidden;
      return std::nullopt;
    }
    return prepare_stroke(width, height, *profile, ends->first, ends->second);
  };
  // Each binning worker takes one contiguous part of [first, last); its entries in a tile come
  // after those of the workers before it, so each tile's strokes stay in drawing order.
  const int binners = last - first < kParallelBinning ? 1 : std::max(1, threads);
  const std::size_t part = (last - first + binners - 1) / binners;
  const auto part_range = [&](std::size_t b) {
    return std::pair{std::min(last, first + b * part), std::min(last, first + (b + 1) * part)};
  };
  out.strokes_kept = keep;
  out.pass_first = first;
  out.pass_strokes.resize_uninitialized(keep ? last - first : 0);
  auto& next = out.tile_next;
  next.resize(static_cast<std::size_t>(binners));
  for (auto& counts : next) counts.assign(tiles, 0);
  out.hidden.assign(static_cast<std::size_t>(binners), 0);

  // 1. Prepare every stroke once (kept in pass_strokes) and count each tile's.
  parallel_for(static_cast<std::size_t>(binners), binners, nullptr, [&](std::size_t b, int worker) {
    std::vector<double>& own_scratch = *scratch[static_cast<std::size_t>(worker)];
    std::vector<std::size_t>& counts = next[b];
    const auto [begin, end] = part_range(b);
    for (std::size_t pos = begin; pos < end; ++pos) {
      const CoverageProfile* profile = nullptr;
      const auto s = prepare(pos, own_scratch, profile, out.hidden[b]);
      if (keep) out.pass_strokes[pos - first] = {s ? *s : PreparedStroke{}, s ? profile : nullptr};
      if (!s) continue;
      for_each_tile(*s, tile_, tiles_x, tiles_y,
                    [&](int tx, int ty) { ++counts[std::size_t(ty) * tiles_x + tx]; });
    }
  });
  // 2. Where each tile's entries start, and each worker's within them.
  out.tile_start.resize(tiles + 1);
  std::size_t total = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    out.tile_start[t] = total;
    for (auto& counts : next) total += std::exchange(counts[t], total);
  }
  out.tile_start[tiles] = total;
  out.binned_positions.resize_uninitialized(total);
  // 3. Every stroke's position into its tiles' entries.
  parallel_for(static_cast<std::size_t>(binners), binners, nullptr, [&](std::size_t b, int worker) {
    std::vector<double>& own_scratch = *scratch[static_cast<std::size_t>(worker)];
    std::vector<std::size_t>& entry = next[b];
    const auto [begin, end] = part_range(b);
    for (std::size_t pos = begin; pos < end; ++pos) {
      std::optional<PreparedStroke> s;
      const CoverageProfile* profile = nullptr;
      if (keep) {
        const FrameWorkspace::BinnedStroke& p = out.pass_strokes[pos - first];
        if (p.profile) s = p.stroke, profile = p.profile;
      } else {  // not kept (a pass too long to keep): prepared again, as the tiles will do
        std::size_t hidden_again = 0;
        s = prepare(pos, own_scratch, profile, hidden_again);
      }
      if (!s) continue;
      for_each_tile(*s, tile_, tiles_x, tiles_y, [&](int tx, int ty) {
        out.binned_positions[entry[std::size_t(ty) * tiles_x + tx]++] =
            static_cast<std::uint32_t>(pos);
      });
    }
  });
}

template <class Fn>
void FrameRenderer::for_each_binned(const FrameWorkspace& workspace, std::size_t tile,
                                    std::vector<double>& scratch, Fn&& fn) const {
  for (const FrameWorkspace::BinnedPass& part : workspace.drawn())
    for_each_binned_in(part, workspace, tile, scratch, fn);
}

template <class Fn>
void FrameRenderer::for_each_binned_in(const FrameWorkspace::BinnedPass& binned,
                                       const FrameWorkspace& workspace, std::size_t tile,
                                       std::vector<double>& scratch, Fn& fn) const {
  const std::size_t begin = binned.tile_start[tile], end = binned.tile_start[tile + 1];
  if (binned.strokes_kept) {
    // The tile's strokes are scattered through pass_strokes (in increasing order): each is
    // fetched a few strokes ahead, while the ones before it are drawn.
    constexpr std::size_t kAhead = 4;
    const FrameWorkspace::BinnedStroke* strokes = binned.pass_strokes.data();
    const std::size_t first = binned.pass_first;
    for (std::size_t k = begin; k < end; ++k) {
      if (k + kAhead < end)
        __builtin_prefetch(strokes + (binned.binned_positions[k + kAhead] - first));
      const std::uint32_t pos = binned.binned_positions[k];
      const FrameWorkspace::BinnedStroke& b = strokes[pos - first];
      fn(pos, b.stroke, *b.profile);
    }
    return;
  }
  const int width = scene_.image.width, height = scene_.image.height;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t pos = binned.binned_positions[k];
    const CoverageProfile* profile = nullptr;
    const auto ends = item_stroke(draw_item(workspace, pos), workspace, scratch, profile);
    NDR_DCHECK(ends);  // binned strokes are visible
    if (!ends) continue;
    if (const auto s = prepare_stroke(width, height, *profile, ends->first, ends->second))
      fn(pos, *s, *profile);
  }
}

void FrameRenderer::draw_tile(int tx, int ty, bool first_pass, bool last_pass,
                              const FrameWorkspace& workspace, Framebuffer& framebuffer,
                              std::vector<double>& scratch, const TileBuffers& buffers) const {
  const int width = framebuffer.width(), height = framebuffer.height();
  const int tiles_x = (width + tile_ - 1) / tile_;
  const PixelRect rect{tx * tile_, ty * tile_, std::min(width, (tx + 1) * tile_),
                       std::min(height, (ty + 1) * tile_)};
  const std::size_t tile = std::size_t(ty) * tiles_x + tx;
  const std::size_t dots = first_pass ? workspace.tile_dots[tile].size() : 0;
  const std::size_t strokes = binned_count(workspace, tile);
  // Past kMarkTileStrokes strokes and dots the tile is marked whole: so many cover most of it,
  // and marking each one's rows would cost more than restoring the few pixels they leave clean.
  const bool marked = dots + strokes > mark_tile_strokes();
  // Many strokes of one straight colour: each multiplies the pixels' transmittance, and the tile
  // composites once (stroke_transmittance.h) — onto the background, when nothing else is drawn
  // in the tile before them (then the tile is not restored first: every pixel is written).
  // In a frame of several passes, a tile that has begun a transmittance keeps it to its last pass.
  FrameWorkspace::CarriedTransmittance* const carried = buffers.carried;
  const bool carrying = carried && carried->pending;
  const bool transmittance = carrying || (marked && buffers.stroke_transmittance);
  const bool onto_background =
      carrying ? carried->onto_background
               : transmittance && first_pass && dots == 0 && workspace.tile_faces[tile].empty();
  if (first_pass && !onto_background) framebuffer.restore(rect.x0, rect.y0, rect.x1, rect.y1);
  if (marked || transmittance) framebuffer.mark_dirty(rect.x0, rect.y0, rect.x1, rect.y1);
  if (first_pass) {
    for (std::uint32_t i : workspace.tile_dots[tile]) {
      const TrailDot& dot = workspace.trail_dots[i];
      if (const auto s = prepare_stroke(width, height, *dot.profile, dot.centre, dot.centre)) {
        fill_stroke(framebuffer, *dot.profile, *s, rect, marked);
      }
    }
    if (!workspace.tile_faces[tile].empty()) {
      // The A-buffer and the faces' transmittance write wherever a fragment lands: the whole
      // tile may be drawn.
      framebuffer.mark_dirty(rect.x0, rect.y0, rect.x1, rect.y1);
      draw_tile_fragments(tile, rect, workspace, framebuffer, scratch, buffers);
      return;
    }
  }
  if (transmittance) {
    // Strokes that would only touch pixels already opaque to float rounding are skipped
    // (OpaqueBlocks, rescanned every kOpaqueRescan strokes).
    float* plane_floats = buffers.stroke_transmittance;
    std::optional<OpaqueBlocks> own_opaque;
    std::optional<OpaqueBlocks>* opaque_blocks = &own_opaque;
    if (carried) {
      const std::size_t floats = 2 * std::size_t(tile_) * tile_;
      if (carried->planes.size() != floats) carried->planes.assign(floats, 1.0f);
      if (!carried->pending) {
        carried->pending = true;
        carried->onto_background = onto_background;
        carried->opaque.reset();
      }
      plane_floats = carried->planes.data();
      opaque_blocks = &carried->opaque;
    }
    const TransmittancePlanes planes{plane_floats, plane_floats + std::size_t(tile_) * tile_, rect};
    if (!*opaque_blocks) opaque_blocks->emplace(rect);
    OpaqueBlocks& opaque = **opaque_blocks;
    std::size_t until_scan = kOpaqueRescan;
    for_each_binned(workspace, tile, scratch,
                    [&](std::uint32_t, const PreparedStroke& s, const CoverageProfile& profile) {
                      if (--until_scan == 0) opaque.scan(planes), until_scan = kOpaqueRescan;
                      if (opaque.covers(s)) return;
                      fill_stroke_transmittance(planes, profile, s, opaque.masks());
                    });
    if (!carried || last_pass) {
      resolve_stroke_transmittance(planes, framebuffer, *one_stroke_color_, onto_background);
      if (carried) carried->pending = false;
    } else {
      opaque.scan(planes);  // for the next pass, from the first stroke
    }
    return;
  }
  for_each_binned(workspace, tile, scratch,
                  [&](std::uint32_t, const PreparedStroke& s, const CoverageProfile& profile) {
                    fill_stroke(framebuffer, profile, s, rect, marked);
                  });
}

void FrameRenderer::draw_tile_fragments(std::size_t tile, const PixelRect& rect,
                                        const FrameWorkspace& workspace, Framebuffer& framebuffer,
                                        std::vector<double>& scratch,
                                        const TileBuffers& buffers) const {
  int band_height = rect.y1 - rect.y0;
  for (int y = rect.y0; y < rect.y1;) {
    const PixelRect band{rect.x0, y, rect.x1, std::min(rect.y1, y + band_height)};
    const bool filled =
        one_face_color_
            ? fill_band_transmittance(tile, band, workspace, framebuffer, scratch, buffers)
            : fill_band(tile, band, workspace, framebuffer, scratch, buffers.fragments);
    if (!filled && band_height > 1) {
      band_height = std::max(1, band_height / 2);  // too many fragments: a thinner band
      continue;
    }
    // The two touch disjoint pixels: the fragments those with a stroke, the transmittance the
    // others.
    buffers.fragments.resolve(framebuffer);
    if (one_face_color_) buffers.transmittance.resolve(framebuffer, *one_face_color_);
    y = band.y1;
  }
}

bool FrameRenderer::fill_band_transmittance(std::size_t tile, const PixelRect& band,
                                            const FrameWorkspace& workspace,
                                            Framebuffer& framebuffer, std::vector<double>& scratch,
                                            const TileBuffers& buffers) const {
  FragmentBuffer& fragments = buffers.fragments;
  FaceTransmittance& transmittance = buffers.transmittance;
  const bool single_row = band.y1 - band.y0 == 1;
  fragments.begin(band);
  transmittance.begin(band, framebuffer.has_depth());
  if (!add_band_strokes(tile, band, workspace, framebuffer, scratch, fragments)) return false;
  transmittance.mark_strokes(fragments);
  for (const std::uint32_t f : workspace.tile_faces[tile]) {
    fragments.set_source(workspace.face_order[f], 0.0f);
    transmittance.fill_face(workspace.faces[f], workspace.face_sides.data(), fragments);
    if (!single_row && fragments.size() > FragmentBuffer::kMaxBandFragments) return false;
  }
  return true;
}

bool FrameRenderer::fill_band(std::size_t tile, const PixelRect& band,
                              const FrameWorkspace& workspace, Framebuffer& framebuffer,
                              std::vector<double>& scratch, FragmentBuffer& fragments) const {
  const bool single_row = band.y1 - band.y0 == 1;
  const auto full = [&] {
    return !single_row && fragments.size() > FragmentBuffer::kMaxBandFragments;
  };
  fragments.begin(band);
  for (const std::uint32_t f : workspace.tile_faces[tile]) {
    fragments.set_source(workspace.face_order[f], 0.0f);
    fill_face(workspace.faces[f], workspace.face_sides.data(), band, fragments);
    if (full()) return false;
  }
  return add_band_strokes(tile, band, workspace, framebuffer, scratch, fragments);
}

bool FrameRenderer::add_band_strokes(std::size_t tile, const PixelRect& band,
                                     const FrameWorkspace& workspace, Framebuffer& framebuffer,
                                     std::vector<double>& scratch,
                                     FragmentBuffer& fragments) const {
  const bool single_row = band.y1 - band.y0 == 1;
  const auto full = [&] {
    return !single_row && fragments.size() > FragmentBuffer::kMaxBandFragments;
  };
  const float bias =
      static_cast<float>(kStrokeDepthBias * (framing_.depth_far - framing_.depth_near));
  bool within_limit = true;
  for_each_binned(workspace, tile, scratch,
                  [&](std::uint32_t pos, const PreparedStroke& s, const CoverageProfile& profile) {
                    if (!within_limit) return;
                    // After every face at equal keys: strokes are drawn over the faces they lie
                    // on.
                    fragments.set_source(0x80000000u + pos, std::max(0.0f, bias));
                    collect_stroke(framebuffer, profile, s, band, fragments);
                    if (full()) within_limit = false;
                  });
  return within_limit;
}

}  // namespace ndr
