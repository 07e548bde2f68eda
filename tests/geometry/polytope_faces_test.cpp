// The faces and cells of the generated polytopes (geometry/polytope_faces.h): the counts the
// header states, each face a cycle of mesh edges, planar and convex in its plane; each cell a
// closed surface (every side of its faces in exactly two of them); in 4-D every face in exactly
// two cells and the Euler characteristic V − E + F − C = 0 (Euler–Poincaré for a 4-polytope).
#include <gtest/gtest.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/cell600.h>
#include <ndrender/geometry/cross_polytope.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/geometry/simplex.h>
#include <ndrender/math/eigen_decompositions.h>

#include <cmath>
#include <map>
#include <set>

namespace ndr {
namespace {

// Coordinates are sums of a few doubles at radius 1: 1e-9 is far below any real error (a vertex
// off a face's plane is off by the edge length, ≥ 0.1 here) and far above rounding.
constexpr double kPlaneTol = 1e-9;

using EdgeSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

EdgeSet edge_set(const WireMesh& m) {
  EdgeSet s;
  for (const Edge& e : m.edges) s.insert(std::minmax(e[0], e[1]));
  return s;
}

void expect_faces_are_planar_edge_cycles(const WireMesh& m, std::size_t corners) {
  const EdgeSet edges = edge_set(m);
  std::set<std::vector<std::uint32_t>> unique;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto face = m.faces[f];
    ASSERT_EQ(face.size(), corners) << "face " << f;
    for (std::size_t i = 0; i < face.size(); ++i)
      EXPECT_TRUE(edges.count(std::minmax(face[i], face[(i + 1) % face.size()])))
          << "face " << f << " side " << i << " is not an edge";
    std::vector<std::uint32_t> sorted(face.begin(), face.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_TRUE(unique.insert(sorted).second) << "face " << f << " repeated";
    // Planar: the corners' differences from the first span two dimensions.
    Eigen::MatrixXd d(m.vertices.rows(), static_cast<Eigen::Index>(face.size() - 1));
    for (std::size_t i = 1; i < face.size(); ++i)
      d.col(static_cast<Eigen::Index>(i - 1)) = m.vertices.col(face[i]) - m.vertices.col(face[0]);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(d);
    const auto sv = svd.singularValues();
    EXPECT_GT(sv[1], 0.1) << "face " << f << " degenerate";
    if (sv.size() > 2) {
      EXPECT_LT(sv[2], kPlaneTol) << "face " << f << " not planar";
    }
  }
}

// Each cell: its faces' sides each occur in exactly two of its faces (a closed polyhedron).
void expect_cells_are_closed(const WireMesh& m, std::size_t faces_per_cell) {
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    ASSERT_EQ(m.cells[c].size(), faces_per_cell) << "cell " << c;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> sides;
    for (const std::uint32_t f : m.cells[c]) {
      ASSERT_LT(f, m.faces.size());
      const auto face = m.faces[f];
      for (std::size_t i = 0; i < face.size(); ++i)
        ++sides[std::minmax(face[i], face[(i + 1) % face.size()])];
    }
    for (const auto& [side, count] : sides) EXPECT_EQ(count, 2) << "cell " << c;
  }
}

void expect_4d_cell_complex(const WireMesh& m) {
  std::vector<int> cells_of_face(m.faces.size(), 0);
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    for (const std::uint32_t f : m.cells[c]) ++cells_of_face[f];
  for (std::size_t f = 0; f < cells_of_face.size(); ++f)
    EXPECT_EQ(cells_of_face[f], 2) << "face " << f;
  const double euler = static_cast<double>(m.vertices.cols()) -
                       static_cast<double>(m.edges.size()) + static_cast<double>(m.faces.size()) -
                       static_cast<double>(m.cells.size());
  EXPECT_EQ(euler, 0);
}

void check(WireMesh m, FacedShape shape, std::size_t corners, std::size_t faces_per_cell) {
  const int n = static_cast<int>(m.vertices.rows());
  const FaceSize size = face_size(shape, n);
  build_polytope_faces(m, shape, false);
  EXPECT_EQ(static_cast<double>(m.faces.size()), size.faces);
  EXPECT_TRUE(m.cells.empty());
  build_polytope_faces(m, shape, true);
  ASSERT_EQ(static_cast<double>(m.faces.size()), size.faces);
  ASSERT_EQ(static_cast<double>(m.faces.index.size()), size.face_corners);
  ASSERT_EQ(static_cast<double>(m.cells.size()), size.cells);
  ASSERT_EQ(static_cast<double>(m.cells.index.size()), size.cell_faces);
  expect_faces_are_planar_edge_cycles(m, corners);
  expect_cells_are_closed(m, faces_per_cell);
  if (n == 4) expect_4d_cell_complex(m);
}

TEST(PolytopeFaces, HypercubeSquaresAndCubes) {
  for (int n = 2; n <= 8; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    check(make_hypercube(n), FacedShape::kHypercube, 4, 6);
  }
  EXPECT_EQ(face_size(FacedShape::kHypercube, 4).faces, 24);
  EXPECT_EQ(face_size(FacedShape::kHypercube, 4).cells, 8);
  EXPECT_EQ(face_size(FacedShape::kHypercube, 8).faces, 1792);  // C(8,2)·2⁶
  EXPECT_EQ(face_size(FacedShape::kHypercube, 20).faces, 190.0 * (1 << 18));
}

TEST(PolytopeFaces, HypercubeSquaresAreInTheDocumentedOrder) {
  WireMesh m = make_hypercube(3);
  build_polytope_faces(m, FacedShape::kHypercube, false);
  // Pair (0, 1): bases 0 and 4; pair (0, 2): bases 0 and 2; pair (1, 2): bases 0 and 1.
  const std::vector<std::uint32_t> expected = {0, 1, 3, 2, 4, 5, 7, 6, 0, 1, 5, 4,
                                               2, 3, 7, 6, 0, 2, 6, 4, 1, 3, 7, 5};
  EXPECT_EQ(m.faces.index, expected);
}

TEST(PolytopeFaces, SimplexAndCrossPolytopeTriangles) {
  for (int n = 3; n <= 7; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    check(make_simplex(n), FacedShape::kSimplex, 3, 4);
    check(make_cross_polytope(n), FacedShape::kCrossPolytope, 3, n == 3 ? 8 : 4);
  }
  EXPECT_EQ(face_size(FacedShape::kSimplex, 5).faces, 20);        // C(6, 3)
  EXPECT_EQ(face_size(FacedShape::kCrossPolytope, 4).faces, 32);  // 8·C(4, 3)
  EXPECT_EQ(face_size(FacedShape::kCrossPolytope, 4).cells, 16);  // the 16-cell
  WireMesh square = make_cross_polytope(2);
  build_polytope_faces(square, FacedShape::kCrossPolytope, true);
  expect_faces_are_planar_edge_cycles(square, 4);
}

TEST(PolytopeFaces, RegularFourPolytopes) {
  {
    SCOPED_TRACE("24-cell");
    check(make_24_cell(), FacedShape::kCell24, 3, 8);
  }
  {
    SCOPED_TRACE("600-cell");
    check(make_600_cell(), FacedShape::kCell600, 3, 4);
  }
  {
    SCOPED_TRACE("120-cell");
    check(make_120_cell(), FacedShape::kCell120, 5, 12);
  }
  // Scale does not matter (the cells are found from the coordinates).
  WireMesh big = make_24_cell();
  big.vertices *= 1000;
  build_polytope_faces(big, FacedShape::kCell24, true);
  EXPECT_EQ(big.cells.size(), 24u);
}

}  // namespace
}  // namespace ndr
