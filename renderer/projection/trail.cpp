#include <ndrender/core/error.h>
#include <ndrender/projection/trail.h>
#include <ndrender/projection/view_transform.h>

namespace ndr {

std::vector<int> trail_dot_frames(const Scene& scene, int object, int trail) {
  const Trail& t = scene.objects[object].trails[trail];
  std::vector<int> out;
  for (int k = 0; k < std::max(1, scene.animation.frame_count); k += t.step()) out.push_back(k);
  return out;
}

namespace {

void check_trail_vertices(const SceneObject& object, const Trail& trail) {
  for (std::uint32_t v : trail.vertices) {
    if (v >= object.mesh.vertices.cols()) {
      throw InputError("object '" + object.name + "': trail vertex " + std::to_string(v) +
                       " does not exist (the mesh has " +
                       std::to_string(object.mesh.vertices.cols()) + " vertices)");
    }
  }
}

}  // namespace

TrailPaths::TrailPaths(const Scene& scene, const ProjectionChain& chain, const Framing& framing)
    : frame_count_(std::max(1, scene.animation.frame_count)) {
  paths_.resize(scene.objects.size());
  Eigen::VectorXd view(scene.dim);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    for (std::size_t t = 0; t < object.trails.size(); ++t) {
      check_trail_vertices(object, object.trails[t]);
      const std::vector<std::uint32_t>& vertices = object.trails[t].vertices;
      const std::vector<int> dot_frames =
          trail_dot_frames(scene, static_cast<int>(o), static_cast<int>(t));
      Path& path = paths_[o].emplace_back(
          Path{dot_frames.size(), std::vector<PixelVertex>(dot_frames.size() * vertices.size())});
      for (std::size_t d = 0; d < dot_frames.size(); ++d) {
        const AffineMap map = view_from_object(scene, object, dot_frames[d]);
        for (std::size_t slot = 0; slot < vertices.size(); ++slot) {
          view.noalias() = map.linear * object.mesh.vertices.col(vertices[slot]) + map.offset;
          PixelVertex& out = path.positions[slot * dot_frames.size() + d];
          if (const auto p = chain.project(view)) {
            const Eigen::Vector2d px = framing.pixel_from_image(p->image);
            out = {{px.x(), px.y(), p->depth}, true};
          }
        }
      }
    }
  }
}

const PixelVertex& TrailPaths::at(int object, int trail, std::size_t vertex_slot, int dot) const {
  const Path& path = paths_[object][trail];
  NDR_DCHECK(dot >= 0 && static_cast<std::size_t>(dot) < path.dot_count);
  return path.positions[vertex_slot * path.dot_count + static_cast<std::size_t>(dot)];
}

}  // namespace ndr
