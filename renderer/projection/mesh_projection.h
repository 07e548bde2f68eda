#pragma once
// project_vertices: every vertex v of a mesh through image2_from_view ∘ view_from_object,
//   image(v) = chain(A·v + c)   (view_transform.h, projection_chain.h),
// in blocks of columns, so the view-space coordinates never exist for the whole mesh at once:
// a 20-cube's million vertices cost one block (n × kBlock doubles) of scratch.
//
// project_vertex_blocks runs the blocks on several threads (project_vertices: on this one, in
// order). Each block is projected the same way wherever it runs (the same columns through the
// same product and the same chain), so every point is the same bit for bit whatever the thread
// count.

#include <ndrender/core/parallel_for.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <optional>
#include <span>
#include <vector>

namespace ndr {

// The vertices per block: the product's columns at once.
inline constexpr Eigen::Index kProjectionBlock = 1024;
// Below this many blocks the loop stays on the calling thread: starting a thread costs more.
inline constexpr Eigen::Index kParallelProjectionBlocks = 16;

// The number of blocks of a mesh of `count` vertices.
inline std::size_t projection_blocks(Eigen::Index count) {
  return static_cast<std::size_t>((count + kProjectionBlock - 1) / kProjectionBlock);
}

// fn(block, vertex_index, const std::optional<ProjectedPoint>&) for each vertex: block b is the
// vertices b·kProjectionBlock … (b + 1)·kProjectionBlock − 1, in order on one thread; blocks run
// on up to `threads` threads (≤ 0: every core) in any order. `block` lets the caller keep one
// result per block and combine them in block order, so that reductions do not depend on threads.
// Once `stop` (if given) is true, no block starts.
template <class Fn>
void project_vertex_blocks(const ProjectionChain& chain, const AffineMap& view_from_object,
                           const Eigen::MatrixXd& vertices, int threads, Fn&& fn,
                           const std::atomic<bool>* stop = nullptr) {
  const Eigen::Index count = vertices.cols();
  const std::size_t blocks = projection_blocks(count);
  const int workers = blocks < static_cast<std::size_t>(kParallelProjectionBlocks)
                          ? 1
                          : parallel_workers(blocks, threads);
  struct Scratch {
    Eigen::MatrixXd view, rows;
    std::vector<std::optional<ProjectedPoint>> points;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(workers));
  parallel_for(blocks, workers, stop, [&](std::size_t b, int worker) {
    const Eigen::Index begin = static_cast<Eigen::Index>(b) * kProjectionBlock;
    const Eigen::Index size = std::min(kProjectionBlock, count - begin);
    Scratch& own = scratch[static_cast<std::size_t>(worker)];
    Eigen::MatrixXd& view = own.view;
    // Scratch of min(kProjectionBlock, count) columns for every block: each block's product is
    // then computed in a matrix of one shape, whichever thread runs it.
    if (view.size() == 0) view.resize(vertices.rows(), std::min(kProjectionBlock, count));
    auto block = view.leftCols(size);
    block.noalias() = view_from_object.linear * vertices.middleCols(begin, size);
    block.colwise() += view_from_object.offset;
    own.points.resize(static_cast<std::size_t>(size));
    chain.project_columns(block, own.rows, own.points);
    for (Eigen::Index j = 0; j < size; ++j)
      fn(b, begin + j, own.points[static_cast<std::size_t>(j)]);
  });
}

// fn(vertex_index, const std::optional<ProjectedPoint>&) for each vertex in order, on this
// thread (project_vertex_blocks on one).
template <class Fn>
void project_vertices(const ProjectionChain& chain, const AffineMap& view_from_object,
                      const Eigen::MatrixXd& vertices, Fn&& fn) {
  project_vertex_blocks(chain, view_from_object, vertices, 1,
                        [&](std::size_t, Eigen::Index vertex,
                            const std::optional<ProjectedPoint>& p) { fn(vertex, p); });
}

}  // namespace ndr
