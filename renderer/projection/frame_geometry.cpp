#include <ndrender/core/huge_pages.h>
#include <ndrender/projection/arc_curve.h>
#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/mesh_projection.h>

#include <algorithm>
#include <optional>
#include <span>

namespace ndr {

namespace {
PixelPoint to_pixels(const Framing& framing, const ProjectedPoint& p) {
  const Eigen::Vector2d px = framing.pixel_from_image(p.image);
  return {px.x(), px.y(), p.depth};
}

// The orthographic chain's map composed with the view map and the framing: pixel x, y, depth.
ImageDepthMap pixel_depth_map(const ImageDepthMap& image, const AffineMap& view,
                              const Framing& framing) {
  ImageDepthMap m{image.linear * view.linear, image.linear * view.offset + image.offset};
  m.linear.row(0) *= framing.scale;
  m.linear.row(1) *= -framing.scale;
  m.offset.x() = 0.5 * framing.width + framing.scale * (m.offset.x() - framing.centre.x());
  m.offset.y() = 0.5 * framing.height - framing.scale * (m.offset.y() - framing.centre.y());
  return m;
}

// Every vertex through `map`, in blocks of kProjectionBlock on up to `threads` threads.
void project_points(const ImageDepthMap& map, const Eigen::MatrixXd& vertices,
                    std::span<const float> fade, int threads, std::vector<PixelVertex>& out) {
  const Eigen::Index count = vertices.cols();
  const std::size_t blocks = projection_blocks(count);
  const int workers = blocks < static_cast<std::size_t>(kParallelProjectionBlocks)
                          ? 1
                          : parallel_workers(blocks, threads);
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> scratch(static_cast<std::size_t>(workers));
  parallel_for(blocks, workers, nullptr, [&](std::size_t b, int worker) {
    const Eigen::Index begin = static_cast<Eigen::Index>(b) * kProjectionBlock;
    const Eigen::Index size = std::min(kProjectionBlock, count - begin);
    Eigen::Matrix<double, 3, Eigen::Dynamic>& p = scratch[static_cast<std::size_t>(worker)];
    p.noalias() = map.linear * vertices.middleCols(begin, size);
    for (Eigen::Index j = 0; j < size; ++j) {
      PixelVertex& v = out[static_cast<std::size_t>(begin + j)];
      v.point = {p(0, j) + map.offset.x(), p(1, j) + map.offset.y(), p(2, j) + map.offset.z()};
      v.visible = fade.empty() || fade[static_cast<std::size_t>(begin + j)] > 0;
    }
  });
}
}  // namespace

void FrameGeometry::compute(const Scene& scene, const ProjectionChain& chain,
                            const Framing& framing, double t, int threads, bool affine_points) {
  objects_.resize(scene.objects.size());
  const std::optional<ImageDepthMap> orthographic =
      affine_points ? chain.orthographic_map() : std::nullopt;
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
    if (orthographic && mesh.edges.empty() && mesh.faces.empty()) {
      project_points(pixel_depth_map(*orthographic, out.drawn.view_from_mesh, framing),
                     mesh.vertices, fade, threads, out.vertices);
      continue;
    }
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
