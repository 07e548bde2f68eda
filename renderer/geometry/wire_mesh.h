#pragma once
// WireMesh: an n-D wireframe — vertices as the columns of an n×V matrix and edges as pairs of
// vertex indices — in the object's own frame. Every shape generator in renderer/geometry/ returns
// one; scene/scene.h stores one per object.
//
// MeshSize counts a mesh before it is built, in doubles so that sizes far beyond memory (a 64-cube
// has 2⁶⁴ vertices) can still be stated in an error message instead of overflowing.

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

namespace ndr {

using Edge = std::array<std::uint32_t, 2>;

struct WireMesh {
  Eigen::MatrixXd vertices;  // n×V
  std::vector<Edge> edges;
};

struct MeshSize {
  double vertices = 0;
  double edges = 0;
};

}  // namespace ndr
