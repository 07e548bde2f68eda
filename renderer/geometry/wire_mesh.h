#pragma once
// WireMesh: an n-D wireframe — vertices as the columns of an n×V matrix and edges as pairs of
// vertex indices — in the object's own frame, with its 2-faces and 3-faces (cells) where the
// object draws or exports them. Every shape generator in renderer/geometry/ returns one;
// scene/scene.h stores one per object.
//
// Faces and cells are polygon lists in one flat array (PolygonList): face f is the vertex indices
// faces[f], in cyclic order; cell c is the face indices cells[c]. They are empty when the object
// neither draws nor exports them: a 20-cube has 50 million squares, so they are built only when
// asked for and counted by the cost model first.
//
// MeshSize counts a mesh before it is built, in doubles so that sizes far beyond memory (a 64-cube
// has 2⁶⁴ vertices) can still be stated in an error message instead of overflowing.

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace ndr {

using Edge = std::array<std::uint32_t, 2>;

// Polygons of varying size in one flat array: polygon i is index[start[i] .. start[i+1]).
struct PolygonList {
  std::vector<std::uint32_t> start{0};
  std::vector<std::uint32_t> index;

  std::size_t size() const { return start.size() - 1; }
  bool empty() const { return size() == 0; }
  std::span<const std::uint32_t> operator[](std::size_t i) const {
    return {index.data() + start[i], index.data() + start[i + 1]};
  }
  void push_back(std::span<const std::uint32_t> polygon) {
    index.insert(index.end(), polygon.begin(), polygon.end());
    start.push_back(static_cast<std::uint32_t>(index.size()));
  }
};

struct WireMesh {
  Eigen::MatrixXd vertices;  // n×V
  std::vector<Edge> edges;
  PolygonList faces;  // 2-faces: vertex indices in cyclic order (empty: not built)
  PolygonList cells;  // 3-faces: indices into faces (empty: not built)
};

struct MeshSize {
  double vertices = 0;
  double edges = 0;
};

}  // namespace ndr
