#include <ndrender/core/error.h>
#include <ndrender/core/huge_pages.h>
#include <ndrender/raster/framebuffer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>

namespace ndr {

void* allocate_plane(std::size_t bytes) {
  if (bytes < kHugePageBytes) {
    if (void* p = std::malloc(bytes)) return p;
    throw std::bad_alloc();
  }
  // aligned_alloc wants a multiple of the alignment.
  const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  void* p = std::aligned_alloc(kHugePageBytes, rounded);
  if (!p) throw std::bad_alloc();
  advise_huge_pages(p, rounded, kHugePageBytes);  // advice only: refused, the pages stay small
  return p;
}

void free_plane(void* plane) noexcept { std::free(plane); }

namespace {
// The pixel count, checked before anything is allocated.
std::size_t checked_pixel_count(int width, int height) {
  check_image_size(width, height, "the framebuffer");
  return std::size_t(width) * std::size_t(height);
}
}  // namespace

Framebuffer::Framebuffer(int width, int height, bool with_depth, const Rgba& fill)
    : width_(width), height_(height), background_(fill) {
  pixels_.resize(checked_pixel_count(width, height) * 4);  // not zero-filled: fill() writes it
  if (with_depth) depth_.resize(std::size_t(width) * height);
  cells_x_ = (width + kDirtyColumns - 1) / kDirtyColumns;
  cells_y_ = (height + kDirtyRows - 1) / kDirtyRows;
  dirty_.assign(std::size_t(cells_x_) * cells_y_, kClean);
  this->fill(0, 0, width, height);
}

void Framebuffer::fill(int x0, int y0, int x1, int y1) {
  if (x0 >= x1) return;
  const Rgba bg = background_;
  for (int y = y0; y < y1; ++y) {
    float* p = pixel(x0, y);
    for (int x = x0; x < x1; ++x, p += 4) std::memcpy(p, &bg, sizeof bg);
    if (has_depth())
      std::fill(depth_row(y) + x0, depth_row(y) + x1, std::numeric_limits<float>::infinity());
  }
}

void Framebuffer::clear(const Rgba& background) {
  set_background(background);
  restore(0, 0, width_, height_);
}

void Framebuffer::set_background(const Rgba& background) {
  // A wrong mark elsewhere shows here, before it can leave stale pixels in a frame.
  NDR_DCHECK(clean_pixels_are_background());
  if (std::memcmp(&background, &background_, sizeof background) == 0) return;
  background_ = background;
  for (int band = 0; band < cells_y_; ++band) {
    for (int c = 0; c < cells_x_; ++c) {
      cell(band, c) = {c * kDirtyColumns, std::min(width_, (c + 1) * kDirtyColumns)};
    }
  }
}

void Framebuffer::restore(int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  if (x0 >= x1 || y0 >= y1) return;
  for (int band = y0 / kDirtyRows; band <= (y1 - 1) / kDirtyRows; ++band) {
    const int band_y0 = band * kDirtyRows, band_y1 = std::min(height_, band_y0 + kDirtyRows);
    const int ry0 = std::max(y0, band_y0), ry1 = std::min(y1, band_y1);
    for (int c = x0 / kDirtyColumns; c <= (x1 - 1) / kDirtyColumns; ++c) {
      Span& span = cell(band, c);
      if (span.lo >= span.hi) continue;
      const int lo = std::max(span.lo, x0), hi = std::min(span.hi, x1);
      fill(lo, ry0, hi, ry1);
      const int cell_x0 = c * kDirtyColumns, cell_x1 = std::min(width_, cell_x0 + kDirtyColumns);
      if (ry0 == band_y0 && ry1 == band_y1 && x0 <= cell_x0 && x1 >= cell_x1) span = kClean;
    }
  }
}

bool Framebuffer::is_dirty(int x, int y) const {
  const Span& span = cell(y / kDirtyRows, x / kDirtyColumns);
  return x >= span.lo && x < span.hi;
}

std::size_t Framebuffer::dirty_pixels() const {
  std::size_t total = 0;
  for (int band = 0; band < cells_y_; ++band) {
    const int rows = std::min(height_, (band + 1) * kDirtyRows) - band * kDirtyRows;
    for (int c = 0; c < cells_x_; ++c) {
      const Span& span = cell(band, c);
      if (span.lo < span.hi) total += std::size_t(span.hi - span.lo) * rows;
    }
  }
  return total;
}

bool Framebuffer::clean_pixels_are_background() const {
  constexpr float kFar = std::numeric_limits<float>::infinity();
  // Pixels x0 ≤ x < x1 of row y are the background.
  const auto clean = [&](int y, int x0, int x1) {
    for (int x = x0; x < x1; ++x) {
      if (std::memcmp(pixel(x, y), &background_, sizeof background_) != 0) return false;
      if (has_depth() && depth_row(y)[x] != kFar) return false;
    }
    return true;
  };
  for (int y = 0; y < height_; ++y) {
    for (int c = 0; c < cells_x_; ++c) {
      const int x0 = c * kDirtyColumns, x1 = std::min(width_, x0 + kDirtyColumns);
      const Span& span = cell(y / kDirtyRows, c);
      const bool ok = span.lo >= span.hi ? clean(y, x0, x1)
                                         : clean(y, x0, std::min(x1, span.lo)) &&
                                               clean(y, std::max(x0, span.hi), x1);
      if (!ok) return false;
    }
  }
  return true;
}

}  // namespace ndr
