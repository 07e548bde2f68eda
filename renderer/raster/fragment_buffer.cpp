#include <ndrender/raster/fragment_buffer.h>

#include <algorithm>

namespace ndr {

void FragmentBuffer::begin(const PixelRect& band) {
  band_ = band;
  band_width_ = band.x1 - band.x0;
  fragments_.clear();
}

void FragmentBuffer::resolve(Framebuffer& fb) {
  if (fragments_.empty()) return;
  const std::size_t pixels = static_cast<std::size_t>(band_width_) * (band_.y1 - band_.y0);
  // Counting sort by pixel (stable: each pixel's fragments keep their arrival order) …
  start_.assign(pixels + 1, 0);
  for (const Fragment& f : fragments_) ++start_[f.pixel + 1];
  for (std::size_t p = 0; p < pixels; ++p) start_[p + 1] += start_[p];
  sorted_.resize(fragments_.size());
  {
    std::vector<std::uint32_t>& next = start_;  // reused as the write position, then restored
    for (const Fragment& f : fragments_) sorted_[next[f.pixel]++] = f;
    for (std::size_t p = pixels; p > 0; --p) next[p] = next[p - 1];
    next[0] = 0;
  }
  // … then each pixel's by depth, far first; equal keys by order. The order is total, so the
  // result is independent of the arrival order.
  const auto farther = [](const Fragment& p, const Fragment& q) {
    return p.key > q.key || (p.key == q.key && p.order < q.order);
  };
  const bool depth_plane = fb.has_depth();
  for (std::size_t p = 0; p < pixels; ++p) {
    Fragment* first = sorted_.data() + start_[p];
    Fragment* last = sorted_.data() + start_[p + 1];
    if (first == last) continue;
    // Insertion sort: the faces arrive far to near by mean depth (the tile scheduler bins them so),
    // so a pixel's fragments are nearly sorted and this is about linear; when they are not (more
    // moves than 8 a fragment), std::sort takes over. Either way the result is the same order.
    std::size_t moves = 0;
    const std::size_t budget = 8 * static_cast<std::size_t>(last - first) + 64;
    for (Fragment* i = first + 1; i < last && moves <= budget; ++i) {
      const Fragment f = *i;
      Fragment* j = i;
      for (; j > first && farther(f, *(j - 1)); --j) *j = *(j - 1);
      *j = f;
      moves += static_cast<std::size_t>(i - j);
    }
    if (moves > budget) std::sort(first, last, farther);
    const int x = band_.x0 + static_cast<int>(p % band_width_);
    const int y = band_.y0 + static_cast<int>(p / band_width_);
    float* pixel = fb.pixel(x, y);
    float nearest = depth_plane ? fb.depth_row(y)[x] : 0.0f;
    for (const Fragment* f = first; f < last; ++f) {
      composite_over(pixel, Rgba{f->r, f->g, f->b, f->a});
      nearest = std::min(nearest, f->depth);
    }
    if (depth_plane) fb.depth_row(y)[x] = nearest;
  }
}

}  // namespace ndr
