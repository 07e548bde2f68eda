#pragma once
// FragmentBuffer: an A-buffer for one band of a tile — every fragment (a face's or a stroke's
// premultiplied colour × coverage at one pixel, with its depth) is kept, then each pixel's
// fragments are sorted by depth and composited far to near with "over" (framebuffer.h), in
// linear light. The result is exact per pixel and does not depend on the order in which the
// fragments arrived: only on their depths (and, at exactly equal sort keys, on their `order`,
// lower first, which callers make a function of the frame, never of threads).
//
// When every face has one straight colour the order does not matter, and FragmentCompositor keeps
// only each pixel's transmittance instead (face_transmittance.h), except at the pixels where a
// stroke has a fragment: those still come here.
//
// Memory is bounded by the caller: FragmentCompositor fills a band of a tile, and when the band
// holds more than kMaxBandFragments it halves the band and fills it again (fragment_compositor.h).

#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace ndr {

struct Fragment {
  float r, g, b, a;     // premultiplied, × coverage
  float key;            // the sort key: the depth, minus a stroke's bias
  float depth;          // for the depth plane
  std::uint32_t order;  // equal keys: lower first (farther)
  std::uint32_t pixel;  // (y − band.y0)·band width + (x − band.x0)
};

class FragmentBuffer {
 public:
  static constexpr std::size_t kMaxBandFragments = std::size_t{1} << 18;  // 8 MiB, twice (sorted)

  // Starts a band (inside the framebuffer); drops the fragments of the previous one.
  void begin(const PixelRect& band);
  const PixelRect& band() const { return band_; }
  std::size_t size() const { return fragments_.size(); }
  const std::vector<Fragment>& fragments() const { return fragments_; }  // in arrival order

  // What add() records with every fragment until the next call (a stroke's or face's identity).
  void set_source(std::uint32_t order, float key_bias) {
    order_ = order;
    key_bias_ = key_bias;
  }
  // Pixel (x, y) inside the band; colour already × coverage.
  void add(int x, int y, float r, float g, float b, float a, float depth) {
    if (!(a > 0.0f)) return;
    fragments_.push_back(
        {r, g, b, a, depth - key_bias_, depth, order_,
         static_cast<std::uint32_t>((y - band_.y0) * band_width_ + (x - band_.x0))});
  }

  // Keeps only the fragments f with keep(f) (in arrival order).
  template <class Keep>
  void retain(Keep&& keep) {
    fragments_.erase(std::remove_if(fragments_.begin(), fragments_.end(),
                                    [&](const Fragment& f) { return !keep(f); }),
                     fragments_.end());
  }

  // Composites every pixel's fragments over the framebuffer's pixel, far to near; the depth plane
  // (if any) gets the nearest fragment's depth where it is nearer.
  void resolve(Framebuffer& framebuffer);

 private:
  // Below one fragment per kSparse pixels of the band, resolve sorts the fragments by pixel
  // instead of counting over every pixel.
  static constexpr std::size_t kSparse = 8;
  void resolve_sparse(Framebuffer& framebuffer);
  // sorted_ (the fragments grouped by pixel, each pixel's in arrival order), pixel by pixel.
  void composite_sorted(Framebuffer& framebuffer);
  // One pixel's fragments [first, last): sorted far to near, composited over the framebuffer.
  void composite_pixel(Framebuffer& framebuffer, Fragment* first, Fragment* last) const;

  PixelRect band_;
  int band_width_ = 0;
  std::uint32_t order_ = 0;
  float key_bias_ = 0;
  std::vector<Fragment> fragments_, sorted_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint64_t> order_keys_;
};

}  // namespace ndr
