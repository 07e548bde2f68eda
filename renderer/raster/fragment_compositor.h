#pragma once
// FragmentCompositor: tiles with faces. After its trail dots, every face and every stroke of the
// tile becomes fragments, and each pixel composites its fragments sorted by depth, far to near
// (fragment_buffer.h) — exact transparency whatever the order of the faces, with edges and dots in
// depth order among the faces. A tile that no face touches goes to the strokes' compositor, so
// scenes without faces are unchanged to the bit.
//
// The A-buffer holds one band of the tile at a time, at most FragmentBuffer::kMaxBandFragments: a
// band that would hold more is halved and filled again, so memory stays bounded for any depth
// complexity.
//
// When every face of the scene has one straight colour (one_face_color), the order of the faces'
// fragments does not matter, so a band keeps only each pixel's transmittance T = Π(1 − αᵢ) and
// composites once (face_transmittance.h). The band's strokes are collected first; the pixels they
// touch keep the A-buffer (their face fragments are stored and sorted with the strokes' as
// above), every other pixel is drawn from T: the A-buffer's picture within float rounding
// ((7n + 4)·2⁻²⁴ per channel for n faces at a pixel).
//
// Faces of several colours (neither of the paths below) go through FaceKBuffer (face_k_buffer.h):
// per block of 8 × 8 pixels the faces far to near at its centre, each pixel a k-buffer in
// registers, the strokes' fragments of the band among them; the pixels whose fragments arrive too
// far out of that order, and strokes' pixels without faces, are the A-buffer's (its band split
// further when their fragments exceed its limit).
// The A-buffer's picture within (7n + 2)·2⁻²⁴ per channel.

#include <ndrender/raster/compositor.h>

#include <optional>

namespace ndr {

// Tiles with faces through the A-buffer, band by band; the other tiles through `strokes`.
class FragmentCompositor final : public Compositor {
 public:
  // A stroke's A-buffer sort key is its depth less this fraction of the depth range (the
  // animation's, Framing), so that an edge on a face's boundary (at the face's own depth) stays
  // on top of it. The pieces of hidden edges (hidden: dashed, hidden_lines.h) have the key −∞:
  // they show through the faces that hide them.
  static constexpr double kStrokeDepthBias = 0.02;

  // `face_color`: every face has this one straight colour, so a band keeps only each pixel's
  // transmittance where no stroke is (face_transmittance.h); nullopt: the A-buffer everywhere.
  // `kernels`: the k-buffer's (raster_kernels.h). `exact_only`: the A-buffer for every face of
  // several colours (the reference the k-buffer is tested against).
  FragmentCompositor(const Compositor& strokes, const RasterKernels& kernels,
                     std::optional<LinearRgb> face_color, bool exact_only = false)
      : strokes_(strokes), kernels_(kernels), face_color_(face_color), exact_only_(exact_only) {}
  void begin_frame(const TileGrid& grid, std::size_t passes, int workers,
                   CompositorBuffers& buffers) const override;
  void draw_tile(const TileInput& in, Framebuffer& framebuffer,
                 CompositorBuffers& buffers) const override;
  void end_pass(const CompositorBuffers& buffers, BinnedFrame& bins) const override {
    strokes_.end_pass(buffers, bins);
  }

 private:
  // Fills the A-buffer with the band's fragments; false (and stops) when they exceed its limit.
  bool fill_band(const TileInput& in, const PixelRect& band, Framebuffer& framebuffer,
                 FragmentBuffer& fragments) const;
  // The one-colour path's band: the strokes' fragments first, then the faces into the
  // transmittance (and into `fragments` where a stroke is); false when over the limit.
  bool fill_band_transmittance(const TileInput& in, const PixelRect& band, Framebuffer& framebuffer,
                               FragmentBuffer& fragments, FaceTransmittance& transmittance) const;
  // The k-buffer's band: the strokes' fragments first (false when over the limit), then the
  // faces through the k-buffer, then the A-buffer at the pixels it marked.
  bool draw_band_k_buffer(const TileInput& in, const PixelRect& band, Framebuffer& framebuffer,
                          FragmentBuffer& fragments, FaceKBuffer& k_buffer) const;
  // The A-buffer at the k-buffer's marked pixels of `rect` (the strokes' and every face's
  // fragments there); halves `rect` while the fragments exceed the limit.
  void resolve_marked(const TileInput& in, const PixelRect& rect, Framebuffer& framebuffer,
                      FragmentBuffer& fragments, const FaceKBuffer& k_buffer) const;
  // Adds the band's strokes to `fragments` (after every face at equal keys); false when over the
  // limit.
  bool add_band_strokes(const TileInput& in, const PixelRect& band, Framebuffer& framebuffer,
                        FragmentBuffer& fragments) const;

  const Compositor& strokes_;
  const RasterKernels& kernels_;
  std::optional<LinearRgb> face_color_;
  bool exact_only_;
};

}  // namespace ndr
