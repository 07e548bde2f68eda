#pragma once
// FaceKBuffer: the A-buffer's exact fast path for faces of any colours (many colours, a hue depth
// cue, lit faces). fragment_buffer.h stores every fragment and sorts each pixel's; here nothing is
// stored. The band is cut into blocks of 8 × 8 pixels; each block's faces are sorted far to near
// by their depth at the block's centre (an insertion sort of the faces in their order at the
// centre of the strip of blocks, which is nearly the same), and the block kernel
// (face_block_kernel.h, through the raster_kernels table) keeps, per pixel, a k-buffer of the
// kSlots nearest unfolded fragments and the composite of the others, in registers, while the faces
// stream by. A face whose depth range over the block (rounding included) lies wholly in front of
// every fragment before it in the block is flagged, and the kernel puts its fragments in front of
// the k-buffer without comparing (the same bits as comparing). A pixel whose fragments arrive more
// than kSlots places out of that order, or with equal depths, is marked, and the A-buffer draws it:
// the faces' fragments at the marked pixels of a block go to a FragmentBuffer. The strokes'
// fragments (edges and dots among the faces, with their A-buffer keys) enter each pixel's k-buffer
// before its faces (set_strokes(): sorted by pixel, equal keys at a pixel merged into one by "over"
// in the A-buffer's order); a block or a strip of blocks without faces leaves its strokes' pixels
// to the A-buffer.
//
// Every unmarked pixel is composited in exact depth order: the A-buffer's picture within
// (7n + 2)·2⁻²⁴ per channel for n fragments at a pixel (face_block_kernel.h), and the marked ones
// are the A-buffer's.

#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/raster_kernels.h>

#include <cstdint>
#include <span>
#include <vector>

namespace ndr {

class FaceKBuffer {
 public:
  static constexpr int kBlock = 8;  // pixels a side: a row of a block is one 8-lane vector

  // Starts a band (inside the framebuffer): no pixel marked.
  void begin(const PixelRect& band);
  // The band's strokes' fragments (`strokes`, the band's FragmentBuffer), which the blocks take
  // among their faces' fragments.
  void set_strokes(const FragmentBuffer& strokes);
  // Composites the faces `tile_faces` (indices into list.faces) and the strokes' fragments at
  // every unmarked pixel of the band into `framebuffer`, and marks the pixels out of order (and
  // those with strokes but no face). `marked` (the band's FragmentBuffer, holding the strokes')
  // keeps the strokes' fragments at the marked pixels only, and gets the faces' there, block by
  // block; false if they would exceed FragmentBuffer::kMaxBandFragments (and the band is more
  // than one row): then `marked` holds only part of them, and the caller collects them again in
  // thinner bands (collect_marked, and the strokes' at marked pixels).
  bool draw(const DrawList& list, std::span<const std::uint32_t> tile_faces,
            const RasterKernels& kernels, Framebuffer& framebuffer, FragmentBuffer& marked);
  bool any_marked() const { return marked_count_ > 0; }
  bool marked(int x, int y) const { return marked_[index(x, y)] != 0; }
  std::size_t marked_count() const { return marked_count_; }
  // The face's fragments at the marked pixels inside `clip` (within the band), into `marked`
  // (its band `clip`, its source set by the caller).
  void collect_marked(const PreparedFace& face, const FaceSide* sides, const PixelRect& clip,
                      FragmentBuffer& marked) const;

 private:
  struct Candidate {
    float key;  // the face's depth at the centre of the strip, then of the block
    std::uint32_t face, order;
    int first_block, last_block;  // the strip's blocks the face's columns meet
    std::uint32_t flags;          // kFaceBlockConstant, then kFaceBlockInterior in a block
  };
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - band_.y0) * band_width_ + (x - band_.x0);
  }
  void mark(std::size_t p);
  // Each pixel's strokes' fragments of equal keys as one.
  void merge_equal_keys();
  // Marks the pixels of the block that hold a stroke's fragment.
  void mark_strokes_in(int bx, int by, int bw, int bh);
  // Whether any pixel of the block is marked.
  bool block_marked(int bx, int by, int bw, int bh) const;
  // Each row's marked span within `rect`'s columns (collect_marked's rows), for rect's rows.
  void find_marked_spans(const PixelRect& rect);
  // The fragments of the block's entries at its marked pixels, into `marked`.
  void collect_block(const DrawList& list, const PixelRect& block, FragmentBuffer& marked) const;
  // The least key of the strokes' fragments in the block (+∞: none).
  double strokes_least_key(int bx, int by, int bw, int bh) const;
  // The strip's faces that touch block `b` (at bx, by, bw × bh pixels), far to near, into
  // entries_.
  void block_entries(const DrawList& list, int b, int bx, int by, int bw, int bh);

  PixelRect band_;
  int band_width_ = 0;
  std::vector<std::uint8_t> marked_;
  std::size_t marked_count_ = 0;
  // Per row of the band: the marked pixels' x range, lo > hi when none.
  std::vector<int> marked_lo_, marked_hi_;
  // The strokes' fragments sorted by pixel, and each pixel's first (band pixels + 1 of them).
  std::vector<Fragment> strokes_;
  std::vector<std::uint32_t> stroke_start_;
  std::vector<Candidate> strip_, block_;
  std::vector<std::uint32_t> entries_;
};

}  // namespace ndr
