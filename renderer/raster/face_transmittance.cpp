#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/transmittance_composite.h>

#include <algorithm>
#include <bit>
#include <limits>

namespace ndr {

std::optional<LinearRgb> one_face_color(const Scene& scene) {
  std::optional<LinearRgb> color;
  for (const SceneObject& object : scene.objects) {
    const ObjectStyle& style = object.style;
    if (!object.draws_faces()) continue;
    // A lit face's colour is its shade × its colour (face_lighting.h): one colour no longer.
    if (style.face_shading != FaceShading::kNone) return std::nullopt;
    // kHue mixes toward depth_color by k = strength·f (depth_cue.h): the colour stays the face's
    // only when k is 0 or the two colours are equal.
    const bool hue = style.depth_cue == DepthCue::kHue && style.depth_cue_strength > 0;
    const auto add = [&](const LinearRgb& c) {
      if (hue && c != style.depth_color) return false;
      if (!color) color = c;
      return *color == c;
    };
    if (object.face_colors.empty()) {
      if (!add(style.face_color)) return std::nullopt;
    } else {
      for (const LinearRgb& c : object.face_colors)
        if (!add(c)) return std::nullopt;
    }
  }
  return color;
}

void FaceTransmittance::begin(const PixelRect& band, bool depth_plane) {
  band_ = band;
  band_width_ = band.x1 - band.x0;
  depth_plane_ = depth_plane;
  const std::size_t rows = static_cast<std::size_t>(band.y1 - band.y0);
  const std::size_t pixels = rows * static_cast<std::size_t>(band_width_);
  transmittance_.assign(pixels, 1.0f);
  if (depth_plane) nearest_.assign(pixels, std::numeric_limits<float>::infinity());
  marked_.assign(pixels, 0);
  words_per_row_ = (static_cast<std::size_t>(band_width_) + 63) / 64;
  marked_bits_.assign(rows * words_per_row_, 0);
  marked_lo_.assign(rows, band.x1);
  marked_hi_.assign(rows, band.x0 - 1);
  touched_lo_.assign(rows, band.x1);
  touched_hi_.assign(rows, band.x0 - 1);
}

void FaceTransmittance::mark_strokes(const FragmentBuffer& strokes) {
  for (const Fragment& f : strokes.fragments()) {
    marked_[f.pixel] = 1;
    const std::size_t row = f.pixel / static_cast<std::uint32_t>(band_width_);
    const std::size_t column = f.pixel % static_cast<std::uint32_t>(band_width_);
    marked_bits_[row * words_per_row_ + column / 64] |= std::uint64_t{1} << (column % 64);
    const int x = band_.x0 + static_cast<int>(column);
    marked_lo_[row] = std::min(marked_lo_[row], x);
    marked_hi_[row] = std::max(marked_hi_[row], x);
  }
}

namespace {

// An interior run of a face whose α changes with depth (a fading cue) or that keeps a depth plane:
// pixels lo … lo + n − 1 of row j, coverage 1, through face_sample itself (so bit for bit the
// A-buffer's α and depth; the colour it also works out is unused and compiled away), without a
// branch, so that the compiler vectorises the loops. α ≥ 0 here (near and far α ≥ 0, t ∈ [0, 1]),
// and α = 0 leaves T and the depth as fill_face's pixel does, which skips it. Marked pixels get T
// too, never read.
void interior_run(const PreparedFace& f, int j, int lo, int n, float* t, float* nearest) {
  const float cy = static_cast<float>(j) + 0.5f;
  for (int k = 0; k < n; ++k) {
    t[k] *= 1.0f - face_sample(f, static_cast<float>(lo + k) + 0.5f, cy, 1.0f).a;
  }
  if (!nearest) return;
  for (int k = 0; k < n; ++k) {
    const FaceSample s = face_sample(f, static_cast<float>(lo + k) + 0.5f, cy, 1.0f);
    nearest[k] = s.a > 0.0f ? std::min(nearest[k], s.depth) : nearest[k];
  }
}

}  // namespace

void FaceTransmittance::fill_face(const PreparedFace& face, const FaceSide* sides,
                                  FragmentBuffer& marked) {
  const PreparedFace f = face;  // a local copy: the stores to T cannot alias it
  float* const t = transmittance_.data();
  // One pixel through face_sample: the A-buffer's fragment (face_rasterizer.cpp), or its α in T.
  // Without a fading depth cue or a depth plane, a pixel's α is the near α × coverage exactly
  // (face_sample's (cn.a + t·0)·coverage), so an interior run is one constant factor, which the
  // compiler vectorises, and an edge pixel needs no depth plane.
  const float alpha = f.near_color.a;
  const bool flat = f.far_color.a == alpha && !depth_plane_;
  const float keep = 1.0f - alpha;
  const auto touch = [&](int j, int lo, int hi) {
    const std::size_t r = static_cast<std::size_t>(j - band_.y0);
    touched_lo_[r] = std::min(touched_lo_[r], lo);
    touched_hi_[r] = std::max(touched_hi_[r], hi);
  };
  const auto sample = [&](int i, int j, float coverage) {
    if (!(coverage > 0.0f)) return;
    touch(j, i, i);
    const std::size_t p = index(i, j);
    if (marked_[p]) {
      const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, coverage);
      marked.add(i, j, s.r, s.g, s.b, s.a, s.depth);
      return;
    }
    if (flat) {
      t[p] *= 1.0f - alpha * coverage;
      return;
    }
    const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, coverage);
    if (!(s.a > 0.0f)) return;  // as FragmentBuffer::add drops it
    t[p] *= 1.0f - s.a;
    if (depth_plane_) nearest_[p] = std::min(nearest_[p], s.depth);
  };
  const auto run = [&](int j, int lo, int hi) {
    float* row = t + index(lo, j);
    const int n = hi - lo + 1;
    if (flat) {
      if (!(alpha > 0.0f)) return;
      for (int k = 0; k < n; ++k) row[k] *= keep;  // marked pixels' T is never read
    } else {
      interior_run(f, j, lo, n, row, depth_plane_ ? nearest_.data() + index(lo, j) : nullptr);
    }
    touch(j, lo, hi);
    const std::size_t r = static_cast<std::size_t>(j - band_.y0);
    const int m_lo = std::max(lo, marked_lo_[r]), m_hi = std::min(hi, marked_hi_[r]);
    if (m_lo > m_hi) return;
    // The run's marked pixels, left to right, from the row's bits.
    const std::uint64_t* bits = marked_bits_.data() + r * words_per_row_;
    const int c_lo = m_lo - band_.x0, c_hi = m_hi - band_.x0;
    for (int w = c_lo / 64; w <= c_hi / 64; ++w) {
      std::uint64_t word = bits[w];
      if (w == c_lo / 64) word &= ~std::uint64_t{0} << (c_lo % 64);
      if (w == c_hi / 64 && c_hi % 64 != 63) word &= (std::uint64_t{1} << (c_hi % 64 + 1)) - 1;
      for (; word != 0; word &= word - 1) {
        const int i = band_.x0 + 64 * w + std::countr_zero(word);
        const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, 1.0f);
        marked.add(i, j, s.r, s.g, s.b, s.a, s.depth);
      }
    }
  };
  scan_face(f, sides, band_, sample, run);
}

void FaceTransmittance::resolve(Framebuffer& fb, const LinearRgb& color) const {
  const TransmittanceColor c_bar = transmittance_color(color);
  for (int y = band_.y0; y < band_.y1; ++y) {
    const std::size_t first = index(band_.x0, y);
    const float* t = transmittance_.data() + first;
    const std::uint8_t* marked = marked_.data() + first;
    float* pixel = fb.pixel(band_.x0, y);
    const std::size_t row = static_cast<std::size_t>(y - band_.y0);
    // Only the pixels a face reached: T = 1 elsewhere, which leaves a pixel as it was
    // (c·0 + C·1 = C exactly).
    const int lo = touched_lo_[row] - band_.x0, hi = touched_hi_[row] - band_.x0;
    if (marked_lo_[row] > marked_hi_[row]) {
      // No stroke in the row: every pixel touched, without a branch.
      for (int i = lo; i <= hi; ++i) composite_transmittance(pixel + 4 * i, c_bar, t[i]);
    } else {
      for (int i = lo; i <= hi; ++i) {
        const float tr = t[i];
        if (marked[i] || tr == 1.0f) continue;  // T = 1: no face (or only α below float's ulp)
        composite_transmittance(pixel + 4 * i, c_bar, tr);
      }
    }
    if (!depth_plane_) continue;
    const float* nearest = nearest_.data() + first;
    float* depth = fb.depth_row(y) + band_.x0;
    for (int i = lo; i <= hi; ++i)
      if (!marked[i]) depth[i] = std::min(depth[i], nearest[i]);
  }
}

}  // namespace ndr
