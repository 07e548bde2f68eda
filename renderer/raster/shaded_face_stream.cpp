#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/shaded_face_stream.h>

#include <algorithm>
#include <limits>

namespace ndr {

std::optional<LinearRgb> one_lit_face_color(const Scene& scene) {
  const bool lit =
      std::any_of(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) {
        return o.draws_faces() && o.style.face_shading != FaceShading::kNone;
      });
  if (!lit) return std::nullopt;
  return one_face_color(scene, true);
}

void ShadedFaceStream::begin(const PixelRect& band, bool depth_plane) {
  band_ = band;
  band_width_ = band.x1 - band.x0;
  depth_plane_ = depth_plane;
  const std::size_t rows = static_cast<std::size_t>(band.y1 - band.y0);
  const std::size_t pixels = rows * static_cast<std::size_t>(band_width_);
  constexpr float kFarthest = std::numeric_limits<float>::infinity();
  folded_.assign(pixels, 0.0f);
  transmittance_.assign(pixels, 1.0f);
  folded_key_.assign(pixels, kFarthest);
  for (int slot = 0; slot < 2; ++slot) {
    kept_e_[slot].assign(pixels, 0.0f);
    kept_alpha_[slot].assign(pixels, 0.0f);
    kept_key_[slot].assign(pixels, kFarthest);
  }
  marked_.assign(pixels, 0);
  marked_count_ = 0;
  marked_lo_.assign(rows, band.x1);
  marked_hi_.assign(rows, band.x0 - 1);
}

void ShadedFaceStream::mark(std::size_t p) {
  if (marked_[p]) return;
  marked_[p] = 1;
  ++marked_count_;
  const std::size_t row = p / static_cast<std::size_t>(band_width_);
  const int x = band_.x0 + static_cast<int>(p % static_cast<std::size_t>(band_width_));
  marked_lo_[row] = std::min(marked_lo_[row], x);
  marked_hi_[row] = std::max(marked_hi_[row], x);
}

void ShadedFaceStream::mark_strokes(const FragmentBuffer& strokes) {
  for (const Fragment& f : strokes.fragments()) mark(f.pixel);
}

void ShadedFaceStream::fill_face(const PreparedFace& face, const FaceSide* sides) {
  const PreparedFace f = face;  // a local copy: the stores cannot alias it
  float* const folded = folded_.data();
  float* const transmittance = transmittance_.data();
  float* const folded_key = folded_key_.data();
  float* const e0 = kept_e_[0].data();
  float* const a0 = kept_alpha_[0].data();
  float* const k0 = kept_key_[0].data();
  float* const e1 = kept_e_[1].data();
  float* const a1 = kept_alpha_[1].data();
  float* const k1 = kept_key_[1].data();
  const std::uint8_t* const marked = marked_.data();
  // Folds the second kept fragment in (a no-op while it is empty: e = α = 0, key ∞, and then
  // nothing has been folded yet).
  const auto fold_second = [&](std::size_t p) {
    const float keep = 1.0f - a1[p];
    folded[p] = e1[p] + keep * folded[p];
    transmittance[p] = keep * transmittance[p];
    folded_key[p] = k1[p];
  };
  // One fragment (key k, α, e = shade·α) at pixel p; false when it is out of order.
  const auto take = [&](std::size_t p, float k, float a, float e) {
    if (k < k0[p]) {  // the nearest yet: the first kept moves to second
      fold_second(p);
      e1[p] = e0[p], a1[p] = a0[p], k1[p] = k0[p];
      e0[p] = e, a0[p] = a, k0[p] = k;
    } else if (k > k0[p] && k < k1[p]) {  // between the two kept
      fold_second(p);
      e1[p] = e, a1[p] = a, k1[p] = k;
    } else if (k > k1[p] && k < folded_key[p]) {  // just behind the kept, before the folded
      const float keep = 1.0f - a;
      folded[p] = e + keep * folded[p];
      transmittance[p] = keep * transmittance[p];
      folded_key[p] = k;
    } else {
      return false;
    }
    return true;
  };
  const auto sample = [&](int i, int j, float coverage) {
    if (!(coverage > 0.0f)) return;
    const std::size_t p = index(i, j);
    if (marked[p]) return;
    const float cx = i + 0.5f, cy = j + 0.5f;
    const FaceSample s = face_sample(f, cx, cy, coverage);
    if (!(s.a > 0.0f)) return;  // as FragmentBuffer::add drops it
    if (!take(p, s.depth, s.a, s.a * face_shade(f, cx, cy))) mark(p);
  };
  scan_face(f, sides, band_, sample, [&](int j, int lo, int hi) {
    for (int i = lo; i <= hi; ++i) sample(i, j, 1.0f);
  });
}

void ShadedFaceStream::collect_marked(const PreparedFace& face, const FaceSide* sides,
                                      FragmentBuffer& marked) const {
  if (marked_count_ == 0) return;
  const PreparedFace f = face;
  const auto add = [&](int i, int j, float coverage) {
    if (!(coverage > 0.0f) || !marked_[index(i, j)]) return;
    const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, coverage);
    marked.add(i, j, s.r, s.g, s.b, s.a, s.depth);
  };
  // Only the rows that hold marks, between their first and last.
  const auto rows = [&](int j, int& x0, int& x1) {
    const std::size_t r = static_cast<std::size_t>(j - band_.y0);
    if (marked_lo_[r] > marked_hi_[r]) return false;
    x0 = std::max(x0, marked_lo_[r]);
    x1 = std::min(x1, marked_hi_[r] + 1);
    return x0 < x1;
  };
  scan_face_rows(f, sides, band_, rows, add, [&](int j, int lo, int hi) {
    for (int i = lo; i <= hi; ++i) add(i, j, 1.0f);
  });
}

void ShadedFaceStream::resolve(Framebuffer& fb, const LinearRgb& color) const {
  for (int y = band_.y0; y < band_.y1; ++y) {
    const std::size_t first = index(band_.x0, y);
    float* pixel = fb.pixel(band_.x0, y);
    float* depth = depth_plane_ ? fb.depth_row(y) + band_.x0 : nullptr;
    for (int i = 0; i < band_width_; ++i, pixel += 4) {
      const std::size_t p = first + static_cast<std::size_t>(i);
      if (marked_[p] || !(kept_alpha_[0][p] > 0.0f)) continue;  // the A-buffer's, or no face
      // The two kept fragments last, far to near, then C = c·P + C·T.
      const float keep1 = 1.0f - kept_alpha_[1][p], keep0 = 1.0f - kept_alpha_[0][p];
      const float folded = kept_e_[0][p] + keep0 * (kept_e_[1][p] + keep1 * folded_[p]);
      const float t = keep0 * (keep1 * transmittance_[p]);
      pixel[0] = color.r * folded + pixel[0] * t;
      pixel[1] = color.g * folded + pixel[1] * t;
      pixel[2] = color.b * folded + pixel[2] * t;
      pixel[3] = (1.0f - t) + pixel[3] * t;
      if (depth) depth[i] = std::min(depth[i], kept_key_[0][p]);
    }
  }
}

}  // namespace ndr
