#pragma once
// Framing: where the final 2-D image plane lands in the picture, one choice for the whole
// animation so the picture never jitters from frame to frame.
//
//   pixel_from_image(p) = (W/2 + s·(p_x − c_x),  H/2 − s·(p_y − c_y))      (image y points up)
//
// Pixel (i, j) covers [i, i+1) × [j, j+1); its centre is (i + ½, j + ½). With an explicit scale
// (Camera::scale) the centre c is the image-plane origin, so the projection centre is the
// picture centre. Otherwise fit_framing() fits the bounds of every projected vertex over every
// frame (or an evenly spaced sample of frames when the mesh is huge) into the picture, minus the
// camera's margin and the widest stroke: every perspective step shrinks the image (method.md §3),
// so a fixed scale would lose higher-dimensional objects.
//
// Framing also holds the animation's depth range [depth_near, depth_far] of the visible vertices,
// so depth cueing is the same from frame to frame too.
//
// The views beyond the paper: a Schlegel view (scene.h, SchlegelView) fits its object's chosen
// facet alone, the diagram's outer boundary; a stereographic camera fits each edge's arc middle
// as well as its ends (arc_curve.h), since arcs bulge beyond their ends. A sliced object is
// fitted whole, so its section moves within a still frame.

#include <ndrender/projection/projection_chain.h>
#include <ndrender/scene/scene.h>

#include <Eigen/Dense>

namespace ndr {

struct Framing {
  int width = 0;
  int height = 0;
  double scale = 1;                                  // pixels per image-plane unit
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the image-plane point at the picture centre
  double depth_near = 0;
  double depth_far = 0;

  Eigen::Vector2d pixel_from_image(const Eigen::Vector2d& p) const {
    return {0.5 * width + scale * (p.x() - centre.x()),
            0.5 * height - scale * (p.y() - centre.y())};
  }
  // 0 at the nearest depth of the animation, 1 at the farthest (clamped).
  float depth_fraction(double depth) const;
};

struct FramingOptions {
  // Upper bound on the work of the fit, in multiply-adds (vertices × n² per frame): beyond it the
  // fit uses an evenly spaced sample of frames (always the first and the last).
  double work_budget = 4e9;
  // Threads projecting each sampled frame's vertices (≤ 0: every core). The framing is the same
  // for any count: each block of vertices keeps its own bounds, combined in block order.
  int threads = 0;
};

// The frames the fit looks at: all of them, or an even sample within the work budget.
std::vector<int> framing_sample_frames(const Scene& scene, const FramingOptions& options = {});

Framing fit_framing(const Scene& scene, const ProjectionChain& chain,
                    const FramingOptions& options = {});

// The widest stroke of the scene in pixels (half edge width, vertex or trail dot radius), so the
// fit keeps whole dots inside the picture.
double widest_stroke_px(const Scene& scene);

}  // namespace ndr
