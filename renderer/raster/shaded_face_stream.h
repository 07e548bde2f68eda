#pragma once
// ShadedFaceStream: an exact fast path for lit faces of one colour (renderer/math/README.md §10),
// which FrameRasterizer no longer chooses: the faces' k-buffer (face_k_buffer.h) draws lit faces
// in about 0.6 of its time (tests/bench/RESULTS.md); FragmentCompositor takes it when given the
// lit colour. A lit face's straight colour is s·c — its shade s (face_lighting.h) times the
// one colour c every face has — so "over" no longer commutes (face_transmittance.h needs one
// straight colour) and the order of a pixel's fragments matters. But it is one number per
// fragment: with eᵢ = sᵢ·αᵢ, "over" far to near gives
//
//   C = c·P + C₀·T,   P = Σᵢ eᵢ·Πⱼ₍ₙₑₐᵣₑᵣ₎(1 − αⱼ),   T = Πᵢ(1 − αᵢ)   (alpha: 1 − T + C₀,α·T),
//
// which each pixel can accumulate as its fragments arrive, P ← e + (1 − α)·P and T ← (1 − α)·T,
// as long as they arrive far to near. The tile's faces are handed over sorted far to near by their
// depth at the middle of their box in the tile, so a pixel's fragments nearly always do. Each
// pixel keeps P and T of the fragments it has folded in, the two newest nearest fragments apart
// (each its e, α and depth key; first the nearer) and the key of the nearest fragment folded in,
// and takes each new fragment as:
//
//   nearer than the first kept            → fold the second in, keep the new one first;
//   between the first and the second      → fold the second in, keep the new one second;
//   between the second and the folded     → fold the new one in (it goes just behind the kept);
//   otherwise (farther, or an equal key)  → mark the pixel.
//
// Folded fragments are thus always in depth order, and the two kept apart nearer than all of
// them: an unmarked pixel ends with exactly the A-buffer's order. Any order of three fragments in
// a row costs nothing: the three faces of the 120-cell that meet at an edge lie at nearly one
// depth there and arrive in any order (with one fragment kept apart, two of the six orders
// would mark the pixel).
// A marked pixel goes to the A-buffer: after the faces are streamed, collect_marked() adds every
// face's fragments there (scan_face_rows: only the rows and columns that hold marks), with the
// strokes' (mark_strokes() marks the pixels where a stroke has a fragment first, as
// face_transmittance.h does). Ties go to the A-buffer too, which orders them by the faces' order.
//
// Why not a transmittance: flat shading gives one shade sᵢ per face, but the straight colours
// sᵢ·c still differ from face to face, so "over" does not commute and only the depth order gives
// P exactly (face_transmittance.h needs one straight colour).
//
// Float error against the A-buffer, per channel, n fragments at a pixel, u = 2⁻²⁴, first order:
// each fold rounds e = s·α, 1 − α, a product and a sum (4u, damped by the later factors), and the
// composite c·P + C₀·T three times; the A-buffer rounds each fragment's colour three times
// (c·α·coverage·shade) and each "over" three times: within (10n + 3)·u together. Both use the same
// α, shade and depth, bit for bit (face_sample): a pixel is marked or not by the same keys.

#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace ndr {

// The one straight colour every drawn face of the scene has before its shade, when some face is
// lit (face_shading); nullopt otherwise, or with faces in several colours or a hue depth cue that
// changes them (one_face_color's rule without the shading).
std::optional<LinearRgb> one_lit_face_color(const Scene& scene);

class ShadedFaceStream {
 public:
  // Starts a band (inside the framebuffer); `depth_plane`: also keep the nearest face depth.
  void begin(const PixelRect& band, bool depth_plane);
  // Marks the pixels of the band where `strokes` holds a fragment: they go to the A-buffer.
  void mark_strokes(const FragmentBuffer& strokes);
  // The face's fragments at the band's unmarked pixels, as above; marks the pixels out of order.
  void fill_face(const PreparedFace& face, const FaceSide* sides);
  bool any_marked() const { return marked_count_ > 0; }
  std::size_t marked_count() const { return marked_count_; }
  // The face's fragments at every marked pixel, into `marked` (its source set by the caller).
  void collect_marked(const PreparedFace& face, const FaceSide* sides,
                      FragmentBuffer& marked) const;
  // Composites every unmarked pixel the faces touched: C = c·P + C·T (the depth plane, if any,
  // the nearest face depth where it is nearer).
  void resolve(Framebuffer& framebuffer, const LinearRgb& color) const;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - band_.y0) * band_width_ + (x - band_.x0);
  }
  void mark(std::size_t p);

  PixelRect band_;
  int band_width_ = 0;
  bool depth_plane_ = false;
  // Per pixel: P and T of the fragments folded in, the key of the nearest of them; the two
  // fragments kept apart (e, α, key; [0] the nearer, key ∞ and e = α = 0 while empty).
  std::vector<float> folded_, transmittance_, folded_key_;
  std::vector<float> kept_e_[2], kept_alpha_[2], kept_key_[2];
  std::vector<std::uint8_t> marked_;
  std::size_t marked_count_ = 0;
  // Per row of the band: the marked pixels' x range, lo > hi when none.
  std::vector<int> marked_lo_, marked_hi_;
};

}  // namespace ndr
