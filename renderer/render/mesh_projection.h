#pragma once
// project_vertices: every vertex v of a mesh through image2_from_view ∘ view_from_object,
//   image(v) = chain(A·v + c)   (view_transform.h, projection_chain.h),
// in blocks of columns, so the view-space coordinates never exist for the whole mesh at once:
// a 20-cube's million vertices cost one block (n × kBlock doubles) of scratch.

#include <Eigen/Dense>
#include <algorithm>
#include <optional>
#include <span>

#include "render/projection_chain.h"
#include "render/view_transform.h"

namespace ndr {

// fn(vertex_index, const std::optional<ProjectedPoint>&) for each vertex in order.
template <class Fn>
void project_vertices(const ProjectionChain& chain, const AffineMap& view_from_object,
                      const Eigen::MatrixXd& vertices, Fn&& fn) {
  constexpr Eigen::Index kBlock = 1024;
  const Eigen::Index count = vertices.cols();
  Eigen::MatrixXd view(vertices.rows(), std::min(kBlock, count));
  for (Eigen::Index begin = 0; begin < count; begin += kBlock) {
    const Eigen::Index size = std::min(kBlock, count - begin);
    auto block = view.leftCols(size);
    block.noalias() = view_from_object.linear * vertices.middleCols(begin, size);
    block.colwise() += view_from_object.offset;
    for (Eigen::Index j = 0; j < size; ++j) {
      const std::optional<ProjectedPoint> p = chain.project_in_place(
          std::span<double>(block.col(j).data(), static_cast<std::size_t>(block.rows())));
      fn(begin + j, p);
    }
  }
}

}  // namespace ndr
