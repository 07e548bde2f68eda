#pragma once
// FaceOcclusion: which parts of an edge lie behind the faces drawn in front of them, judged per
// segment at the final projection (the hidden-line rule, renderer/math/README.md §9).
//
// A face is the convex polygon the rasteriser fills (face_rasterizer.h: the half-planes of its
// sides, s_i(q) = n_i·q + c_i > 0 inside) with the rasteriser's depth plane
// D(q) = d₀ + d_x·x + d_y·y. A point q(t) = a + t·(b − a) of an edge, at the depth
// z(t) = z_a + t·(z_b − z_a) the stroke is drawn at, is hidden by the face when
//
//   s_i(q(t)) ≥ ε for every side i   (inside the face by ε = kInset px)   and
//   D(q(t)) < z(t) − δ               (the face nearer by more than δ),
//
// δ = FragmentCompositor's stroke bias (2 % of the animation's depth range): the margin by which
// the A-buffer keeps an edge on top of a face at its own depth. Each condition is affine in t,
// so the hidden part of an edge behind one face is one interval of t, found exactly; the hidden
// part behind all faces is the union of these intervals. An edge on a face's boundary (its own
// faces' sides) lies within ε of a side and is never hidden by that face. The same depths as the
// A-buffer's, so "hide" removes what opaque faces would cover anyway, and "dashed" shows it.
//
// Faces are binned by their bounding boxes into square cells of kCell pixels, so an edge is
// tested only against the faces whose boxes share a cell with it.

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/raster/face_rasterizer.h>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace ndr {

class FaceOcclusion {
 public:
  static constexpr double kInset = 0.25;  // pixels
  static constexpr int kCell = 64;        // pixels

  // The frame's prepared faces (their sides in `sides`) in a width × height picture; `bias`: δ.
  void build(std::span<const PreparedFace> faces, std::span<const FaceSide> sides, int width,
             int height, double bias);
  bool empty() const { return faces_.empty(); }

  // The parameter intervals of the segment a–b hidden by some face, sorted and disjoint, in
  // `out` (cleared first).
  void hidden_intervals(const PixelPoint& a, const PixelPoint& b,
                        std::vector<std::pair<double, double>>& out) const;
  // Whether the point p (a vertex dot's centre) is hidden by some face.
  bool hides(const PixelPoint& p) const;

 private:
  // fn(face index) for every face binned in a cell the segment a–b passes through, each once.
  template <class Fn>
  void for_each_candidate(const PixelPoint& a, const PixelPoint& b, Fn&& fn) const;

  std::span<const PreparedFace> faces_;
  std::span<const FaceSide> sides_;
  double bias_ = 0;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<std::uint32_t> cell_start_, cell_faces_;
  mutable std::vector<std::uint32_t> seen_;  // per face: the query that saw it last
  mutable std::uint32_t query_ = 0;
};

}  // namespace ndr
