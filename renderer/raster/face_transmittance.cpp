#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/transmittance_composite.h>

#include <algorithm>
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
  marked_lo_.assign(rows, band.x1);
  marked_hi_.assign(rows, band.x0 - 1);
}

void FaceTransmittance::mark_strokes(const FragmentBuffer& strokes) {
  for (const Fragment& f : strokes.fragments()) {
    marked_[f.pixel] = 1;
    const std::size_t row = f.pixel / static_cast<std::uint32_t>(band_width_);
    const int x = band_.x0 + static_cast<int>(f.pixel % static_cast<std::uint32_t>(band_width_));
    marked_lo_[row] = std::min(marked_lo_[row], x);
    marked_hi_[row] = std::max(marked_hi_[row], x);
  }
}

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
  const auto sample = [&](int i, int j, float coverage) {
    if (!(coverage > 0.0f)) return;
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
    if (!flat) {
      for (int i = lo; i <= hi; ++i) sample(i, j, 1.0f);
      return;
    }
    if (!(alpha > 0.0f)) return;
    float* row = t + index(lo, j);
    const int n = hi - lo + 1;
    for (int k = 0; k < n; ++k) row[k] *= keep;  // marked pixels' T is never read
    const std::size_t r = static_cast<std::size_t>(j - band_.y0);
    const int m_lo = std::max(lo, marked_lo_[r]), m_hi = std::min(hi, marked_hi_[r]);
    for (int i = m_lo; i <= m_hi; ++i) {
      if (!marked_[index(i, j)]) continue;
      const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, 1.0f);
      marked.add(i, j, s.r, s.g, s.b, s.a, s.depth);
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
    if (marked_lo_[row] > marked_hi_[row]) {
      // No stroke in the row: every pixel, without a branch (T = 1 leaves a pixel as it was:
      // c·0 + C·1 = C exactly).
      for (int i = 0; i < band_width_; ++i, pixel += 4) composite_transmittance(pixel, c_bar, t[i]);
    } else {
      for (int i = 0; i < band_width_; ++i, pixel += 4) {
        const float tr = t[i];
        if (marked[i] || tr == 1.0f) continue;  // T = 1: no face (or only α below float's ulp)
        composite_transmittance(pixel, c_bar, tr);
      }
    }
    if (!depth_plane_) continue;
    const float* nearest = nearest_.data() + first;
    float* depth = fb.depth_row(y) + band_.x0;
    for (int i = 0; i < band_width_; ++i)
      if (!marked[i]) depth[i] = std::min(depth[i], nearest[i]);
  }
}

}  // namespace ndr
