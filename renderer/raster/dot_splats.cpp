#include <ndrender/core/parallel_for.h>
#include <ndrender/core/simd.h>
#include <ndrender/raster/compositor.h>
#include <ndrender/raster/dot_splats.h>
#include <ndrender/raster/scanlines.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#if NDRENDER_X86_SIMD
#include <immintrin.h>
#endif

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

// The most binning workers: each adds a step to finding a tile's splat by its index.
constexpr int kMaxBinners = 4;
// Below this many dots one worker bins them all.
constexpr std::size_t kParallelDots = std::size_t{1} << 14;

// The splat's stroke as prepare_stroke gave it for a dot (a == b).
PreparedStroke prepared(const Splat& d) {
  PreparedStroke s;
  s.ax = d.x;
  s.ay = d.y;
  s.c0 = d.color;
  s.z0 = d.depth;
  s.reach = d.profile->reach();
  return s;
}

// prepare_stroke(width, height, profile, dot, dot) as a splat, with the same operations for a
// segment of length 0 (t0 = 0, every difference 0); false when it returns nullopt.
bool prepare_dot(int width, int height, const CoverageProfile& profile, const StrokeEnd& a,
                 Splat& out) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y)) return false;
  const double grow = profile.reach() + 1.0;
  if (!(a.x >= -grow && a.x <= width + grow) || !(a.y >= -grow && a.y <= height + grow))
    return false;
  out.x = static_cast<float>(a.x + 0.0);
  out.y = static_cast<float>(a.y + 0.0);
  out.color = {a.color.r + 0.0f, a.color.g + 0.0f, a.color.b + 0.0f, a.color.a + 0.0f};
  out.depth = a.depth + 0.0f;
  out.key = depth_key(out.depth);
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
  const int binners = dots < kParallelDots ? 1 : std::clamp(threads, 1, kMaxBinners);
  bins.splats.resize(static_cast<std::size_t>(binners));
  for (auto& worker : bins.splats) {
    worker.resize(grid.count());
    for (auto& tile : worker) tile.clear();
  }
  const std::size_t part = (dots + binners - 1) / binners;
  parallel_for(static_cast<std::size_t>(binners), binners, nullptr, [&](std::size_t b, int) {
    std::vector<std::vector<Splat>>& out = bins.splats[b];
    const std::size_t begin = std::min(dots, b * part), end = std::min(dots, (b + 1) * part);
    for (int o = 0; o < objects; ++o) {
      const std::size_t lo = std::max(begin, first[o]), hi = std::min(end, first[o + 1]);
      if (lo >= hi) continue;
      items.for_each_vertex_dot(
          list, o, lo - first[o], hi - first[o],
          [&](std::size_t, const StrokeEnd& dot, const CoverageProfile& profile) {
            if (covers_nothing(profile)) return;
            Splat splat;
            if (!prepare_dot(width, height, profile, dot, splat)) return;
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
                out[std::size_t(ty) * grid.tiles_x + tx].push_back(splat);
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

// One row's coverages, pixels lo … lo + n − 1 at squared vertical distance py2 from the centre
// (x): the reference's cap, CoverageProfile::at_squared((i + ½ − x)² + py2). `out` has room for
// n rounded up to 8.
struct PortableCoverage {
  static void row(float* out, int lo, int n, float x, float py2,
                  const CoverageProfile::Lookup& lut) {
    for (int k = 0; k < n; ++k) {
      const float px = (lo + k) + 0.5f - x;
      out[k] = lut.at_squared(px * px + py2);
    }
  }
  // "over" of c × coverage[k] onto pixels p … p + 4(n − 1) (scanlines.h's blend).
  static void blend_row(float* p, Float4 c, const float* coverage, int n) {
    for (int k = 0; k < n; ++k) blend(p + 4 * k, c, coverage[k]);
  }
};

#if NDRENDER_X86_SIMD
// The same eight pixels at a time: the same operations in the same order (no FMA: target "avx2"
// alone does not contract), the square roots exact; the table is read by scalar loads (a gather
// measured slower: CPUs with the Gather Data Sampling mitigation microcode it).
struct Avx2Coverage {
  [[gnu::target("avx2")]] static inline void row(float* out, int lo, int n, float x, float py2,
                                                 const CoverageProfile::Lookup& lut) {
    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256 half = _mm256_set1_ps(0.5f), vx = _mm256_set1_ps(x);
    const __m256 vpy2 = _mm256_set1_ps(py2), scale = _mm256_set1_ps(lut.index_scale);
    const __m256i top = _mm256_set1_epi32(CoverageProfile::kTableSize);
    alignas(32) std::int32_t index[8];
    for (int k = 0; k < n; k += 8) {
      const __m256i i = _mm256_add_epi32(_mm256_set1_epi32(lo + k), lanes);
      const __m256 px = _mm256_sub_ps(_mm256_add_ps(_mm256_cvtepi32_ps(i), half), vx);
      const __m256 d = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(px, px), vpy2));
      _mm256_store_si256(reinterpret_cast<__m256i*>(index),
                         _mm256_min_epi32(_mm256_cvttps_epi32(_mm256_mul_ps(d, scale)), top));
      for (int l = 0; l < 8; ++l) out[k + l] = lut.table[index[l]];
    }
  }
  // Two pixels a register, each lane's operations blend()'s: src = c·coverage, then
  // src + dst·(1 − src_α).
  [[gnu::target("avx2")]] static inline void blend_row(float* p, Float4 c, const float* coverage,
                                                       int n) {
    const __m128 c4 = _mm_loadu_ps(reinterpret_cast<const float*>(&c));
    const __m256 c8 = _mm256_set_m128(c4, c4);
    const __m256 one = _mm256_set1_ps(1.0f);
    int k = 0;
    for (; k + 2 <= n; k += 2) {
      const __m256 cov = _mm256_set_m128(_mm_set1_ps(coverage[k + 1]), _mm_set1_ps(coverage[k]));
      const __m256 src = _mm256_mul_ps(c8, cov);
      const __m256 alpha = _mm256_shuffle_ps(src, src, 0xff);
      const __m256 dst = _mm256_loadu_ps(p + 4 * k);
      _mm256_storeu_ps(p + 4 * k,
                       _mm256_add_ps(src, _mm256_mul_ps(dst, _mm256_sub_ps(one, alpha))));
    }
    if (k < n) blend(p + 4 * k, c, coverage[k]);
  }
};
#endif

// One splat into a tile already marked dirty, without a depth plane: the reference's fill_dot
// (scanlines.h) — the same rows, the same chord a row, the same coverage and "over" a pixel. Every
// row's coverages are computed before any pixel is blended, so that their square roots and table
// reads overlap instead of each row waiting for its own.
template <class Coverage>
[[gnu::always_inline]] inline void fill_splat(float* pixels, std::size_t width, const Splat& d,
                                              const CoverageProfile::Lookup& lut, float reach,
                                              const PixelRect& clip) {
  constexpr int kRows = 2 * 16, kColumns = 2 * 16 + 8;  // a reach ≤ kFastReach, rounded up to 8
  const float reach2 = reach * reach;
  const float x_min = clip.x0 - 1.0f, x_max = clip.x1 + 1.0f;
  const int row_lo = std::max(clip.y0, ceil_int(std::max(d.y - reach - 0.5f, clip.y0 - 1.0f)));
  const int row_hi = std::min(clip.y1 - 1, floor_int(std::min(d.y + reach - 0.5f, clip.y1 + 1.0f)));
  const int rows = std::min(kRows, row_hi - row_lo + 1);
  alignas(32) float coverage[kRows][kColumns];
  int lo[kRows], hi[kRows];
  for (int r = 0; r < rows; ++r) {
    const float cy = (row_lo + r) + 0.5f, oy = cy - d.y;
    const float half = std::sqrt(std::max(0.0f, reach2 - oy * oy));
    lo[r] = std::max(clip.x0, ceil_int(std::clamp(d.x - half - 0.5f, x_min, x_max)));
    hi[r] = std::min(clip.x1 - 1, floor_int(std::clamp(d.x + half - 0.5f, x_min, x_max)));
    if (lo[r] <= hi[r]) Coverage::row(coverage[r], lo[r], hi[r] - lo[r] + 1, d.x, oy * oy, lut);
  }
  const Float4 c{d.color.r, d.color.g, d.color.b, d.color.a};
  for (int r = 0; r < rows; ++r) {
    float* p = pixels + (std::size_t(row_lo + r) * width + static_cast<std::size_t>(lo[r])) * 4;
    Coverage::blend_row(p, c, coverage[r], hi[r] - lo[r] + 1);
  }
}

// A tile's splats by their index in it: worker 0's, then worker 1's, ….
struct TileSplats {
  std::array<const Splat*, kMaxBinners> parts{};
  std::array<std::size_t, kMaxBinners> sizes{};
  int count = 0;
  const Splat& operator[](std::size_t i) const {
    int w = 0;
    while (i >= sizes[w]) i -= sizes[w++];
    return parts[w][i];
  }
};

// The sorted splats of a marked tile without a depth plane; wider dots through fill_stroke.
template <class Coverage>
[[gnu::always_inline]] inline void fill_splats(Framebuffer& fb, const TileSplats& splats,
                                               const std::uint64_t* order, std::size_t count,
                                               const PixelRect& rect) {
  float* pixels = fb.data();
  const auto width = static_cast<std::size_t>(fb.width());
  const TileSplats local = splats;  // kept in registers: pixel stores cannot alias a local
  // The profile's values, taken again only when the profile changes (one a cloud, mostly).
  const CoverageProfile* profile = nullptr;
  CoverageProfile::Lookup lut{nullptr, 0.0f};
  float reach = 0.0f;
  constexpr std::size_t kAhead = 8;
  for (std::size_t k = 0; k < count; ++k) {
    if (k + kAhead < count)
      __builtin_prefetch(&local[static_cast<std::uint32_t>(order[k + kAhead])]);
    const Splat& d = local[static_cast<std::uint32_t>(order[k])];
    if (d.profile != profile) {
      profile = d.profile;
      lut = profile->lookup();
      reach = profile->reach();
    }
    if (reach <= kFastReach) {
      fill_splat<Coverage>(pixels, width, d, lut, reach, rect);
    } else {
      fill_stroke(fb, *d.profile, prepared(d), rect, true);
    }
  }
}

void fill_splats_portable(Framebuffer& fb, const TileSplats& splats, const std::uint64_t* order,
                          std::size_t count, const PixelRect& rect) {
  fill_splats<PortableCoverage>(fb, splats, order, count, rect);
}

#if NDRENDER_X86_SIMD
[[gnu::target("avx2"), gnu::flatten]] void fill_splats_avx2(Framebuffer& fb,
                                                            const TileSplats& splats,
                                                            const std::uint64_t* order,
                                                            std::size_t count,
                                                            const PixelRect& rect) {
  fill_splats<Avx2Coverage>(fb, splats, order, count, rect);
}
#endif

using FillSplats = void (*)(Framebuffer&, const TileSplats&, const std::uint64_t*, std::size_t,
                            const PixelRect&);

FillSplats fill_splats_kernel() {
#if NDRENDER_X86_SIMD
  if (simd_level() >= SimdLevel::kAvx2) return fill_splats_avx2;
#endif
  return fill_splats_portable;
}

// One tile: restored, its trail dots, then its splats far to near.
void draw_tile(const DrawList& list, DotBins& bins, std::size_t tile, int worker, Framebuffer& fb) {
  const PixelRect rect = bins.grid.rect(tile);
  TileSplats splats;
  std::size_t count = 0;
  for (const auto& part : bins.splats) {
    splats.parts[splats.count] = part[tile].data();
    splats.sizes[splats.count++] = part[tile].size();
    count += part[tile].size();
  }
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
  ScratchArray<std::uint64_t>& order = bins.order[static_cast<std::size_t>(worker)];
  ScratchArray<std::uint64_t>& scratch = bins.order_scratch[static_cast<std::size_t>(worker)];
  order.resize_uninitialized(count);
  scratch.resize_uninitialized(count);
  std::size_t k = 0;
  for (int w = 0; w < splats.count; ++w) {
    for (std::size_t i = 0; i < splats.sizes[w]; ++i, ++k)
      order[k] = (std::uint64_t{splats.parts[w][i].key} << 32) | k;
  }
  radix_sort_keys(order.data(), scratch.data(), count);
  if (marked && !fb.has_depth()) {
    static const FillSplats kernel = fill_splats_kernel();
    kernel(fb, splats, order.data(), count, rect);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Splat& d = splats[static_cast<std::uint32_t>(order[i])];
    fill_stroke(fb, *d.profile, prepared(d), rect, marked);
  }
}

}  // namespace

void draw_dot_frame(const DrawList& list, DotBins& bins, Framebuffer& fb, int threads,
                    const std::atomic<bool>* cancel) {
  threads = std::max(1, threads);
  bins.grid = TileGrid(kDotTile, fb.width(), fb.height());
  const std::size_t tiles = bins.grid.count();
  bin_splats(list, bins, fb.width(), fb.height(), threads);
  bin_trail_dots(list, bins);
  // Most splats first (ties in index order), so the threads finish together.
  std::vector<std::size_t> load(tiles, 0);
  for (const auto& part : bins.splats)
    for (std::size_t t = 0; t < tiles; ++t) load[t] += part[t].size();
  bins.tile_order.resize(tiles);
  for (std::size_t t = 0; t < tiles; ++t) bins.tile_order[t] = static_cast<std::uint32_t>(t);
  std::stable_sort(bins.tile_order.begin(), bins.tile_order.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return load[p] > load[q]; });
  const int workers = parallel_workers(tiles, threads);
  bins.order.resize(static_cast<std::size_t>(workers));
  bins.order_scratch.resize(static_cast<std::size_t>(workers));
  parallel_for(tiles, workers, cancel, [&](std::size_t i, int worker) {
    draw_tile(list, bins, bins.tile_order[i], worker, fb);
  });
}

}  // namespace ndr
