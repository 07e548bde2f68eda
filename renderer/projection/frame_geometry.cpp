#include <ndrender/core/huge_pages.h>
#include <ndrender/projection/arc_curve.h>
#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/mesh_projection.h>

#include <algorithm>

namespace ndr {

namespace {
PixelPoint to_pixels(const Framing& framing, const ProjectedPoint& p) {
  const Eigen::Vector2d px = framing.pixel_from_image(p.image);
  return {px.x(), px.y(), p.depth};
}
}  // namespace

void FrameGeometry::compute(const Scene& scene, const ProjectionChain& chain,
                            const Framing& framing, double t, int threads) {
  objects_.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    ObjectGeometry& out = objects_[i];
    compute_drawn_mesh(scene, object, t, out.drawn);
    const WireMesh& mesh = *out.drawn.mesh;
    const std::size_t count = static_cast<std::size_t>(mesh.vertices.cols());
    if (count > out.vertices.capacity()) {  // a fresh block: huge pages before resize zeroes it
      std::vector<PixelVertex>().swap(out.vertices);
      out.vertices.reserve(count);
      advise_huge_pages(out.vertices.data(), sizeof(PixelVertex) * count);
      touch_pages(out.vertices.data(), sizeof(PixelVertex) * count, threads);
    }
    out.vertices.resize(count);
    // Each vertex is written by the thread projecting its block.
    const std::vector<float>& fade = out.drawn.fade;
    project_vertex_blocks(chain, out.drawn.view_from_mesh, mesh.vertices, threads,
                          [&](std::size_t, Eigen::Index j, const std::optional<ProjectedPoint>& p) {
                            PixelVertex& v = out.vertices[static_cast<std::size_t>(j)];
                            v.visible = p.has_value() &&
                                        (fade.empty() || fade[static_cast<std::size_t>(j)] > 0);
                            if (p) v.point = to_pixels(framing, *p);
                          });
  }
}

void FrameGeometry::face(const Scene& scene, const ProjectionChain& chain, const Framing& framing,
                         int object, std::size_t face, std::vector<double>& scratch,
                         std::vector<double>& view, std::vector<ProjectedPoint>& image,
                         std::vector<PixelPoint>& out) const {
  out.clear();
  (void)scene;
  const WireMesh& mesh = this->mesh(object);
  const auto corners = mesh.faces[face];
  const auto& vertices = objects_[object].vertices;
  const bool all_visible = std::all_of(corners.begin(), corners.end(),
                                       [&](std::uint32_t v) { return vertices[v].visible; });
  if (chain.stereographic()) {
    if (all_visible) curved_face(chain, framing, object, face, scratch, out);
    return;
  }
  if (all_visible) {
    for (const std::uint32_t v : corners) out.push_back(vertices[v].point);
    return;
  }
  const AffineMap& map = objects_[object].drawn.view_from_mesh;
  const Eigen::Index n = mesh.vertices.rows();
  view.resize(corners.size() * static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Eigen::Map<Eigen::VectorXd> y(view.data() + i * n, n);
    y.noalias() = map.linear * mesh.vertices.col(corners[i]) + map.offset;
  }
  chain.project_polygon(view, corners.size(), scratch, image);
  for (const ProjectedPoint& p : image) out.push_back(to_pixels(framing, p));
}

void FrameGeometry::curved_face(const ProjectionChain& chain, const Framing& framing, int object,
                                std::size_t face, std::vector<double>& scratch,
                                std::vector<PixelPoint>& out) const {
  const WireMesh& mesh = this->mesh(object);
  const auto corners = mesh.faces[face];
  const AffineMap& map = objects_[object].drawn.view_from_mesh;
  const std::size_t k = corners.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::VectorXd a = map.linear * mesh.vertices.col(corners[i]) + map.offset;
    const Eigen::VectorXd b = map.linear * mesh.vertices.col(corners[(i + 1) % k]) + map.offset;
    face_pieces_.clear();
    arc_pieces(chain, framing, a, b, ArcOptions{}, scratch, face_pieces_);
    // A side with a gap (near the stereographic pole) leaves no closed boundary.
    for (std::size_t p = 1; p < face_pieces_.size(); ++p)
      if (face_pieces_[p].a.x != face_pieces_[p - 1].b.x ||
          face_pieces_[p].a.y != face_pieces_[p - 1].b.y) {
        out.clear();
        return;
      }
    for (const PixelSegment& piece : face_pieces_) out.push_back(piece.a);
  }
}

std::optional<PixelSegment> FrameGeometry::clip_edge(const WireMesh& mesh,
                                                     const ProjectionChain& chain,
                                                     const Framing& framing, int object,
                                                     std::uint32_t a, std::uint32_t b,
                                                     std::vector<double>& scratch) const {
  const AffineMap& map = objects_[object].drawn.view_from_mesh;
  const Eigen::Index n = mesh.vertices.rows();
  scratch.resize(4 * static_cast<std::size_t>(n));
  Eigen::Map<Eigen::VectorXd> va(scratch.data(), n), vb(scratch.data() + n, n);
  va.noalias() = map.linear * mesh.vertices.col(a) + map.offset;
  vb.noalias() = map.linear * mesh.vertices.col(b) + map.offset;
  const auto segment = chain.project_segment(std::span<const double>(scratch.data(), n),
                                             std::span<const double>(scratch.data() + n, n),
                                             std::span<double>(scratch.data() + 2 * n, 2 * n));
  if (!segment) return std::nullopt;
  return PixelSegment{to_pixels(framing, segment->a), to_pixels(framing, segment->b)};
}

}  // namespace ndr
