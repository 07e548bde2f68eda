#include "render/framebuffer.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.h"

namespace ndr {

void check_image_size(std::int64_t width, std::int64_t height, const char* what) {
  if (width < 1 || height < 1) {
    throw InputError(std::string(what) + " size " + std::to_string(width) + "×" +
                     std::to_string(height) +
                     " is not positive: width and height must be at least 1");
  }
  // Doubles: width·height of two huge ints must not overflow before it is compared.
  const double pixels = double(width) * double(height);
  if (pixels > double(kMaxImagePixels)) {
    constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
    char text[256];
    std::snprintf(
        text, sizeof text,
        "%s size %lld×%lld (%.1f Mpx) is too large to render: it needs %.2f GiB per float RGBA "
        "framebuffer (one per thread); the limit is %.1f Mpx (%.2f GiB)",
        what, static_cast<long long>(width), static_cast<long long>(height), pixels / 1e6,
        pixels * 16 / kGiB, double(kMaxImagePixels) / 1e6, double(kMaxImagePixels) * 16 / kGiB);
    throw InputError(text);
  }
}

namespace {
// The pixel count, checked before anything is allocated.
std::size_t checked_pixel_count(int width, int height) {
  check_image_size(width, height, "framebuffer");
  return std::size_t(width) * std::size_t(height);
}
}  // namespace

Framebuffer::Framebuffer(int width, int height, bool with_depth)
    : width_(width), height_(height), pixels_(checked_pixel_count(width, height) * 4) {
  if (with_depth) depth_.resize(std::size_t(width) * height);
}

void Framebuffer::clear(const Rgba& background) {
  for (std::size_t i = 0; i < pixels_.size(); i += 4) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
    pixels_[i + 3] = background.a;
  }
  std::fill(depth_.begin(), depth_.end(), std::numeric_limits<float>::infinity());
}

void Framebuffer::clear(const Rgba& background, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y) {
    float* p = pixel(x0, y);
    for (int x = x0; x < x1; ++x, p += 4) {
      p[0] = background.r;
      p[1] = background.g;
      p[2] = background.b;
      p[3] = background.a;
    }
    if (has_depth())
      std::fill(depth_row(y) + x0, depth_row(y) + x1, std::numeric_limits<float>::infinity());
  }
}

}  // namespace ndr
