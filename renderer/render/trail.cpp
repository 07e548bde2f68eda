#include "render/trail.h"

#include "core/error.h"
#include "render/view_transform.h"

namespace ndr {

TrailPaths::TrailPaths(const Scene& scene, const ProjectionChain& chain, const Framing& framing)
    : frame_count_(std::max(1, scene.animation.frame_count)) {
  paths_.resize(scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    paths_[o].resize(object.trails.size());
    for (std::size_t t = 0; t < object.trails.size(); ++t) {
      for (std::uint32_t v : object.trails[t].vertices) {
        if (v >= object.mesh.vertices.cols()) {
          throw InputError("object '" + object.name + "': trail vertex " + std::to_string(v) +
                           " does not exist (the mesh has " +
                           std::to_string(object.mesh.vertices.cols()) + " vertices)");
        }
      }
      paths_[o][t].assign(static_cast<std::size_t>(frame_count_) * object.trails[t].vertices.size(),
                          PixelVertex{});
    }
  }
  Eigen::VectorXd view(scene.dim);
  for (int k = 0; k < frame_count_; ++k) {
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const SceneObject& object = scene.objects[o];
      if (object.trails.empty()) continue;
      const AffineMap map = view_from_object(scene, object, k);
      for (std::size_t t = 0; t < object.trails.size(); ++t) {
        const std::vector<std::uint32_t>& vertices = object.trails[t].vertices;
        for (std::size_t slot = 0; slot < vertices.size(); ++slot) {
          view.noalias() = map.linear * object.mesh.vertices.col(vertices[slot]) + map.offset;
          PixelVertex& out = paths_[o][t][slot * frame_count_ + k];
          if (const auto p = chain.project(view)) {
            const Eigen::Vector2d px = framing.pixel_from_image(p->image);
            out = {{px.x(), px.y(), p->depth}, true};
          }
        }
      }
    }
  }
}

PixelVertex TrailPaths::at(int object, int trail, int vertex_slot, int frame) const {
  if (frame < 0 || frame >= frame_count_) return {};
  return paths_[object][trail][static_cast<std::size_t>(vertex_slot) * frame_count_ + frame];
}

}  // namespace ndr
