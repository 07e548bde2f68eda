#include <ndrender/core/parallel_for.h>
#include <ndrender/raster/compositor.h>
#include <ndrender/raster/tile_scheduler.h>

#include <algorithm>
#include <utility>

namespace ndr {

namespace {

// An anti-aliased stroke of width 0 covers nothing: c(d) = ∫_{d−0}^{d+0} k(s) ds = 0 at every d
// (coverage_profile.h; only the aliased quality 0 draws it one pixel wide). Its pixels would get
// "over" with α = 0, which leaves them as they are, so it need not be binned.
bool covers_nothing(const CoverageProfile& profile) {
  return profile.half_width() == 0 && profile.quality() != 0;
}

// Binning tests a stroke's reach against the opaque blocks from its ends in double, before
// prepare_stroke rounds them to float: this much more reach covers that rounding (< 10⁻³ px for
// any picture a float can address to a pixel).
constexpr double kReachMargin = 1.0 / 64;

}  // namespace

void TileScheduler::bin_dots_and_faces(const DrawList& list, BinnedFrame& bins) {
  const TileGrid& grid = bins.grid;
  const std::size_t tiles = grid.count();
  bins.tile_dots.resize(tiles);
  bins.tile_faces.resize(tiles);
  for (auto& bin : bins.tile_dots) bin.clear();
  for (auto& bin : bins.tile_faces) bin.clear();
  // Faces are binned far to near by mean depth, so that each pixel's fragments arrive nearly in
  // depth order and the A-buffer's sort has little to do (the sort still decides the order).
  std::vector<std::uint32_t>& by_depth = bins.faces_by_depth;
  by_depth.resize(list.faces.size());
  for (std::size_t f = 0; f < by_depth.size(); ++f) by_depth[f] = static_cast<std::uint32_t>(f);
  std::sort(by_depth.begin(), by_depth.end(), [&](std::uint32_t p, std::uint32_t q) {
    const float dp = list.faces[p].depth, dq = list.faces[q].depth;
    return dp > dq || (dp == dq && list.face_order[p] < list.face_order[q]);
  });
  for (const std::uint32_t f : by_depth) {
    const PreparedFace& face = list.faces[f];
    const int x0 = std::clamp(static_cast<int>(face.x0) / grid.size, 0, grid.tiles_x - 1);
    const int x1 = std::clamp(static_cast<int>(face.x1) / grid.size, 0, grid.tiles_x - 1);
    const int y0 = std::clamp(static_cast<int>(face.y0) / grid.size, 0, grid.tiles_y - 1);
    const int y1 = std::clamp(static_cast<int>(face.y1) / grid.size, 0, grid.tiles_y - 1);
    for (int ty = y0; ty <= y1; ++ty)
      for (int tx = x0; tx <= x1; ++tx)
        bins.tile_faces[std::size_t(ty) * grid.tiles_x + tx].push_back(f);
  }
  for (std::size_t i = 0; i < list.trail_dots.size(); ++i) {
    const TrailDot& dot = list.trail_dots[i];
    if (covers_nothing(*dot.profile)) continue;
    const auto s = prepare_stroke(grid.width, grid.height, *dot.profile, dot.centre, dot.centre);
    if (!s) continue;
    for_each_tile(*s, grid.size, grid.tiles_x, grid.tiles_y, [&](int tx, int ty) {
      bins.tile_dots[std::size_t(ty) * grid.tiles_x + tx].push_back(static_cast<std::uint32_t>(i));
    });
  }
}

void TileScheduler::order_tiles(BinnedFrame& bins, bool first_pass) {
  const std::size_t tiles = bins.grid.count();
  std::vector<std::uint32_t>& order = bins.tile_order;
  order.resize(tiles);
  std::vector<std::size_t> load(tiles);
  for (std::size_t t = 0; t < tiles; ++t) {
    order[t] = static_cast<std::uint32_t>(t);
    load[t] = bins.stroke_count(t) +
              (first_pass ? bins.tile_dots[t].size() + bins.tile_faces[t].size() : 0);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return load[p] > load[q]; });
}

void TileScheduler::run(const DrawList& list, const Compositor& compositor, int tile_size,
                        BinnedFrame& bins, CompositorBuffers& buffers, Framebuffer& framebuffer,
                        int threads, const std::atomic<bool>* cancel) {
  threads = std::max(1, threads);
  bins.grid = TileGrid(tile_size, framebuffer.width(), framebuffer.height());
  const std::size_t tiles = bins.grid.count();
  bin_dots_and_faces(list, bins);
  bins.opaque_before.reset(framebuffer.width(), framebuffer.height());
  bins.strokes_hidden = 0;

  const int workers = parallel_workers(tiles + 1, threads);  // + 1: the next pass
  if (bins.scratch.size() < static_cast<std::size_t>(threads))
    bins.scratch.resize(static_cast<std::size_t>(threads));
  std::vector<std::vector<double>*> worker_scratch;
  for (auto& s : bins.scratch) worker_scratch.push_back(&s);

  // The strokes in passes of kPassStrokes, in drawing order (with faces, one pass: past
  // kPassStrokes its tiles prepare their strokes again while drawing, TileStrokes).
  const bool faces = !list.faces.empty();
  const std::size_t count = list.size();
  const std::size_t pass = faces ? std::max<std::size_t>(count, 1) : kPassStrokes;
  const std::size_t passes = std::max<std::size_t>(1, (count + pass - 1) / pass);
  compositor.begin_frame(bins.grid, passes, workers, buffers);
  // Each later pass is binned in parts, a task each.
  const std::size_t parts = 2 * static_cast<std::size_t>(threads);
  const auto bin_part = [&](std::size_t first, std::size_t part, std::size_t of, BinnedPass& out,
                            std::span<std::vector<double>* const> own_scratch, int binners) {
    const std::size_t last = std::min(count, first + pass);
    const std::size_t length = (last - first + of - 1) / of;
    const std::size_t begin = std::min(last, first + part * length);
    bin_strokes(begin, std::min(last, begin + length), last - first <= kPassStrokes, list, bins,
                out, own_scratch, binners);
  };
  bins.drawing = 0;
  bins.binned[0].resize(1);
  bin_part(0, 0, 1, bins.binned[0][0], worker_scratch, threads);
  for (std::size_t first = 0; first == 0 || first < count; first += pass) {
    const bool more = first + pass < count;
    std::vector<BinnedPass>& next = bins.binned[1 - bins.drawing];
    if (more) next.resize(parts);
    order_tiles(bins, first == 0);
    // Tasks 1 … parts (right after the heaviest tile) bin the next pass, if there is one.
    const std::size_t binning = more ? parts : 0;
    parallel_for(tiles + binning, threads, cancel, [&](std::size_t i, int worker) {
      if (i >= 1 && i <= binning) {
        bin_part(first + pass, i - 1, parts, next[i - 1], std::span(&worker_scratch[worker], 1), 1);
        return;
      }
      const std::size_t t = bins.tile_order[i > binning ? i - binning : i];
      const TileJob job{t, bins.grid.rect(t), first == 0, !more, passes > 1, worker};
      const TileInput in{list, bins, job, *worker_scratch[worker]};
      compositor.draw_tile(in, framebuffer, buffers);
    });
    bins.drawing = 1 - bins.drawing;
    if (!more || (cancel && cancel->load())) break;
    for (const BinnedPass& part : bins.drawn())  // the next pass's
      for (const std::size_t h : part.hidden) bins.strokes_hidden += h;
    // After each pass: the compositor's opaque blocks, for binning the pass after next (the next
    // is binned while this one is drawn, against what the one before left).
    compositor.end_pass(buffers, bins);
  }
}

void TileScheduler::bin_strokes(std::size_t first, std::size_t last, bool keep,
                                const DrawList& list, const BinnedFrame& bins, BinnedPass& out,
                                std::span<std::vector<double>* const> scratch, int threads) {
  const ImageSettings& image = list.items->scene().image;
  const int width = image.width, height = image.height;
  const TileGrid& grid = bins.grid;
  const std::size_t tiles = grid.count();
  const auto prepare = [&](std::size_t pos, std::vector<double>& own_scratch,
                           const CoverageProfile*& profile,
                           std::size_t& hidden) -> std::optional<PreparedStroke> {
    const auto ends = list.stroke(pos, own_scratch, profile);
    if (!ends || covers_nothing(*profile)) return std::nullopt;
    // Every pixel it could touch is opaque already (a frame of several passes): it is skipped.
    const StrokeEnd &a = ends->first, &b = ends->second;
    if (bins.opaque_before.covers(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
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
      for_each_tile(*s, grid.size, grid.tiles_x, grid.tiles_y,
                    [&](int tx, int ty) { ++counts[std::size_t(ty) * grid.tiles_x + tx]; });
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
        const BinnedStroke& p = out.pass_strokes[pos - first];
        if (p.profile) s = p.stroke, profile = p.profile;
      } else {  // not kept (a pass too long to keep): prepared again, as the tiles will do
        std::size_t hidden_again = 0;
        s = prepare(pos, own_scratch, profile, hidden_again);
      }
      if (!s) continue;
      for_each_tile(*s, grid.size, grid.tiles_x, grid.tiles_y, [&](int tx, int ty) {
        out.binned_positions[entry[std::size_t(ty) * grid.tiles_x + tx]++] =
            static_cast<std::uint32_t>(pos);
      });
    }
  });
}

}  // namespace ndr
