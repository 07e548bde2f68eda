// Sections of polytopes by hyperplanes (geometry/polytope_section.h), against known answers: the
// 4-cube cut at w = 0 is a cube and at right angles to (1, 1, 1, 1) through its centre a regular
// octahedron (through 6 vertices, no edge crossed), a 5-simplex cut parallel to a facet a scaled
// 4-simplex, and random cuts of the 24-cell and the 120-cell polyhedra with V − E + F = 2.
#include <gtest/gtest.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/explicit_mesh.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/geometry/polytope_section.h>
#include <ndrender/geometry/simplex.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>

namespace ndr {
namespace {

// Section vertices are sums of two coordinates of size 1 with weights in [0, 1]: a few ulps of 1.
constexpr double kRoundoff = 1e-14;

WireMesh faced(WireMesh mesh, FacedShape shape) {
  build_polytope_faces(mesh, shape, true);
  return mesh;
}

WireMesh cut(const WireMesh& mesh, const Eigen::VectorXd& normal, double offset) {
  const SectionTables tables = section_tables(mesh);
  SectionScratch scratch;
  WireMesh out;
  polytope_section(mesh, tables, normal.normalized(), offset, scratch, out);
  return out;
}

double edge_length(const WireMesh& m, const Edge& e) {
  return (m.vertices.col(e[0]) - m.vertices.col(e[1])).norm();
}

// Every edge of every face is a section edge, every face a cycle of at least three vertices.
void expect_faces_on_edges(const WireMesh& m) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const Edge& e : m.edges) edges.insert(std::minmax(e[0], e[1]));
  EXPECT_EQ(edges.size(), m.edges.size()) << "an edge is listed twice";
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto p = m.faces[f];
    ASSERT_GE(p.size(), 3u);
    for (std::size_t i = 0; i < p.size(); ++i)
      EXPECT_TRUE(edges.count(std::minmax(p[i], p[(i + 1) % p.size()])))
          << "face " << f << " side " << i << " is not a section edge";
  }
}

TEST(PolytopeSection, FourCubeAtWZeroIsACube) {
  const WireMesh cube = faced(make_hypercube(4), FacedShape::kHypercube);
  const WireMesh s = cut(cube, Eigen::Vector4d(0, 0, 0, 1), 0.0);
  ASSERT_EQ(s.vertices.cols(), 8);
  EXPECT_EQ(s.edges.size(), 12u);
  EXPECT_EQ(s.faces.size(), 6u);
  std::set<std::vector<int>> signs;
  for (Eigen::Index v = 0; v < 8; ++v) {
    std::vector<int> sign;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::abs(s.vertices(i, v)), 0.5, kRoundoff);
      sign.push_back(s.vertices(i, v) > 0);
    }
    EXPECT_NEAR(s.vertices(3, v), 0.0, kRoundoff);
    signs.insert(sign);
  }
  EXPECT_EQ(signs.size(), 8u) << "the eight corners (±½)³";
  for (const Edge& e : s.edges) EXPECT_NEAR(edge_length(s, e), 1.0, kRoundoff);
  for (std::size_t f = 0; f < s.faces.size(); ++f) EXPECT_EQ(s.faces[f].size(), 4u);
  expect_faces_on_edges(s);
}

TEST(PolytopeSection, FourCubeAcrossItsDiagonalIsARegularOctahedron) {
  const WireMesh cube = faced(make_hypercube(4), FacedShape::kHypercube);
  const WireMesh s = cut(cube, Eigen::Vector4d(1, 1, 1, 1), 0.0);
  // The six vertices with two coordinates +½ and two −½, each kept once; no edge crosses.
  ASSERT_EQ(s.vertices.cols(), 6);
  for (Eigen::Index v = 0; v < 6; ++v) {
    EXPECT_NEAR(s.vertices.col(v).sum(), 0.0, kRoundoff);
    EXPECT_NEAR(s.vertices.col(v).norm(), 1.0, kRoundoff);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(std::abs(s.vertices(i, v)), 0.5);
  }
  // Regular octahedron: 12 equal edges joining every pair but the three antipodal ones, and
  // 8 triangles.
  ASSERT_EQ(s.edges.size(), 12u);
  for (const Edge& e : s.edges) {
    EXPECT_NEAR(edge_length(s, e), std::sqrt(2.0), kRoundoff);
    EXPECT_GT((s.vertices.col(e[0]) + s.vertices.col(e[1])).norm(), 0.5) << "antipodes joined";
  }
  ASSERT_EQ(s.faces.size(), 8u);
  for (std::size_t f = 0; f < s.faces.size(); ++f) EXPECT_EQ(s.faces[f].size(), 3u);
  expect_faces_on_edges(s);
}

TEST(PolytopeSection, FiveSimplexParallelToAFacetIsAScaledFourSimplex) {
  const WireMesh simplex = faced(make_simplex(5), FacedShape::kSimplex);
  const Eigen::VectorXd apex = simplex.vertices.col(0);
  const Eigen::VectorXd u = -apex.normalized();  // the outward normal of the facet opposite
  const double facet = u.dot(simplex.vertices.col(1)), top = u.dot(apex);
  ASSERT_NEAR(facet, 0.2, 1e-15);  // the facet's distance from the centre: R/n
  const double lambda = 0.35;      // the section's size relative to the facet
  const WireMesh s = cut(simplex, u, top + lambda * (facet - top));
  ASSERT_EQ(s.vertices.cols(), 5);
  EXPECT_EQ(s.edges.size(), 10u);
  EXPECT_EQ(s.faces.size(), 10u);
  // Each section vertex is apex + λ(v_i − apex), for a distinct facet vertex v_i.
  std::set<int> matched;
  for (Eigen::Index v = 0; v < 5; ++v) {
    for (int i = 1; i <= 5; ++i) {
      const Eigen::VectorXd expected = apex + lambda * (simplex.vertices.col(i) - apex);
      if ((s.vertices.col(v) - expected).norm() < kRoundoff) matched.insert(i);
    }
  }
  EXPECT_EQ(matched.size(), 5u);
  const double facet_edge = (simplex.vertices.col(1) - simplex.vertices.col(2)).norm();
  for (const Edge& e : s.edges) EXPECT_NEAR(edge_length(s, e), lambda * facet_edge, kRoundoff);
  expect_faces_on_edges(s);
}

// Random cuts through an interior point: the section is a convex polyhedron (V − E + F = 2),
// every vertex lies on the hyperplane, and every face is a cycle of section edges.
void expect_random_sections_are_polyhedra(const WireMesh& polytope, const char* name) {
  const unsigned seed = 20240629u;
  std::printf("%s: seed %u\n", name, seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> radius(0.0, 0.4);  // inradii are 0.87 and 0.93
  const SectionTables tables = section_tables(polytope);
  SectionScratch scratch;
  WireMesh s;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::Vector4d u, dir;
    for (int i = 0; i < 4; ++i) u[i] = normal(rng), dir[i] = normal(rng);
    u.normalize();
    const Eigen::Vector4d point = radius(rng) * dir.normalized();
    polytope_section(polytope, tables, u, u.dot(point), scratch, s);
    const long euler =
        s.vertices.cols() - static_cast<long>(s.edges.size()) + static_cast<long>(s.faces.size());
    ASSERT_EQ(euler, 2) << name << " trial " << trial << ": V " << s.vertices.cols() << ", E "
                        << s.edges.size() << ", F " << s.faces.size();
    for (Eigen::Index v = 0; v < s.vertices.cols(); ++v)
      ASSERT_NEAR(u.dot(s.vertices.col(v)), u.dot(point), kRoundoff) << name << " trial " << trial;
    expect_faces_on_edges(s);
  }
}

TEST(PolytopeSection, RandomCutsOfThe24CellArePolyhedra) {
  expect_random_sections_are_polyhedra(faced(make_24_cell(), FacedShape::kCell24), "24-cell");
}

TEST(PolytopeSection, RandomCutsOfThe120CellArePolyhedra) {
  expect_random_sections_are_polyhedra(faced(make_120_cell(), FacedShape::kCell120), "120-cell");
}

// Cuts through a vertex and an interior point: the vertex is one section vertex (never doubled by
// the edges at it), and the section is still a polyhedron.
TEST(PolytopeSection, CutsThroughAVertexArePolyhedra) {
  const unsigned seed = 7u;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const WireMesh cell = faced(make_24_cell(), FacedShape::kCell24);
  const SectionTables tables = section_tables(cell);
  SectionScratch scratch;
  WireMesh s;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector4d v = cell.vertices.col(trial % cell.vertices.cols());
    Eigen::Vector4d u, point;
    for (int i = 0; i < 4; ++i) u[i] = normal(rng), point[i] = 0.3 * normal(rng);
    point *= 0.3 / std::max(0.3, point.norm());  // inside: the inradius is 0.87
    u -= u.dot(v - point) / (v - point).squaredNorm() * (v - point);  // H holds v and the point
    u.normalize();
    polytope_section(cell, tables, u, u.dot(v), scratch, s);
    int at_v = 0;
    for (Eigen::Index i = 0; i < s.vertices.cols(); ++i)
      at_v += (s.vertices.col(i) - v).norm() < 1e-9;
    ASSERT_EQ(at_v, 1) << "trial " << trial;
    const long euler =
        s.vertices.cols() - static_cast<long>(s.edges.size()) + static_cast<long>(s.faces.size());
    ASSERT_EQ(euler, 2) << "trial " << trial << ": V " << s.vertices.cols() << ", E "
                        << s.edges.size() << ", F " << s.faces.size();
    expect_faces_on_edges(s);
  }
}

TEST(PolytopeSection, ACutThroughAFacetIsThatFacet) {
  // The 4-cube's cell w = +½ lies in the hyperplane: the section is that cube, once.
  const WireMesh cube = faced(make_hypercube(4), FacedShape::kHypercube);
  const WireMesh s = cut(cube, Eigen::Vector4d(0, 0, 0, 1), 0.5);
  EXPECT_EQ(s.vertices.cols(), 8);
  EXPECT_EQ(s.edges.size(), 12u);
  EXPECT_EQ(s.faces.size(), 6u);
  expect_faces_on_edges(s);
}

TEST(PolytopeSection, AMeshWithFacesButNoCellsGivesEdges) {
  // A triangular prism in 3-D, listed by its faces only: cut across its axis, a triangle's sides.
  Eigen::MatrixXd v(3, 6);
  v << 1, -0.5, -0.5, 1, -0.5, -0.5,       //
      0, 0.866, -0.866, 0, 0.866, -0.866,  //
      -1, -1, -1, 1, 1, 1;
  WireMesh prism = make_explicit_mesh(v, {});
  for (const std::vector<std::uint32_t>& f : std::vector<std::vector<std::uint32_t>>{
           {0, 1, 2}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}})
    prism.faces.push_back(f);
  const WireMesh s = cut(prism, Eigen::Vector3d(0, 0, 1), 0.25);
  EXPECT_EQ(s.vertices.cols(), 3);
  EXPECT_EQ(s.edges.size(), 3u);
  EXPECT_EQ(s.faces.size(), 0u);  // no cells: nothing says the triangle is a face
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(s.vertices(2, i), 0.25, kRoundoff);
}

}  // namespace
}  // namespace ndr
