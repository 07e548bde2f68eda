#include <ndrender/core/error.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/raster/compositor.h>
#include <ndrender/raster/dot_splats.h>
#include <ndrender/raster/scanlines.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace ndr {

std::uint32_t depth_key(float depth) {
  std::uint32_t bits = 0;
  const float d = depth + 0.0f;  // −0 → +0
  std::memcpy(&bits, &d, sizeof bits);
  // Ascending order of depths as unsigned integers, then reversed.
  const std::uint32_t ascending = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  return ~ascending;
}

float key_depth(std::uint32_t key) {
  const std::uint32_t ascending = ~key;
  const std::uint32_t bits = (ascending & 0x80000000u) ? (ascending & 0x7fffffffu) : ~ascending;
  float d = 0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

void radix_sort_keys(std::uint64_t* entries, std::uint64_t* scratch, std::size_t count) {
  constexpr int kDigits = 4;
  std::array<std::array<std::size_t, 256>, kDigits> counts{};
  for (std::size_t i = 0; i < count; ++i) {
    const auto key = static_cast<std::uint32_t>(entries[i] >> 32);
    for (int d = 0; d < kDigits; ++d) ++counts[d][(key >> (8 * d)) & 0xff];
  }
  std::uint64_t* from = entries;
  std::uint64_t* to = scratch;
  for (int d = 0; d < kDigits; ++d) {
    std::array<std::size_t, 256>& c = counts[d];
    const int shift = 32 + 8 * d;
    if (count == 0 || c[(from[0] >> shift) & 0xff] == count) continue;  // one digit for all
    std::size_t total = 0;
    for (std::size_t& n : c) total += std::exchange(n, total);
    for (std::size_t i = 0; i < count; ++i) to[c[(from[i] >> shift) & 0xff]++] = from[i];
    std::swap(from, to);
  }
  if (from != entries) std::copy(from, from + count, entries);
}

namespace {

// As the tile scheduler's binning: an anti-aliased dot of radius 0 covers nothing.
bool covers_nothing(const CoverageProfile& profile) {
  return profile.half_width() == 0 && profile.quality() != 0;
}

// A tile's splats go "under" a layer of their own when they cover more than this many times its
// pixels on average (the layer's set-up and its compositing cost about one more coat of dots).
constexpr float kUnderOverdraw = 3.0f;
constexpr float kPi = 3.14159265f;

// Below this many dots one worker bins them all.
constexpr std::size_t kParallelDots = std::size_t{1} << 14;

// The splat's stroke as prepare_stroke gave it for a dot (a == b).
PreparedStroke prepared(const Splat& d, std::uint32_t key) {
  PreparedStroke s;
  s.ax = d.x;
  s.ay = d.y;
  s.c0 = d.color;
  s.z0 = key_depth(key);
  s.reach = d.profile->reach();
  return s;
}

// prepare_stroke(width, height, profile, dot, dot) as a splat, with the same operations for a
// segment of length 0 (t0 = 0, every difference 0), and its depth's key; false when it returns
// nullopt.
bool prepare_dot(int width, int height, const CoverageProfile& profile, const StrokeEnd& a,
                 Splat& out, std::uint32_t& key) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y)) return false;
  const double grow = profile.reach() + 1.0;
  if (!(a.x >= -grow && a.x <= width + grow) || !(a.y >= -grow && a.y <= height + grow))
    return false;
  out.x = static_cast<float>(a.x + 0.0);
  out.y = static_cast<float>(a.y + 0.0);
  out.color = {a.color.r + 0.0f, a.color.g + 0.0f, a.color.b + 0.0f, a.color.a + 0.0f};
  key = depth_key(a.depth + 0.0f);
  out.profile = &profile;
  return true;
}

// Bins every dot of the list into the tiles it may touch, on up to `threads` workers, each a
// contiguous part of the dots in scene order.
void bin_splats(const DrawList& list, DotBins& bins, int width, int height, int threads) {
  const DrawItems& items = *list.items;
  const Scene& scene = items.scene();
  const TileGrid& grid = bins.grid;
  const auto objects = static_cast<int>(scene.objects.size());
  std::vector<std::size_t> first(1, 0);  // the first dot of each object, and the count last
  for (int o = 0; o < objects; ++o) {
    const std::size_t n = scene.objects[o].draws_dots() ? list.geometry.vertices(o).size() : 0;
    first.push_back(first.back() + n);
  }
  const std::size_t dots = first.back();
  NDR_DCHECK(dots <= UINT32_MAX);  // mesh_limits.h: at most 2²⁴ vertices
  const int binners = dots < kParallelDots ? 1 : std::clamp(threads, 1, kMaxBinners);
  bins.splats.resize_uninitialized(dots);
  bins.entries.resize(static_cast<std::size_t>(binners));
  for (auto& worker : bins.entries) {
    worker.resize(grid.count());
    for (auto& tile : worker) tile.clear();
  }
  const std::size_t part = (dots + binners - 1) / binners;
  parallel_for(static_cast<std::size_t>(binners), binners, nullptr, [&](std::size_t b, int) {
    std::vector<std::vector<std::uint64_t>>& out = bins.entries[b];
    const std::size_t begin = std::min(dots, b * part), end = std::min(dots, (b + 1) * part);
    for (int o = 0; o < objects; ++o) {
      const std::size_t lo = std::max(begin, first[o]), hi = std::min(end, first[o + 1]);
      if (lo >= hi) continue;
      items.for_each_vertex_dot(
          list, o, lo - first[o], hi - first[o],
          [&](std::size_t v, const StrokeEnd& dot, const CoverageProfile& profile) {
            if (covers_nothing(profile)) return;
            Splat splat;
            std::uint32_t key = 0;
            if (!prepare_dot(width, height, profile, dot, splat, key)) return;
            const std::size_t index = first[o] + v;
            bins.splats[index] = splat;
            const std::uint64_t entry = (std::uint64_t{key} << 32) | index;
            // for_each_tile's tiles for a dot (dy = 0: every row of tiles the same columns).
            const float reach = profile.reach(), tile = static_cast<float>(grid.size);
            const int row_lo = std::max(0, static_cast<int>(std::floor((splat.y - reach) / tile)));
            const int row_hi =
                std::min(grid.tiles_y - 1, static_cast<int>(std::floor((splat.y + reach) / tile)));
            const int col_lo = std::max(0, static_cast<int>(std::floor((splat.x - reach) / tile)));
            const int col_hi =
                std::min(grid.tiles_x - 1, static_cast<int>(std::floor((splat.x + reach) / tile)));
            for (int ty = row_lo; ty <= row_hi; ++ty)
              for (int tx = col_lo; tx <= col_hi; ++tx)
                out[std::size_t(ty) * grid.tiles_x + tx].push_back(entry);
          });
    }
  });
}

void bin_trail_dots(const DrawList& list, DotBins& bins) {
  const TileGrid& grid = bins.grid;
  bins.trail_dots.resize(grid.count());
  for (auto& bin : bins.trail_dots) bin.clear();
  for (std::size_t i = 0; i < list.trail_dots.size(); ++i) {
    const TrailDot& dot = list.trail_dots[i];
    if (covers_nothing(*dot.profile)) continue;
    const auto s = prepare_stroke(grid.width, grid.height, *dot.profile, dot.centre, dot.centre);
    if (!s) continue;
    for_each_tile(*s, grid.size, grid.tiles_x, grid.tiles_y, [&](int tx, int ty) {
      bins.trail_dots[std::size_t(ty) * grid.tiles_x + tx].push_back(static_cast<std::uint32_t>(i));
    });
  }
}

// One tile: restored, its trail dots, then its splats far to near.
void draw_tile(const DrawList& list, DotBins& bins, std::size_t tile, int worker, Framebuffer& fb,
               float skip) {
  const PixelRect rect = bins.grid.rect(tile);
  std::size_t count = 0;
  for (const auto& part : bins.entries) count += part[tile].size();
  const std::vector<std::uint32_t>& trail = bins.trail_dots[tile];
  const bool marked = trail.size() + count > mark_tile_strokes(bins.grid);
  fb.restore(rect.x0, rect.y0, rect.x1, rect.y1);
  if (marked) fb.mark_dirty(rect.x0, rect.y0, rect.x1, rect.y1);
  for (const std::uint32_t i : trail) {
    const TrailDot& dot = list.trail_dots[i];
    if (const auto s =
            prepare_stroke(fb.width(), fb.height(), *dot.profile, dot.centre, dot.centre))
      fill_stroke(fb, *dot.profile, *s, rect, marked);
  }
  if (count == 0) return;
  const auto w = static_cast<std::size_t>(worker);
  ScratchArray<std::uint64_t>& order = bins.order[w];
  ScratchArray<std::uint64_t>& scratch = bins.order_scratch[w];
  order.resize_uninitialized(count);
  scratch.resize_uninitialized(count);
  std::uint64_t* end = order.data();
  for (const auto& part : bins.entries) end = std::copy(part[tile].begin(), part[tile].end(), end);
  radix_sort_keys(order.data(), scratch.data(), count);
  const Splat* splats = bins.splats.data();
  if (marked && !fb.has_depth()) {
    // The splats in order, gathered by one loop of independent loads (the kernels then read
    // them in sequence instead of waiting for each), and the pixels they cover.
    ScratchArray<Splat>& sorted = bins.sorted[w];
    sorted.resize_uninitialized(count);
    float area = 0;
    for (std::size_t i = 0; i < count; ++i) {
      sorted[i] = splats[static_cast<std::uint32_t>(order[i])];
      area += sorted[i].profile->reach_squared();
    }
    const auto pixels =
        static_cast<float>(rect.x1 - rect.x0) * static_cast<float>(rect.y1 - rect.y0);
    if (kPi * area > kUnderOverdraw * pixels) {
      static const DrawSplatsUnder under = draw_splats_under_kernel();
      under(bins.layers[w], sorted.data(), count, rect, skip);
      composite_layer(bins.layers[w], fb, rect);
    } else {
      static const DrawSplatsOver over = draw_splats_over_kernel();
      over(fb, sorted.data(), count, rect);
    }
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Splat& d = splats[static_cast<std::uint32_t>(order[i])];
    fill_stroke(fb, *d.profile, prepared(d, static_cast<std::uint32_t>(order[i] >> 32)), rect,
                marked);
  }
}

}  // namespace

void draw_dot_frame(const DrawList& list, DotBins& bins, Framebuffer& fb, int threads,
                    const std::atomic<bool>* cancel, float skip_transmittance) {
  threads = std::max(1, threads);
  bins.grid = TileGrid(kDotTile, fb.width(), fb.height());
  const std::size_t tiles = bins.grid.count();
  bin_splats(list, bins, fb.width(), fb.height(), threads);
  bin_trail_dots(list, bins);
  // Most splats first (ties in index order), so the threads finish together.
  std::vector<std::size_t> load(tiles, 0);
  for (const auto& part : bins.entries)
    for (std::size_t t = 0; t < tiles; ++t) load[t] += part[t].size();
  bins.tile_order.resize(tiles);
  for (std::size_t t = 0; t < tiles; ++t) bins.tile_order[t] = static_cast<std::uint32_t>(t);
  std::stable_sort(bins.tile_order.begin(), bins.tile_order.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return load[p] > load[q]; });
  const int workers = parallel_workers(tiles, threads);
  bins.order.resize(static_cast<std::size_t>(workers));
  bins.order_scratch.resize(static_cast<std::size_t>(workers));
  bins.layers.resize(static_cast<std::size_t>(workers));
  bins.sorted.resize(static_cast<std::size_t>(workers));
  parallel_for(tiles, workers, cancel, [&](std::size_t i, int worker) {
    draw_tile(list, bins, bins.tile_order[i], worker, fb, skip_transmittance);
  });
}

}  // namespace ndr
