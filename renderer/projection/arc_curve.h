#pragma once
// ArcCurve: the image of an edge under a stereographic camera (projection_chain.h), which is the
// image of a great-circle arc, drawn as a run of short strokes within a tolerance of the true
// curve (maths notes §14).
//
// The edge a–b (view space, neither end at the origin, the segment not through it) is taken onto
// the unit sphere radially: p(s) = (a + s(b − a)) / |a + s(b − a)|, s ∈ [0, 1], which is the
// shorter great-circle arc from a/|a| to b/|b| (the segment and the origin span a plane, which
// meets the sphere in a great circle). Its image P(s) = pixel(chain(p(s))) is a circle's image
// after the stereographic step and a conic's after the perspective steps: smooth, without
// inflections. The run is made by bisection in s: a piece [s₀, s₁] is kept as the chord
// P(s₀)–P(s₁) when the middle image P((s₀ + s₁)/2) is within `split` of the chord's midpoint
// (which bounds the middle's distance from the chord and its offset along it), else it is
// halved, to at most 2^max_depth pieces. For a piece of a circle of radius R ≥ 1 px the chord
// then stays within split + split²/(2R) of the curve: with split = 0.2 px, within 0.22 px, under
// the 0.25 px the tests ask (tests/projection/arc_curve_test.cpp samples each piece).
//
// A point near the pole (behind the stereographic eye) has no image: a piece with such an end is
// halved to the depth limit and dropped, so the run stops within 2^−max_depth of the gap.

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>

#include <Eigen/Dense>
#include <vector>

namespace ndr {

struct ArcOptions {
  double split_px = 0.2;  // see above: the curve is then within 0.25 px of the strokes
  int max_depth = 8;      // at most 256 pieces an edge
};

// The pieces of the image of the edge a–b, in order from a, appended to `out`. `scratch` holds
// dim() values (reused).
void arc_pieces(const ProjectionChain& chain, const Framing& framing,
                const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& b, const ArcOptions& options,
                std::vector<double>& scratch, std::vector<PixelSegment>& out);

// The image of p(s) for the edge a–b, in pixels (nullopt: behind an eye, or at the origin).
std::optional<PixelPoint> arc_point(const ProjectionChain& chain, const Framing& framing,
                                    const Eigen::Ref<const Eigen::VectorXd>& a,
                                    const Eigen::Ref<const Eigen::VectorXd>& b, double s,
                                    std::vector<double>& scratch);

}  // namespace ndr
