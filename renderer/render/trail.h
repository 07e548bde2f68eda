#pragma once
// TrailPaths: where each trail vertex is at every frame of the animation, in pixels (the dots of
// the paper's Fig. 1, which follow one vertex of a 4-cube along its geodesic).
//
// Frame f of a trail shows the vertex's positions at the frames k with
//   max(0, f − length) ≤ k ≤ f  (length 0: from the first frame)  and  k ≡ 0 (mod every),
// so the dots stay where they were as the animation runs instead of crawling along the path.
// The paths are traced once, before any frame is drawn, so frames can be drawn in any order on
// any thread and still show the same trail. Positions behind an eye have no dot.

#include <span>
#include <vector>

#include "render/frame_geometry.h"
#include "render/framing.h"
#include "render/projection_chain.h"
#include "scene/scene.h"

namespace ndr {

class TrailPaths {
 public:
  TrailPaths() = default;
  TrailPaths(const Scene& scene, const ProjectionChain& chain, const Framing& framing);

  // fn(const PixelPoint&) for each dot of trail `trail` of object `object` at frame `frame`,
  // oldest first.
  template <class Fn>
  void for_each_dot(const Scene& scene, int object, int trail, int frame, Fn&& fn) const;

  // The vertex's position at frame k (invisible if behind an eye or k is outside the animation).
  PixelVertex at(int object, int trail, int vertex_slot, int frame) const;

 private:
  int frame_count_ = 0;
  // paths_[object][trail] holds, for each of the trail's vertices in order, frame_count_ entries.
  std::vector<std::vector<std::vector<PixelVertex>>> paths_;
};

template <class Fn>
void TrailPaths::for_each_dot(const Scene& scene, int object, int trail, int frame, Fn&& fn) const {
  const Trail& t = scene.objects[object].trails[trail];
  const int every = std::max(1, t.every);
  const int first = t.length > 0 ? std::max(0, frame - t.length) : 0;
  const int start = (first + every - 1) / every * every;  // the first multiple of `every` ≥ first
  for (std::size_t slot = 0; slot < t.vertices.size(); ++slot) {
    for (int k = start; k <= frame && k < frame_count_; k += every) {
      const PixelVertex v = at(object, trail, static_cast<int>(slot), k);
      if (v.visible) fn(v.point);
    }
  }
}

}  // namespace ndr
