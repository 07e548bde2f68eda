#pragma once
// Framebuffer: one frame in float, linear light, premultiplied RGBA (4 floats a pixel, rows top
// to bottom), with an optional depth plane (the nearest depth drawn at each pixel, +∞ where
// nothing was drawn) for the EXR Z channel.
//
// Compositing is Porter-Duff "over" on premultiplied colour (src over dst):
//   C = C_s + C_d·(1 − α_s),   α = α_s + α_d·(1 − α_s)
// which is exact in linear light; sRGB encoding happens only when a frame is written.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ndr {

// Premultiplied, linear-light RGBA.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
};

// src over dst, in place (premultiplied).
inline void composite_over(float* dst, const Rgba& src) {
  const float keep = 1.0f - src.a;
  dst[0] = src.r + dst[0] * keep;
  dst[1] = src.g + dst[1] * keep;
  dst[2] = src.b + dst[2] * keep;
  dst[3] = src.a + dst[3] * keep;
}

// The largest picture ndrender renders: 2^26 pixels (e.g. 8192×8192), 1 GiB per float framebuffer.
constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 26;

// Throws InputError naming `what` (e.g. "image") when width×height is not positive or exceeds
// kMaxImagePixels; the message states the size, the memory it would cost and the limit.
void check_image_size(std::int64_t width, std::int64_t height, const char* what = "image");

class Framebuffer {
 public:
  Framebuffer() = default;
  Framebuffer(int width, int height, bool with_depth = false);

  int width() const { return width_; }
  int height() const { return height_; }
  bool has_depth() const { return !depth_.empty(); }

  void clear(const Rgba& background);
  // Clears the pixels x0 ≤ x < x1, y0 ≤ y < y1 (and their depth) only.
  void clear(const Rgba& background, int x0, int y0, int x1, int y1);

  float* row(int y) { return pixels_.data() + std::size_t(y) * width_ * 4; }
  const float* row(int y) const { return pixels_.data() + std::size_t(y) * width_ * 4; }
  float* pixel(int x, int y) { return row(y) + std::size_t(x) * 4; }
  const float* pixel(int x, int y) const { return row(y) + std::size_t(x) * 4; }
  Rgba at(int x, int y) const {
    const float* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
  float* data() { return pixels_.data(); }
  float* depth_data() { return depth_.data(); }
  float* depth_row(int y) { return depth_.data() + std::size_t(y) * width_; }
  const float* depth_row(int y) const { return depth_.data() + std::size_t(y) * width_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<float> pixels_;
  std::vector<float> depth_;
};

}  // namespace ndr
