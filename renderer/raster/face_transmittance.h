#pragma once
// FaceTransmittance: the A-buffer's exact fast path for faces of one straight colour.
// fragment_buffer.h stores and sorts every fragment; when every face of the scene has the same
// straight (not premultiplied) colour c, the order does not matter and nothing need be stored.
//
// Maths (renderer/math/README.md §8). Write the premultiplied colour of a pixel with the alpha
// channel as a fourth component, and c̄ = (c_r, c_g, c_b, 1). A fragment of opacity αᵢ (the face's
// α × coverage, which may differ from fragment to fragment) is c̄·αᵢ premultiplied, and "over"
// (framebuffer.h) puts it on the pixel C as
//   C ← c̄·αᵢ + (1 − αᵢ)·C,   that is   C − c̄ ← (1 − αᵢ)·(C − c̄).
// So after fragments 1..n in any order, C_n − c̄ = Πᵢ(1 − αᵢ)·(C_0 − c̄):
//   C_n = c̄·(1 − T) + C_0·T,   T = Πᵢ (1 − αᵢ)   (the transmittance),
// and a product does not depend on the order of its factors. Each pixel keeps T (a float, 1 at
// the start), each fragment multiplies it by (1 − αᵢ), and the pixel is composited once.
//
// Float error against the A-buffer, per channel, for n fragments at a pixel (u = 2⁻²⁴, channels
// in [0, 1], first order in u): the A-buffer's fragment colours are c·αᵢ rounded twice (2u
// relative) and each of its n "over" steps rounds 1 − α, a product and a sum (3u, damped by the
// later factors, which are ≤ 1): ≤ 5n·u. Here each factor 1 − αᵢ and each product round once
// (T to within 2n·u relative) and the final c̄·(1 − T) + C_0·T rounds four times: ≤ (2n + 4)·u.
// The two differ by at most (7n + 4)·u: 1.1·10⁻⁵ for n = 25 layers, 2.5·10⁻⁵ for n = 60, far
// below the 1/255 of an 8-bit frame. Both use the same αᵢ, bit for bit (face_sample). T ≥ 0
// always; after very many layers it may become subnormal (slower, not less exact).
//
// When it is taken: FrameRasterizer asks one_face_color(scene) once, at construction. A depth cue
// that only fades (kFade: α·(1 − k·f), the colour unchanged) keeps one straight colour; kHue
// changes it and falls back, as do faces of several colours. In a band drawn this way, the pixels
// where any stroke (edge or vertex dot, in other colours and composited with the faces by depth)
// has a fragment stay with the A-buffer: mark_strokes() marks them, and fill_face() adds the
// faces' fragments there to the FragmentBuffer instead of to T. Every other pixel of the band
// holds faces only, so T gives it the A-buffer's picture within the bound above.

#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace ndr {

// The one straight colour every drawn face of the scene has at every depth, or nullopt: faces in
// several colours (face_color, face_colors, between objects), or a depth cue that changes a
// face's colour (kHue with strength > 0 and depth_color ≠ the face's colour). Objects whose faces
// are not drawn (face_opacity ≤ 0 or no faces) do not count. Lit faces (face_shading) have a
// colour per face, or per pixel: none.
std::optional<LinearRgb> one_face_color(const Scene& scene);

class FaceTransmittance {
 public:
  // Starts a band (inside the framebuffer): T = 1 and no pixel marked; `depth_plane`: also keep
  // each pixel's nearest face depth.
  void begin(const PixelRect& band, bool depth_plane);
  const PixelRect& band() const { return band_; }

  // Marks the pixels of the band where `strokes` holds a fragment: they stay with the A-buffer.
  void mark_strokes(const FragmentBuffer& strokes);

  // The face's pixels in the band: T × (1 − α) where unmarked, a fragment into `marked` (the
  // band's FragmentBuffer, with the face's source set) where marked.
  void fill_face(const PreparedFace& face, const FaceSide* sides, FragmentBuffer& marked);

  // Composites every unmarked pixel the faces touched: C = c̄·(1 − T) + C·T, c̄ = (color, 1);
  // the depth plane (if any) gets the nearest face depth where it is nearer.
  void resolve(Framebuffer& framebuffer, const LinearRgb& color) const;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - band_.y0) * band_width_ + (x - band_.x0);
  }

  PixelRect band_;
  int band_width_ = 0;
  bool depth_plane_ = false;
  std::vector<float> transmittance_, nearest_;
  std::vector<std::uint8_t> marked_;
  // The same marks as bits, words_per_row_ 64-bit words a row: a run finds its marked pixels
  // without looking at every one.
  std::vector<std::uint64_t> marked_bits_;
  std::size_t words_per_row_ = 0;
  // Per row of the band: the marked pixels' x range, and the x range the faces reached (resolve
  // composites only there); lo > hi when none.
  std::vector<int> marked_lo_, marked_hi_, touched_lo_, touched_hi_;
};

}  // namespace ndr
