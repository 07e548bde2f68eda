#include <ndrender/core/simd.h>
#include <ndrender/raster/scanlines.h>
#include <ndrender/raster/splat_layer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#if NDRENDER_X86_SIMD
#include <immintrin.h>
#endif

namespace ndr {

namespace {

constexpr int kBlock = SplatLayer::kBlock;
constexpr int kBlocks = SplatLayer::kBlocks;
constexpr std::size_t kStride = SplatLayer::kStride;

// One row's coverages, pixels lo … lo + n − 1 at squared vertical distance py2 from the centre
// (x): the reference's cap, CoverageProfile::at_squared((i + ½ − x)² + py2). `out` has room for
// n rounded up to 8.
struct PortableOps {
  static void row(float* out, int lo, int n, float x, float py2,
                  const CoverageProfile::Lookup& lut) {
    for (int k = 0; k < n; ++k) {
      const float px = (lo + k) + 0.5f - x;
      out[k] = lut.at_squared(px * px + py2);
    }
  }
  // "under" of c × coverage[k] into pixels p … p + 4(n − 1): p + src·(1 − α_p).
  static void under_row(float* p, Float4 c, const float* coverage, int n) {
    for (int k = 0; k < n; ++k) {
      const Float4 dst = load4(p + 4 * k);
      store4(p + 4 * k, dst + (c * coverage[k]) * (1.0f - dst[3]));
    }
  }
  // "over" of c × coverage[k] onto pixels p … p + 4(n − 1) (scanlines.h's blend).
  static void over_row(float* p, Float4 c, const float* coverage, int n) {
    for (int k = 0; k < n; ++k) blend(p + 4 * k, c, coverage[k]);
  }
  // The smallest α of a block's `rows` × `columns` pixels from p.
  static float min_alpha(const float* p, int rows, int columns) {
    float m = p[3];
    for (int r = 0; r < rows; ++r)
      for (int k = 0; k < columns; ++k) m = std::min(m, p[r * kStride + 4 * k + 3]);
    return m;
  }
};

#if NDRENDER_X86_SIMD
// The same, eight pixels' coverages at a time and two pixels a register: the same operations in
// the same order (no FMA: target "avx2" alone does not contract), the square roots exact; the
// table is read by scalar loads (a gather measured slower: CPUs with the Gather Data Sampling
// mitigation microcode it).
struct Avx2Ops {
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
  [[gnu::target("avx2")]] static inline void under_row(float* p, Float4 c, const float* coverage,
                                                       int n) {
    const __m128 c4 = _mm_loadu_ps(reinterpret_cast<const float*>(&c));
    const __m256 c8 = _mm256_set_m128(c4, c4);
    const __m256 one = _mm256_set1_ps(1.0f);
    int k = 0;
    for (; k + 2 <= n; k += 2) {
      const __m256 cov = _mm256_set_m128(_mm_set1_ps(coverage[k + 1]), _mm_set1_ps(coverage[k]));
      const __m256 src = _mm256_mul_ps(c8, cov);
      const __m256 dst = _mm256_loadu_ps(p + 4 * k);
      const __m256 keep = _mm256_sub_ps(one, _mm256_shuffle_ps(dst, dst, 0xff));
      _mm256_storeu_ps(p + 4 * k, _mm256_add_ps(dst, _mm256_mul_ps(src, keep)));
    }
    if (k < n) PortableOps::under_row(p + 4 * k, c, coverage + k, 1);
  }
  // Two pixels a register, each lane's operations blend()'s: src = c·coverage, then
  // src + dst·(1 − src_α).
  [[gnu::target("avx2")]] static inline void over_row(float* p, Float4 c, const float* coverage,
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
  [[gnu::target("avx2")]] static inline float min_alpha(const float* p, int rows, int columns) {
    if (rows != kBlock || columns != kBlock) return PortableOps::min_alpha(p, rows, columns);
    __m256 m = _mm256_loadu_ps(p);
    for (int r = 0; r < kBlock; ++r)
      for (int k = 0; k < kBlock; k += 2)
        m = _mm256_min_ps(m, _mm256_loadu_ps(p + r * kStride + 4 * k));
    alignas(32) float lanes[8];
    _mm256_store_ps(lanes, m);
    return std::min(lanes[3], lanes[7]);
  }
};
#endif

// A range of blocks, bx0 … bx1 × by0 … by1 (empty when bx0 > bx1 or by0 > by1).
struct BlockRange {
  int bx0, by0, bx1, by1;
};

// The pixels a splat draws (the reference's rows, fill_dot in scanlines.h, and the widest
// chord's columns, clipped; empty when lo > hi), and their blocks.
struct SplatRect {
  int row_lo, row_hi, col_lo, col_hi;
  BlockRange blocks;
};

inline SplatRect splat_rect(const Splat& d, float reach, const PixelRect& clip) {
  SplatRect s;
  const float x_min = clip.x0 - 1.0f, x_max = clip.x1 + 1.0f;
  s.row_lo = std::max(clip.y0, ceil_int(std::max(d.y - reach - 0.5f, clip.y0 - 1.0f)));
  s.row_hi = std::min(clip.y1 - 1, floor_int(std::min(d.y + reach - 0.5f, clip.y1 + 1.0f)));
  s.col_lo = std::max(clip.x0, ceil_int(std::clamp(d.x - reach - 0.5f, x_min, x_max)));
  s.col_hi = std::min(clip.x1 - 1, floor_int(std::clamp(d.x + reach - 0.5f, x_min, x_max)));
  s.blocks = {(s.col_lo - clip.x0) / kBlock, (s.row_lo - clip.y0) / kBlock,
              (s.col_hi - clip.x0) / kBlock, (s.row_hi - clip.y0) / kBlock};
  return s;
}

// A superset of the blocks of splat_rect, cheaper: a pixel i drawn has i + ½ ≥ x − reach, so
// i − x0 ≥ ⌊x − reach − ½ − x0⌋ (truncation toward 0 is that floor from 0 up, and ≤ 0 below);
// alike for the other three sides. The splat lies within a picture's reach (prepare_dot), so
// every value fits an int. A splat that misses the tile gets an empty range.
inline BlockRange splat_blocks(const Splat& d, float reach, const PixelRect& clip,
                               const BlockRange& tile) {
  const float x = d.x - 0.5f - clip.x0, y = d.y - 0.5f - clip.y0;
  return {std::max(0, static_cast<int>(x - reach) >> 3),
          std::max(0, static_cast<int>(y - reach) >> 3),
          std::min(tile.bx1, static_cast<int>(x + reach) >> 3),
          std::min(tile.by1, static_cast<int>(y + reach) >> 3)};
}

// Whether every block of the range has α ≥ opaque. First without a rescan (a stale block's
// min_alpha is still a lower bound: α only grows); then the stale blocks still below, rescanned.
template <class Ops>
[[gnu::always_inline]] inline bool hidden(SplatLayer& layer, const BlockRange& r,
                                          const PixelRect& clip, float opaque) {
  for (int by = r.by0; by <= r.by1; ++by) {
    for (int bx = r.bx0; bx <= r.bx1; ++bx) {
      const std::size_t b = std::size_t(by) * kBlocks + bx;
      if (layer.min_alpha[b] < opaque && !layer.stale[b]) return false;
    }
  }
  for (int by = r.by0; by <= r.by1; ++by) {
    for (int bx = r.bx0; bx <= r.bx1; ++bx) {
      const std::size_t b = std::size_t(by) * kBlocks + bx;
      if (layer.min_alpha[b] >= opaque) continue;
      const int rows = std::min(kBlock, clip.y1 - clip.y0 - by * kBlock);
      const int columns = std::min(kBlock, clip.x1 - clip.x0 - bx * kBlock);
      layer.min_alpha[b] = Ops::min_alpha(
          layer.pixels.data() + std::size_t(by) * kBlock * kStride + std::size_t(bx) * kBlock * 4,
          rows, columns);
      layer.stale[b] = false;
      if (layer.min_alpha[b] < opaque) return false;
    }
  }
  return true;
}

// The range's blocks about to be drawn: transparent when first touched, then stale.
inline void touch(SplatLayer& layer, const BlockRange& r) {
  for (int by = r.by0; by <= r.by1; ++by) {
    for (int bx = r.bx0; bx <= r.bx1; ++bx) {
      const std::size_t b = std::size_t(by) * kBlocks + bx;
      if (layer.min_alpha[b] < 0) {
        float* p =
            layer.pixels.data() + std::size_t(by) * kBlock * kStride + std::size_t(bx) * kBlock * 4;
        for (int row = 0; row < kBlock; ++row)
          std::memset(p + row * kStride, 0, sizeof(float) * 4 * kBlock);
        layer.min_alpha[b] = 0;
      }
      layer.stale[b] = true;
    }
  }
}

// Where a kernel writes: pixel (x, y) at base + (y − y0)·stride + (x − x0)·4.
struct PixelTarget {
  float* base;
  int x0, y0;
  std::size_t stride;
  float* pixel(int x, int y) const {
    return base + std::size_t(y - y0) * stride + std::size_t(x - x0) * 4;
  }
};

// One splat of reach ≤ kFastReach ("under" or "over" its target): every row's chord and
// coverages, then the pixels.
template <class Ops, bool kUnder>
[[gnu::always_inline]] inline void fill_splat(const PixelTarget& target, const Splat& d,
                                              const CoverageProfile::Lookup& lut, float reach,
                                              const PixelRect& clip, const SplatRect& s) {
  constexpr int kRows = 2 * 16, kColumns = 2 * 16 + 8;  // a reach ≤ kFastReach, rounded up to 8
  const float reach2 = reach * reach;
  const float x_min = clip.x0 - 1.0f, x_max = clip.x1 + 1.0f;
  const int rows = std::min(kRows, s.row_hi - s.row_lo + 1);
  alignas(32) float coverage[kRows][kColumns];
  int lo[kRows], hi[kRows];
  for (int r = 0; r < rows; ++r) {
    const float cy = (s.row_lo + r) + 0.5f, oy = cy - d.y;
    const float half = std::sqrt(std::max(0.0f, reach2 - oy * oy));
    lo[r] = std::max(clip.x0, ceil_int(std::clamp(d.x - half - 0.5f, x_min, x_max)));
    hi[r] = std::min(clip.x1 - 1, floor_int(std::clamp(d.x + half - 0.5f, x_min, x_max)));
    if (lo[r] <= hi[r]) Ops::row(coverage[r], lo[r], hi[r] - lo[r] + 1, d.x, oy * oy, lut);
  }
  const Float4 c{d.color.r, d.color.g, d.color.b, d.color.a};
  for (int r = 0; r < rows; ++r) {
    float* p = target.pixel(lo[r], s.row_lo + r);
    if constexpr (kUnder) {
      Ops::under_row(p, c, coverage[r], hi[r] - lo[r] + 1);
    } else {
      Ops::over_row(p, c, coverage[r], hi[r] - lo[r] + 1);
    }
  }
}

// A wider splat, row by row, 32 columns at a time.
template <class Ops, bool kUnder>
void fill_wide_splat(const PixelTarget& target, const Splat& d, const CoverageProfile::Lookup& lut,
                     float reach, const PixelRect& clip, const SplatRect& s) {
  constexpr int kChunk = 32;
  const float reach2 = reach * reach;
  const float x_min = clip.x0 - 1.0f, x_max = clip.x1 + 1.0f;
  const Float4 c{d.color.r, d.color.g, d.color.b, d.color.a};
  alignas(32) float coverage[kChunk];
  for (int j = s.row_lo; j <= s.row_hi; ++j) {
    const float cy = j + 0.5f, oy = cy - d.y;
    const float half = std::sqrt(std::max(0.0f, reach2 - oy * oy));
    const int lo = std::max(clip.x0, ceil_int(std::clamp(d.x - half - 0.5f, x_min, x_max)));
    const int hi = std::min(clip.x1 - 1, floor_int(std::clamp(d.x + half - 0.5f, x_min, x_max)));
    for (int i = lo; i <= hi; i += kChunk) {
      const int n = std::min(kChunk, hi - i + 1);
      Ops::row(coverage, i, n, d.x, oy * oy, lut);
      if constexpr (kUnder) {
        Ops::under_row(target.pixel(i, j), c, coverage, n);
      } else {
        Ops::over_row(target.pixel(i, j), c, coverage, n);
      }
    }
  }
}

template <class Ops, bool kUnder>
[[gnu::always_inline]] inline void fill(const PixelTarget& target, const Splat& d,
                                        const CoverageProfile::Lookup& lut, float reach,
                                        const PixelRect& clip, const SplatRect& s) {
  if (reach <= kFastReach) {
    fill_splat<Ops, kUnder>(target, d, lut, reach, clip, s);
  } else {
    fill_wide_splat<Ops, kUnder>(target, d, lut, reach, clip, s);
  }
}

// Far to near, "over" the framebuffer: the reference's fill_dot (scanlines.h), the same float
// operations in the same order.
template <class Ops>
[[gnu::always_inline]] inline void draw_over(Framebuffer& fb, const Splat* splats,
                                             std::size_t count, const PixelRect& clip) {
  const PixelTarget target{fb.data(), 0, 0, std::size_t(fb.width()) * 4};
  const CoverageProfile* profile = nullptr;
  CoverageProfile::Lookup lut{nullptr, 0.0f};
  float reach = 0.0f;
  for (std::size_t k = 0; k < count; ++k) {
    const Splat& d = splats[k];
    if (d.profile != profile) {
      profile = d.profile;
      lut = profile->lookup();
      reach = profile->reach();
    }
    const SplatRect s = splat_rect(d, reach, clip);
    if (s.row_lo <= s.row_hi && s.col_lo <= s.col_hi)
      fill<Ops, false>(target, d, lut, reach, clip, s);
  }
}

template <class Ops>
[[gnu::always_inline]] inline std::size_t draw_under(SplatLayer& layer, const Splat* splats,
                                                     std::size_t count, const PixelRect& clip,
                                                     float skip) {
  if (layer.pixels.size() < std::size_t{kDotTile} * kStride)
    layer.pixels.resize_uninitialized(std::size_t{kDotTile} * kStride);
  layer.min_alpha.fill(-1.0f);
  layer.stale.fill(false);
  const float opaque = 1.0f - skip;
  const BlockRange tile{0, 0, (clip.x1 - clip.x0 - 1) / kBlock, (clip.y1 - clip.y0 - 1) / kBlock};
  const PixelTarget target{layer.pixels.data(), clip.x0, clip.y0, kStride};
  // The profile's values, taken again only when the profile changes (one a cloud, mostly).
  const CoverageProfile* profile = nullptr;
  CoverageProfile::Lookup lut{nullptr, 0.0f};
  float reach = 0.0f;
  std::size_t drawn = 0;
  for (std::size_t k = count; k-- > 0;) {
    const Splat& d = splats[k];
    if (d.profile != profile) {
      profile = d.profile;
      lut = profile->lookup();
      reach = profile->reach();
    }
    if (hidden<Ops>(layer, splat_blocks(d, reach, clip, tile), clip, opaque)) continue;
    const SplatRect s = splat_rect(d, reach, clip);
    if (s.row_lo > s.row_hi || s.col_lo > s.col_hi) continue;
    touch(layer, s.blocks);
    ++drawn;
    fill<Ops, true>(target, d, lut, reach, clip, s);
  }
  return drawn;
}

std::size_t draw_under_portable(SplatLayer& layer, const Splat* splats, std::size_t count,
                                const PixelRect& clip, float skip) {
  return draw_under<PortableOps>(layer, splats, count, clip, skip);
}

void draw_over_portable(Framebuffer& fb, const Splat* splats, std::size_t count,
                        const PixelRect& clip) {
  draw_over<PortableOps>(fb, splats, count, clip);
}

#if NDRENDER_X86_SIMD
[[gnu::target("avx2"), gnu::flatten]] void draw_over_avx2(Framebuffer& fb, const Splat* splats,
                                                          std::size_t count,
                                                          const PixelRect& clip) {
  draw_over<Avx2Ops>(fb, splats, count, clip);
}

[[gnu::target("avx2"), gnu::flatten]] std::size_t draw_under_avx2(
    SplatLayer& layer, const Splat* splats, std::size_t count, const PixelRect& clip, float skip) {
  return draw_under<Avx2Ops>(layer, splats, count, clip, skip);
}
#endif

}  // namespace

DrawSplatsUnder draw_splats_under_kernel() {
#if NDRENDER_X86_SIMD
  if (simd_level() >= SimdLevel::kAvx2) return draw_under_avx2;
#endif
  return draw_under_portable;
}

DrawSplatsUnder draw_splats_under_portable() { return draw_under_portable; }

DrawSplatsOver draw_splats_over_kernel() {
#if NDRENDER_X86_SIMD
  if (simd_level() >= SimdLevel::kAvx2) return draw_over_avx2;
#endif
  return draw_over_portable;
}

void composite_layer(const SplatLayer& layer, Framebuffer& fb, const PixelRect& rect) {
  const auto width = static_cast<std::size_t>(fb.width());
  for (int by = 0; by < kBlocks; ++by) {
    const int y0 = rect.y0 + by * kBlock, y1 = std::min(rect.y1, y0 + kBlock);
    for (int bx = 0; bx < kBlocks; ++bx) {
      if (layer.min_alpha[std::size_t(by) * kBlocks + bx] < 0) continue;  // untouched
      const int x0 = rect.x0 + bx * kBlock, x1 = std::min(rect.x1, x0 + kBlock);
      for (int y = y0; y < y1; ++y) {
        const float* l = layer.pixels.data() + std::size_t(y - rect.y0) * kStride +
                         std::size_t(x0 - rect.x0) * 4;
        float* f = fb.data() + (std::size_t(y) * width + static_cast<std::size_t>(x0)) * 4;
        for (int x = x0; x < x1; ++x, l += 4, f += 4) {
          const Float4 src = load4(l);
          store4(f, src + load4(f) * (1.0f - src[3]));
        }
      }
    }
  }
}

}  // namespace ndr
