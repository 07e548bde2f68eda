#pragma once
// Framebuffer: one frame in float, linear light, premultiplied RGBA (4 floats a pixel, rows top
// to bottom), with an optional depth plane (the nearest depth drawn at each pixel, +∞ where
// nothing was drawn) for the EXR Z channel.
//
// Compositing is Porter-Duff "over" on premultiplied colour (src over dst):
//   C = C_s + C_d·(1 − α_s),   α = α_s + α_d·(1 − α_s)
// which is exact in linear light; sRGB encoding happens only when a frame is written.
//
// The dirty set. A framebuffer knows its background (the colour of its last clear, or of its
// construction) and a dirty set that contains every pixel that may differ from it:
//
//   invariant: every pixel outside the dirty set is the background, with depth +∞.
//
// The dirty set is kept per cell of kDirtyRows rows × kDirtyColumns columns, as the one span
// [lo, hi) of columns of that cell that may have been written (the union of what was marked in
// it). It may hold more than was written, never less. Clearing then writes only the dirty
// spans: a frame of a few strokes clears the pixels its predecessor drew, not the whole frame
// (the 4-cube of bench_render restores 76 k of 2.07 M pixels at 1920×1080, 1.2 of 33 MB).
// Whoever writes pixels marks them first (mark_dirty): the rasteriser (fill_stroke) marks the
// rows of each stroke (a compositor marks a tile of many strokes whole instead), the A-buffer's
// tiles and the overlay's boxes their rectangles, read_frame_file the whole frame. Writes through
// row(), pixel() or data() that are not marked break the invariant: in builds with NDR_DCHECK on,
// set_background() checks it (every clean pixel is compared with the background).
//
// Threads: marks and restores of different cells touch different memory, so tiles that are
// unions of whole cells (FrameRasterizer::kTile is a multiple of both cell sides) may be marked,
// drawn and restored on different threads. set_background() and clear() touch every cell: one
// thread, before the tiles start. Each Framebuffer has its own dirty set, so frames in flight
// on several threads (one framebuffer each) do not interact.

#include <ndrender/core/huge_pages.h>
#include <ndrender/core/image_limits.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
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

// Memory for a framebuffer's planes, not initialised. Planes of kHugePageBytes or more start on a
// kHugePageBytes boundary and ask Linux for transparent huge pages (madvise): the first write
// to a 1920×1080 float frame (33 MB) then takes 16 page faults instead of 8 100, which on a
// virtual machine cost most of the first frame. Elsewhere, or when refused, ordinary pages.
void* allocate_plane(std::size_t bytes);
void free_plane(void* plane) noexcept;

// A std::vector allocator over allocate_plane whose value-less construct() default-initialises:
// a std::vector<float> of it is sized without being zero-filled (the Framebuffer fills it once,
// with its background).
template <class T>
struct PlaneAllocator {
  using value_type = T;
  PlaneAllocator() = default;
  template <class U>
  PlaneAllocator(const PlaneAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_plane(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { free_plane(p); }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
  template <class U>
  bool operator==(const PlaneAllocator<U>&) const noexcept {
    return true;
  }
};

class Framebuffer {
 public:
  static constexpr int kDirtyRows = 4;      // rows per cell of the dirty set
  static constexpr int kDirtyColumns = 32;  // columns per cell of the dirty set

  Framebuffer() = default;
  // Every pixel `fill` (default transparent black), depth +∞, nothing dirty; the memory is
  // written once.
  Framebuffer(int width, int height, bool with_depth = false, const Rgba& fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  bool has_depth() const { return !depth_.empty(); }

  // The colour of every pixel outside the dirty set.
  const Rgba& background() const { return background_; }

  // Every pixel `background`, depth +∞; nothing dirty. Writes only the dirty spans when the
  // background is unchanged, every pixel otherwise. One thread.
  void clear(const Rgba& background);
  // Makes `background` the colour that restore() restores. If it differs (in any bit) from the
  // current one, every pixel becomes dirty (none is known to be it yet); otherwise nothing
  // changes. One thread, before any restore() for that background.
  void set_background(const Rgba& background);
  // The dirty pixels of x0 ≤ x < x1, y0 ≤ y < y1 back to the background (depth +∞). The cells
  // the rectangle covers whole are clean afterwards; the others keep their span (a superset of
  // what is still dirty). Cells of different calls on different threads must be disjoint.
  void restore(int x0, int y0, int x1, int y1);

  // Declares that the pixels x0 ≤ x < x1, y0 ≤ y < y1 (clipped to the picture) may be written.
  void mark_dirty(int x0, int y0, int x1, int y1);
  // Whether pixel (x, y) is in the dirty set.
  bool is_dirty(int x, int y) const;
  // Calls f(x0, x1) for the dirty columns x0 ≤ x < x1 of row y, left to right, spans of
  // neighbouring cells that touch joined into one; every other pixel of the row is the background.
  template <class F>
  void for_each_dirty_span(int y, F&& f) const {
    const int band = y / kDirtyRows;
    int lo = 0, hi = 0;  // the span being joined; empty when lo == hi
    for (int c = 0; c < cells_x_; ++c) {
      const Span& s = cell(band, c);
      if (s.lo >= s.hi) continue;
      if (lo < hi && s.lo > hi) {
        f(lo, hi);
        lo = hi = 0;
      }
      if (lo == hi) lo = s.lo;
      hi = s.hi;
    }
    if (lo < hi) f(lo, hi);
  }
  // The number of pixels in the dirty set (the sum of the cells' spans).
  std::size_t dirty_pixels() const;
  // The invariant: every pixel outside the dirty set is the background, depth +∞ (bit for bit).
  bool clean_pixels_are_background() const;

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
  // Columns lo ≤ x < hi of one cell may be dirty; empty when lo ≥ hi.
  struct Span {
    std::int32_t lo, hi;
  };
  static constexpr Span kClean{INT32_MAX, INT32_MIN};  // min/max with it give the other span

  Span& cell(int band, int column) { return dirty_[std::size_t(band) * cells_x_ + column]; }
  const Span& cell(int band, int column) const {
    return dirty_[std::size_t(band) * cells_x_ + column];
  }
  // Rows y0 ≤ y < y1, columns x0 ≤ x < x1 to the background.
  void fill(int x0, int y0, int x1, int y1);

  int width_ = 0;
  int height_ = 0;
  int cells_x_ = 0, cells_y_ = 0;
  Rgba background_;
  std::vector<float, PlaneAllocator<float>> pixels_;
  std::vector<float, PlaneAllocator<float>> depth_;
  std::vector<Span> dirty_;  // cells_y_ × cells_x_, row by row
};

// Inline: the rasteriser marks every stroke, band by band.
inline void Framebuffer::mark_dirty(int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  if (x0 >= x1 || y0 >= y1) return;
  const int c0 = x0 / kDirtyColumns, c1 = (x1 - 1) / kDirtyColumns;
  for (int band = y0 / kDirtyRows; band <= (y1 - 1) / kDirtyRows; ++band) {
    for (int c = c0; c <= c1; ++c) {
      Span& span = cell(band, c);
      span.lo = std::min(span.lo, std::max(x0, c * kDirtyColumns));
      span.hi = std::max(span.hi, std::min(x1, (c + 1) * kDirtyColumns));
    }
  }
}

}  // namespace ndr
