#pragma once
// TrailPaths: where each trail vertex is at every dot frame of the animation, in pixels (the dots
// of the paper's Fig. 1, which follow one vertex of a 4-cube along its geodesic).
//
// Which dots a frame shows is Trail::shows() (scene.h): frame f shows the dots of the frames k
// with max(0, f − length) ≤ k ≤ f and k ≡ 0 (mod every), so the dots stay where they were as the
// animation runs instead of crawling along the path. The paths are traced once, at the dot frames
// only, before any frame is drawn, so frames can be drawn in any order on any thread and still
// show the same trail. Positions behind an eye have no dot.

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/scene/scene.h>

#include <vector>

namespace ndr {

// The dot frames of trail `trail` of `object`: every k ∈ [0, frame_count) with k ≡ 0 (mod every),
// the frames whose dot some frame of the animation shows.
std::vector<int> trail_dot_frames(const Scene& scene, int object, int trail);

class TrailPaths {
 public:
  TrailPaths() = default;
  TrailPaths(const Scene& scene, const ProjectionChain& chain, const Framing& framing);

  // fn(const PixelPoint&) for each dot of trail `trail` of object `object` at frame `frame`,
  // oldest first.
  template <class Fn>
  void for_each_dot(const Scene& scene, int object, int trail, int frame, Fn&& fn) const;

 private:
  // The vertex's position at the dot-th dot frame, k = dot·every (invisible if behind an eye).
  const PixelVertex& at(int object, int trail, std::size_t vertex_slot, int dot) const;

  struct Path {
    std::size_t dot_count = 0;  // trail_dot_frames().size()
    // For each of the trail's vertices in order, one entry per dot frame.
    std::vector<PixelVertex> positions;
  };
  int frame_count_ = 0;
  std::vector<std::vector<Path>> paths_;  // paths_[object][trail]
};

template <class Fn>
void TrailPaths::for_each_dot(const Scene& scene, int object, int trail, int frame, Fn&& fn) const {
  const Trail& t = scene.objects[object].trails[trail];
  for (std::size_t slot = 0; slot < t.vertices.size(); ++slot) {
    for (int k = t.oldest_shown(frame); k <= frame && k < frame_count_; k += t.step()) {
      const PixelVertex& v = at(object, trail, slot, k / t.step());
      if (v.visible) fn(v.point);
    }
  }
}

}  // namespace ndr
