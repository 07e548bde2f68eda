#pragma once
// FrameRenderer: one frame of the animation, from the built scene to a finished framebuffer.
//
// Construction prepares what is fixed for the whole animation: the projection chain (eqs. 14-15),
// the framing (one scale and centre for every frame), the trail paths and the stroke profiles.
// render(frame) is then the per-frame pipeline:
//
//   poses at t = frame → view_from_object → image2_from_view → pixel_from_image   (FrameGeometry)
//   → clear to the background → trails → edges and vertex dots, far to near        (rasterize)
//
// Drawing order: objects' trails first (the path lies under the object), then every edge and
// vertex dot of every object in one order, farthest first by depth (edge: the mean of its two
// ends), ties in scene order — so nearer strokes are composited over farther ones. The order
// depends only on the frame, never on threads: frames are reproducible bit for bit.
//
// A FrameRenderer is immutable after construction and shared by all worker threads; each worker
// owns its FrameWorkspace and Framebuffer.

#include <cstdint>
#include <utility>
#include <vector>

#include "render/coverage_profile.h"
#include "render/frame_geometry.h"
#include "render/framebuffer.h"
#include "render/framing.h"
#include "render/projection_chain.h"
#include "render/trail.h"
#include "scene/scene.h"

namespace ndr {

// A worker's per-frame scratch, reused from frame to frame.
struct FrameWorkspace {
  FrameGeometry geometry;
  std::vector<std::pair<float, std::uint32_t>> draw_order;  // (depth key, item), sorted far → near
  std::vector<double> scratch;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const Scene& scene, const FramingOptions& framing_options = {});

  const Scene& scene() const { return scene_; }
  const ProjectionChain& chain() const { return chain_; }
  const Framing& framing() const { return framing_; }
  Rgba background() const;

  // The whole pipeline for one frame. `framebuffer` is (re)allocated to the scene's size if it
  // has another size; `with_depth` asks for its depth plane (the EXR Z channel).
  void render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer, bool with_depth = false) const;

  // The stages, for tests and benchmarks: project, then draw what was projected.
  void project(int frame, FrameWorkspace& workspace) const;
  void rasterize(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer) const;

 private:
  struct ObjectProfiles {
    CoverageProfile edge;
    CoverageProfile vertex;
    std::vector<CoverageProfile> trails;
  };

  void draw_trails(int frame, Framebuffer& framebuffer) const;
  void sort_draw_order(FrameWorkspace& workspace) const;

  const Scene& scene_;
  ProjectionChain chain_;
  Framing framing_;
  TrailPaths trails_;
  std::vector<ObjectProfiles> profiles_;
  std::vector<std::uint32_t> item_offsets_;  // first draw item of each object; items: edges, then vertices
};

}  // namespace ndr
