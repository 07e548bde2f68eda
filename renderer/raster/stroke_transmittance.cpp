#include <ndrender/core/error.h>
#include <ndrender/core/simd.h>
#include <ndrender/raster/stroke_transmittance.h>
#include <ndrender/raster/transmittance_composite.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#if NDRENDER_X86_SIMD
#include <xmmintrin.h>
#endif

namespace ndr {

std::optional<LinearRgb> one_stroke_color(const Scene& scene) {
  std::optional<LinearRgb> color;
  for (const SceneObject& object : scene.objects) {
    const ObjectStyle& style = object.style;
    // kHue mixes toward depth_color by k = strength·f (depth_cue.h): the colour stays a stroke's
    // only when k is 0 or the two colours are equal.
    const bool hue = style.depth_cue == DepthCue::kHue && style.depth_cue_strength > 0;
    const auto add = [&](const LinearRgb& c) {
      if (hue && c != style.depth_color) return false;
      if (!color) color = c;
      return *color == c;
    };
    const auto add_all = [&](const std::vector<LinearRgb>& per_item, const LinearRgb& common) {
      if (per_item.empty()) return add(common);
      for (const LinearRgb& c : per_item)
        if (!add(c)) return false;
      return true;
    };
    // The rasteriser's draw list (DrawItems::build, draw_list.h): every edge, and vertex dots
    // when they have a radius.
    if (!object.mesh.edges.empty() && !add_all(object.edge_colors, style.edge_color))
      return std::nullopt;
    if (object.draws_dots() && object.mesh.vertices.cols() > 0 &&
        !add_all(object.vertex_colors, style.vertex_color))
      return std::nullopt;
  }
  return color;
}

OpaqueBlocks::OpaqueBlocks(const PixelRect& tile)
    : tile_(tile),
      blocks_x_((tile.x1 - tile.x0 + kBlock - 1) / kBlock),
      blocks_y_((tile.y1 - tile.y0 + kBlock - 1) / kBlock),
      rows_(static_cast<std::size_t>(std::max(0, blocks_y_)), 0),
      columns_(static_cast<std::size_t>(std::max(0, blocks_x_)), 0) {
  NDR_DCHECK(blocks_x_ <= 64 && blocks_y_ <= 64);
}

void OpaqueBlocks::scan(const TransmittancePlanes& planes) {
  for (int by = 0; by < blocks_y_; ++by) {
    const int y0 = tile_.y0 + by * kBlock, y1 = std::min(tile_.y1, y0 + kBlock);
    std::uint64_t mask = rows_[static_cast<std::size_t>(by)];  // opaque stays opaque
    for (int bx = 0; bx < blocks_x_; ++bx) {
      if (mask >> bx & 1) continue;
      const int x0 = tile_.x0 + bx * kBlock, x1 = std::min(tile_.x1, x0 + kBlock);
      bool opaque = true;
      for (int y = y0; y < y1 && opaque; ++y) {
        int below = 0;
        for (int x = x0; x < x1; ++x) below += planes.at(x, y) < kOpaque;
        opaque = below == x1 - x0;
      }
      if (opaque) mask |= std::uint64_t{1} << bx;
    }
    rows_[static_cast<std::size_t>(by)] = mask;
    any_ = any_ || mask != 0;
  }
  for (int bx = 0; bx < blocks_x_; ++bx) {
    std::uint64_t column = 0;
    for (int by = 0; by < blocks_y_; ++by)
      column |= (rows_[static_cast<std::size_t>(by)] >> bx & 1) << by;
    columns_[static_cast<std::size_t>(bx)] = column;
  }
}

bool OpaqueBlocks::covers(const PreparedStroke& s) const {
  if (!any_) return false;
  // The pixels whose centres lie within the reach of the stroke's bounding box (a superset of
  // those it may change), as blocks of the tile.
  const float bx = s.ax + s.dx, by = s.ay + s.dy;
  const float x_lo = std::min(s.ax, bx) - s.reach - 0.5f,
              x_hi = std::max(s.ax, bx) + s.reach - 0.5f;
  const float y_lo = std::min(s.ay, by) - s.reach - 0.5f,
              y_hi = std::max(s.ay, by) + s.reach - 0.5f;
  const auto clamp_to = [](float v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, float(lo) - 1.0f, float(hi) + 1.0f));
  };
  const int c0 = std::max(tile_.x0, clamp_to(std::ceil(x_lo), tile_.x0, tile_.x1));
  const int c1 = std::min(tile_.x1 - 1, clamp_to(std::floor(x_hi), tile_.x0, tile_.x1));
  const int r0 = std::max(tile_.y0, clamp_to(std::ceil(y_lo), tile_.y0, tile_.y1));
  const int r1 = std::min(tile_.y1 - 1, clamp_to(std::floor(y_hi), tile_.y0, tile_.y1));
  if (c0 > c1 || r0 > r1) return true;  // nothing of it in the tile
  const int b0 = (c0 - tile_.x0) / kBlock, b1 = (c1 - tile_.x0) / kBlock;
  const std::uint64_t need = OpaqueMasks::bits(b0, b1);
  for (int r = (r0 - tile_.y0) / kBlock; r <= (r1 - tile_.y0) / kBlock; ++r)
    if ((rows_[static_cast<std::size_t>(r)] & need) != need) return false;
  return true;
}

void OpaqueBlockMap::reset(int width, int height) {
  blocks_x_ = (width + kBlock - 1) / kBlock;
  blocks_y_ = (height + kBlock - 1) / kBlock;
  words_ = (blocks_x_ + 63) / 64;
  bits_.assign(std::size_t(words_) * std::size_t(blocks_y_), 0);
  any_ = false;
}

void OpaqueBlockMap::add(const OpaqueBlocks& tile) {
  const PixelRect& rect = tile.tile();
  NDR_DCHECK(rect.x0 % kBlock == 0 && rect.y0 % kBlock == 0);
  const int bx = rect.x0 / kBlock, by = rect.y0 / kBlock;
  const int word = bx / 64, shift = bx % 64;
  const std::vector<std::uint64_t>& rows = tile.rows();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r] == 0) continue;
    any_ = true;
    std::uint64_t* row = bits_.data() + (std::size_t(by) + r) * std::size_t(words_);
    row[word] |= rows[r] << shift;
    if (shift > 0 && word + 1 < words_) row[word + 1] |= rows[r] >> (64 - shift);
  }
}

bool OpaqueBlockMap::covers(double x0, double y0, double x1, double y1, double reach) const {
  if (!any_) return false;
  // Pixel i's centre i + ½ lies within the reach of [x0, x1] when i ∈ [x0 − reach − ½,
  // x1 + reach − ½]; the bounds are clamped to just outside the picture first (to fit an int).
  const auto first = [](double v, int count) {
    return std::max(0, static_cast<int>(std::ceil(std::clamp(v, -1.0, double(count)))));
  };
  const auto last = [](double v, int count) {
    return std::min(count - 1, static_cast<int>(std::floor(std::clamp(v, -1.0, double(count)))));
  };
  const int width = blocks_x_ * kBlock, height = blocks_y_ * kBlock;
  const int c0 = first(x0 - reach - 0.5, width), c1 = last(x1 + reach - 0.5, width);
  const int r0 = first(y0 - reach - 0.5, height), r1 = last(y1 + reach - 0.5, height);
  if (c0 > c1 || r0 > r1) return false;  // nothing in the picture: not for this map to say
  const int b0 = c0 / kBlock, b1 = c1 / kBlock;
  for (int by = r0 / kBlock; by <= r1 / kBlock; ++by) {
    const std::uint64_t* row = bits_.data() + std::size_t(by) * std::size_t(words_);
    for (int w = b0 / 64; w <= b1 / 64; ++w) {
      const int lo = std::max(b0, w * 64) - w * 64, hi = std::min(b1, w * 64 + 63) - w * 64;
      const std::uint64_t need = OpaqueMasks::bits(lo, hi);
      if ((row[w] & need) != need) return false;
    }
  }
  return true;
}

void resolve_stroke_transmittance(const TransmittancePlanes& planes, Framebuffer& framebuffer,
                                  const LinearRgb& color, bool onto_background) {
  // No branch on T = 1: there c̄·0 + C·1 is C exactly (channels are ≥ 0), and a branch that
  // mispredicts costs more than the four multiply-adds (one vector of four floats).
  const TransmittanceColor c_bar = transmittance_color(color);
  const Rgba& b = framebuffer.background();
  const TransmittanceColor background{b.r, b.g, b.b, b.a};
  const PixelRect rect = planes.tile;
  const std::size_t w = static_cast<std::size_t>(planes.width()),
                    h = static_cast<std::size_t>(planes.height());
  // In blocks of kBlock × kBlock pixels: a row of the tile meets a cache line of the columns'
  // factor per pixel, and a block uses each line it loads kBlock times.
  constexpr int kBlock = 16;
#if NDRENDER_X86_SIMD
  const bool stream = onto_background && simd_level() >= SimdLevel::kSse2;
#else
  constexpr bool stream = false;
#endif
  for (int y0 = rect.y0; y0 < rect.y1; y0 += kBlock) {
    for (int x0 = rect.x0; x0 < rect.x1; x0 += kBlock) {
      const int y1 = std::min(rect.y1, y0 + kBlock), x1 = std::min(rect.x1, x0 + kBlock);
      for (int y = y0; y < y1; ++y) {
        // Pixel x's factors at rows[x − x₀] and columns[(x − x₀)·h] (TransmittancePlanes).
        float* const rows = planes.rows + std::size_t(y - rect.y0) * w;
        float* const columns = planes.columns + std::size_t(y - rect.y0);
        float* const pixels = framebuffer.row(y) + 4 * std::size_t(rect.x0);
        for (std::size_t i = std::size_t(x0 - rect.x0); i < std::size_t(x1 - rect.x0); ++i) {
          float& row_factor = rows[i];
          float& column_factor = columns[i * h];
          const float t = row_factor * column_factor;
          float* const p = pixels + 4 * i;
          if (!onto_background) {
            composite_transmittance(p, c_bar, t);
          } else if (stream) {
#if NDRENDER_X86_SIMD
            // Every pixel of the tile is written, none read: streamed past the cache, so that
            // each line is not read from memory first only to be overwritten.
            _mm_stream_ps(p, static_cast<__m128>(transmittance_composite(c_bar, background, t)));
#endif
          } else {
            const TransmittanceColor c = transmittance_composite(c_bar, background, t);
            __builtin_memcpy(p, &c, sizeof c);
          }
          row_factor = 1.0f;
          column_factor = 1.0f;
        }
      }
    }
  }
#if NDRENDER_X86_SIMD
  if (stream) _mm_sfence();  // the streamed stores before any later access, on any thread
#endif
}

}  // namespace ndr
