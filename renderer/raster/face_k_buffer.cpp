#include <ndrender/core/error.h>
#include <ndrender/raster/face_block_kernel.h>
#include <ndrender/raster/face_k_buffer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ndr {

void FaceKBuffer::begin(const PixelRect& band) {
  band_ = band;
  band_width_ = band.x1 - band.x0;
  const std::size_t rows = static_cast<std::size_t>(band.y1 - band.y0);
  marked_.assign(rows * static_cast<std::size_t>(band_width_), 0);
  marked_count_ = 0;
  marked_lo_.assign(rows, band.x1);
  marked_hi_.assign(rows, band.x0 - 1);
}

void FaceKBuffer::mark(std::size_t p) {
  if (marked_[p]) return;
  marked_[p] = 1;
  ++marked_count_;
}

void FaceKBuffer::set_strokes(const FragmentBuffer& strokes) {
  strokes_.clear();
  if (strokes.size() == 0) return;
  // Counting sort by pixel (FragmentBuffer::resolve's).
  const std::size_t pixels = marked_.size();
  stroke_start_.assign(pixels + 1, 0);
  for (const Fragment& f : strokes.fragments()) ++stroke_start_[f.pixel + 1];
  for (std::size_t p = 0; p < pixels; ++p) stroke_start_[p + 1] += stroke_start_[p];
  strokes_.resize(strokes.size());
  for (const Fragment& f : strokes.fragments()) strokes_[stroke_start_[f.pixel]++] = f;
  for (std::size_t p = pixels; p > 0; --p) stroke_start_[p] = stroke_start_[p - 1];
  stroke_start_[0] = 0;
  merge_equal_keys();
}

void FaceKBuffer::merge_equal_keys() {
  // Strokes that share an end (their caps) have fragments of exactly equal keys at its pixels,
  // which the kernel would mark: each run of equal keys at a pixel becomes one fragment, the
  // A-buffer's "over" of the run in its order (lower order first). Nothing lies strictly between
  // equal keys, and a face's fragment of the same key still marks the pixel.
  const std::size_t pixels = marked_.size();
  std::uint32_t out = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::uint32_t first = stroke_start_[p], last = stroke_start_[p + 1];
    stroke_start_[p] = out;
    if (last - first > 1) {
      std::sort(strokes_.begin() + first, strokes_.begin() + last,
                [](const Fragment& a, const Fragment& b) {
                  return a.key > b.key || (a.key == b.key && a.order < b.order);
                });
    }
    for (std::uint32_t k = first; k < last; ++k) {
      const Fragment f = strokes_[k];
      if (out > stroke_start_[p] && strokes_[out - 1].key == f.key) {
        Fragment& m = strokes_[out - 1];  // f over m
        const float keep = 1.0f - f.a;
        m = {
            f.r + m.r * keep,           f.g + m.g * keep, f.b + m.b * keep, f.a + m.a * keep, f.key,
            std::min(m.depth, f.depth), f.order,          m.pixel};
      } else {
        strokes_[out++] = f;
      }
    }
  }
  stroke_start_[pixels] = out;
  strokes_.resize(out);
}

void FaceKBuffer::mark_strokes_in(int bx, int by, int bw, int bh) {
  for (int y = by; y < by + bh; ++y)
    for (int x = bx; x < bx + bw; ++x) {
      const std::size_t p = index(x, y);
      if (stroke_start_[p] < stroke_start_[p + 1]) mark(p);
    }
}

bool FaceKBuffer::block_marked(int bx, int by, int bw, int bh) const {
  if (marked_count_ == 0) return false;
  for (int y = by; y < by + bh; ++y) {
    const std::uint8_t* row = marked_.data() + index(bx, y);
    for (int i = 0; i < bw; ++i)
      if (row[i]) return true;
  }
  return false;
}

void FaceKBuffer::find_marked_spans(const PixelRect& rect) {
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::uint8_t* row = marked_.data() + index(rect.x0, y);
    const std::size_t r = static_cast<std::size_t>(y - band_.y0);
    int lo = band_.x1, hi = band_.x0 - 1;
    for (int i = 0; i < rect.x1 - rect.x0; ++i) {
      if (!row[i]) continue;
      lo = std::min(lo, rect.x0 + i);
      hi = std::max(hi, rect.x0 + i);
    }
    marked_lo_[r] = lo;
    marked_hi_[r] = hi;
  }
}

namespace {

// Far to near, ties by the faces' order.
bool farther(float key_p, std::uint32_t order_p, float key_q, std::uint32_t order_q) {
  return key_p > key_q || (key_p == key_q && order_p < order_q);
}

// The keys the kernel can compute for the face at the block's pixel centres (ccx ± hw, ccy ± hh):
// the exact plane's range, in double, widened by the float evaluation's rounding,
// d₀ + d_x·x + d_y·y in three roundings: within 3u·(|d₀| + |d_x·x| + |d_y·y|), taken as 4u.
struct KeyRange {
  double lo, hi;
};
KeyRange key_range(const PreparedFace& f, float ccx, float ccy, float hw, float hh) {
  const double dx = f.ddx, dy = f.ddy;
  const double centre = f.d0 + dx * ccx + dy * ccy;
  const double spread = std::abs(dx) * hw + std::abs(dy) * hh;
  const double magnitude = std::abs(static_cast<double>(f.d0)) +
                           std::abs(dx) * (std::abs(ccx) + hw) +
                           std::abs(dy) * (std::abs(ccy) + hh);
  const double rounding = std::ldexp(4.0, -24) * magnitude;
  return {centre - spread - rounding, centre + spread + rounding};
}

}  // namespace

double FaceKBuffer::strokes_least_key(int bx, int by, int bw, int bh) const {
  double least = std::numeric_limits<double>::infinity();
  if (strokes_.empty()) return least;
  for (int y = by; y < by + bh; ++y) {
    const std::size_t p = index(bx, y);
    for (std::uint32_t k = stroke_start_[p]; k < stroke_start_[p + bw]; ++k)
      least = std::min(least, static_cast<double>(strokes_[k].key));
  }
  return least;
}

void FaceKBuffer::block_entries(const DrawList& list, int b, int bx, int by, int bw, int bh) {
  // The centre of the block's pixel centres, and half the span of its corners' centres.
  const float ccx = static_cast<float>(bx) + 0.5f * static_cast<float>(bw);
  const float ccy = static_cast<float>(by) + 0.5f * static_cast<float>(bh);
  const float hw = 0.5f * static_cast<float>(bw - 1), hh = 0.5f * static_cast<float>(bh - 1);
  // A margin for the float rounding of s at the corners: a face is inside (or outside) the
  // block only by more than it.
  constexpr float kMargin = 1.0f / 64;
  block_.clear();
  for (const Candidate& c : strip_) {
    if (b < c.first_block || b > c.last_block) continue;
    const PreparedFace& f = list.faces[c.face];
    const FaceSide* side = list.face_sides.data() + f.first_side;
    // Outside a side by more than the margin: the face misses the block; inside every side: it
    // covers the block whole.
    bool outside = false, interior = true;
    for (std::uint32_t k = 0; k < f.side_count && !outside; ++k) {
      const float s = side[k].nx * ccx + side[k].ny * ccy + side[k].c;
      const float extent = std::abs(side[k].nx) * hw + std::abs(side[k].ny) * hh;
      outside = s + extent < -0.5f - kMargin;
      interior = interior && s - extent > 0.5f + kMargin;
    }
    if (outside) continue;
    // Insertion by the depth at the block's centre into a list nearly in that order already.
    Candidate d = c;
    d.key = f.d0 + f.ddx * ccx + f.ddy * ccy;
    if (interior) d.flags |= kFaceBlockInterior;
    std::size_t k = block_.size();
    block_.push_back(d);
    for (; k > 0 && farther(d.key, d.order, block_[k - 1].key, block_[k - 1].order); --k)
      block_[k] = block_[k - 1];
    block_[k] = d;
  }
  entries_.clear();
  // The least key any fragment before the next entry can have in the block: the strokes' first.
  double least = strokes_least_key(bx, by, bw, bh);
  for (const Candidate& c : block_) {
    const KeyRange keys = key_range(list.faces[c.face], ccx, ccy, hw, hh);
    const bool nearest = keys.hi < least;
    least = std::min(least, keys.lo);
    entries_.push_back(c.face | c.flags | (nearest ? kFaceBlockNearest : 0u));
  }
}

void FaceKBuffer::collect_block(const DrawList& list, const PixelRect& block,
                                FragmentBuffer& marked) const {
  for (const std::uint32_t entry : entries_) {
    const std::uint32_t f = entry & kFaceBlockIndex;
    marked.set_source(list.face_order[f], 0.0f);
    collect_marked(list.faces[f], list.face_sides.data(), block, marked);
  }
}

bool FaceKBuffer::draw(const DrawList& list, std::span<const std::uint32_t> tile_faces,
                       const RasterKernels& kernels, Framebuffer& fb, FragmentBuffer& marked) {
  const bool depth_plane = fb.has_depth();
  const bool single_row = band_.y1 - band_.y0 == 1;
  bool within_limit = true;
  const int blocks = (band_width_ + kBlock - 1) / kBlock;
  for (int by = band_.y0; by < band_.y1; by += kBlock) {
    const int bh = std::min(kBlock, band_.y1 - by);
    const float ccx = 0.5f * static_cast<float>(band_.x0 + band_.x1);
    const float ccy = static_cast<float>(by) + 0.5f * static_cast<float>(bh);
    strip_.clear();
    for (const std::uint32_t f : tile_faces) {
      const PreparedFace& face = list.faces[f];
      // scan_face's rows (centres in [y0, y1]) and columns (the box widened by a pixel).
      if (static_cast<int>(std::floor(face.y1 - 0.5f)) < by ||
          static_cast<int>(std::ceil(face.y0 - 0.5f)) >= by + bh)
        continue;
      const int first = static_cast<int>(std::floor(face.x0 - 1.5f)) - band_.x0;
      const int last = static_cast<int>(std::floor(face.x1 + 0.5f)) - band_.x0;
      if (last < 0 || first >= band_width_) continue;
      NDR_DCHECK(f <= kFaceBlockIndex);  // an entry keeps the index in 29 bits
      const Rgba& cn = face.near_color;
      const Rgba& cf = face.far_color;
      const bool constant = cn.r == cf.r && cn.g == cf.g && cn.b == cf.b && cn.a == cf.a &&
                            face.sdx == 0.0f && face.sdy == 0.0f;
      strip_.push_back({face.d0 + face.ddx * ccx + face.ddy * ccy, f, list.face_order[f],
                        std::max(first, 0) / kBlock, std::min(last, band_width_ - 1) / kBlock,
                        constant ? kFaceBlockConstant : 0u});
    }
    if (strip_.empty()) {
      if (!strokes_.empty()) mark_strokes_in(band_.x0, by, band_width_, bh);  // the A-buffer's
      continue;
    }
    std::sort(strip_.begin(), strip_.end(), [](const Candidate& p, const Candidate& q) {
      return farther(p.key, p.order, q.key, q.order);
    });
    for (int b = 0; b < blocks; ++b) {
      const int bx = band_.x0 + b * kBlock;
      const int bw = std::min(kBlock, band_.x1 - bx);
      block_entries(list, b, bx, by, bw, bh);
      if (entries_.empty()) {
        if (!strokes_.empty()) mark_strokes_in(bx, by, bw, bh);  // strokes alone: the A-buffer's
        continue;
      }
      const FaceBlock block{list.faces.data(),
                            list.face_sides.data(),
                            entries_.data(),
                            entries_.size(),
                            bx,
                            by,
                            bw,
                            bh,
                            fb.pixel(bx, by),
                            static_cast<std::size_t>(fb.width()) * 4,
                            depth_plane ? fb.depth_row(by) + bx : nullptr,
                            static_cast<std::size_t>(fb.width()),
                            marked_.data() + index(bx, by),
                            static_cast<std::size_t>(band_width_),
                            strokes_.empty() ? nullptr : strokes_.data(),
                            strokes_.empty() ? nullptr : stroke_start_.data() + index(bx, by),
                            static_cast<std::size_t>(band_width_)};
      const std::size_t m = kernels.composite_face_block(block);
      marked_count_ += m;
      if (!within_limit || !block_marked(bx, by, bw, bh)) continue;
      const PixelRect rect{bx, by, bx + bw, by + bh};
      find_marked_spans(rect);
      collect_block(list, rect, marked);
      within_limit = single_row || marked.size() <= FragmentBuffer::kMaxBandFragments;
    }
  }
  if (marked_count_ > 0) find_marked_spans(band_);  // for collect_marked over the band
  // The strokes' fragments at unmarked pixels are drawn; the faces' were collected at marked ones.
  marked.retain([&](const Fragment& f) { return marked_[f.pixel] != 0; });
  return within_limit;
}

void FaceKBuffer::collect_marked(const PreparedFace& face, const FaceSide* sides,
                                 const PixelRect& clip, FragmentBuffer& marked) const {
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
  scan_face_rows(f, sides, clip, rows, add, [&](int j, int lo, int hi) {
    for (int i = lo; i <= hi; ++i) add(i, j, 1.0f);
  });
}

}  // namespace ndr
