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
  if (fragments_.size() * kSparse < pixels) {
    resolve_sparse(fb);
    return;
  }
  // Counting sort by pixel (stable: each pixel's fragments keep their arrival order) …
  start_.assign(pixels + 1, 0);
  for (const Fragment& f : fragments_) ++start_[f.pixel + 1];
  for (std::size_t p = 0; p < pixels; ++p) start_[p + 1] += start_[p];
  sorted_.resize(fragments_.size());
  std::vector<std::uint32_t>& next = start_;  // now the write position of each pixel
  for (const Fragment& f : fragments_) sorted_[next[f.pixel]++] = f;
  composite_sorted(fb);
}

void FragmentBuffer::composite_sorted(Framebuffer& fb) {
  Fragment* const end = sorted_.data() + sorted_.size();
  for (Fragment* first = sorted_.data(); first < end;) {
    Fragment* last = first + 1;
    while (last < end && last->pixel == first->pixel) ++last;
    composite_pixel(fb, first, last);
    first = last;
  }
}

void FragmentBuffer::resolve_sparse(Framebuffer& fb) {
  // Few fragments in a large band (strokes over one-colour faces): sort (pixel, arrival) pairs
  // instead of counting over every pixel of the band. The same order within each pixel as the
  // counting sort (arrival order), so the same picture.
  order_keys_.resize(fragments_.size());
  for (std::size_t i = 0; i < fragments_.size(); ++i)
    order_keys_[i] = (std::uint64_t{fragments_[i].pixel} << 32) | i;
  std::sort(order_keys_.begin(), order_keys_.end());
  sorted_.resize(fragments_.size());
  for (std::size_t i = 0; i < order_keys_.size(); ++i)
    sorted_[i] = fragments_[order_keys_[i] & 0xffffffffu];
  composite_sorted(fb);
}

void FragmentBuffer::composite_pixel(Framebuffer& fb, Fragment* first, Fragment* last) const {
  // … then each pixel's by depth, far first; equal keys by order. The order is total, so the
  // result is independent of the arrival order.
  const auto farther = [](const Fragment& p, const Fragment& q) {
    return p.key > q.key || (p.key == q.key && p.order < q.order);
  };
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
  const std::size_t p = first->pixel;
  const int x = band_.x0 + static_cast<int>(p % band_width_);
  const int y = band_.y0 + static_cast<int>(p / band_width_);
  float* pixel = fb.pixel(x, y);
  const bool depth_plane = fb.has_depth();
  float nearest = depth_plane ? fb.depth_row(y)[x] : 0.0f;
  for (const Fragment* f = first; f < last; ++f) {
    composite_over(pixel, Rgba{f->r, f->g, f->b, f->a});
    nearest = std::min(nearest, f->depth);
  }
  if (depth_plane) fb.depth_row(y)[x] = nearest;
}

}  // namespace ndr
