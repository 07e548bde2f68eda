// The generated polytopes: vertex and edge counts, equal edge lengths, centred at the origin with
// circumradius 1, and the vertex numbering the scene format documents (trails name vertices).
#include <gtest/gtest.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/cell600.h>
#include <ndrender/geometry/cross_polytope.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/shortest_edges.h>
#include <ndrender/geometry/simplex.h>

#include <cmath>
#include <set>

namespace ndr {
namespace {

// Coordinates are sums of a few doubles (√n, φ, 1/√2): 1e-12 is a few hundred ulps at radius 1,
// far below any real error (a wrong vertex is off by ≥ 1e-2).
constexpr double kTol = 1e-12;

struct Expected {
  double vertices, edges, edge_length;
  int degree;  // edges at every vertex
};

void expect_regular(const WireMesh& m, const Expected& e) {
  ASSERT_EQ(m.vertices.cols(), static_cast<Eigen::Index>(e.vertices));
  ASSERT_EQ(m.edges.size(), static_cast<std::size_t>(e.edges));
  EXPECT_LT(m.vertices.rowwise().sum().norm() / e.vertices, kTol) << "not centred at the origin";
  for (Eigen::Index v = 0; v < m.vertices.cols(); ++v)
    EXPECT_NEAR(m.vertices.col(v).norm(), 1.0, kTol) << "vertex " << v;
  std::vector<int> degree(static_cast<std::size_t>(m.vertices.cols()), 0);
  std::set<std::pair<std::uint32_t, std::uint32_t>> unique;
  for (const Edge& edge : m.edges) {
    EXPECT_NEAR((m.vertices.col(edge[0]) - m.vertices.col(edge[1])).norm(), e.edge_length, kTol);
    EXPECT_NE(edge[0], edge[1]);
    EXPECT_TRUE(unique.insert(std::minmax(edge[0], edge[1])).second) << "repeated edge";
    ++degree[edge[0]];
    ++degree[edge[1]];
  }
  for (const int d : degree) EXPECT_EQ(d, e.degree);
}

TEST(Hypercube, CountsLengthsAndCentreForManyN) {
  for (int n = 1; n <= 12; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const double v = std::ldexp(1.0, n);
    expect_regular(make_hypercube(n), {v, n * v / 2, 2 / std::sqrt(static_cast<double>(n)), n});
    EXPECT_EQ(hypercube_size(n).vertices, v);
    EXPECT_EQ(hypercube_size(n).edges, n * v / 2);
  }
}

TEST(Hypercube, VertexBitsGiveTheSigns) {
  const WireMesh m = make_hypercube(4);
  const double c = 0.5;  // 1/√4
  for (int v = 0; v < 16; ++v)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(m.vertices(k, v), ((v >> k) & 1) ? c : -c);
}

TEST(Hypercube, ChunksOnThreadsGiveTheDocumentedOrder) {
  // 2^16 vertices: four chunks of 2^14 (hypercube.h), filled on two threads.
  const int n = 16;
  const WireMesh one = make_hypercube(n, 1), two = make_hypercube(n, 2);
  EXPECT_EQ(one.vertices, two.vertices);
  ASSERT_EQ(one.edges, two.edges);
  // Vertex by vertex, bit by bit: edge (v, v | 2^k) for every v with bit k clear.
  std::vector<Edge> expected;
  for (std::uint32_t v = 0; v < (1u << n); ++v)
    for (int k = 0; k < n; ++k)
      if (!((v >> k) & 1u)) expected.push_back({v, v | (1u << k)});
  EXPECT_EQ(two.edges, expected);
  const double c = 0.25;  // 1/√16
  for (Eigen::Index v = 0; v < two.vertices.cols(); v += 4099)
    for (int k = 0; k < n; ++k) ASSERT_EQ(two.vertices(k, v), ((v >> k) & 1) ? c : -c);
}

TEST(Hypercube, SizeOfLargeCubesDoesNotOverflow) {
  EXPECT_EQ(hypercube_size(24).edges, 201326592.0);
  EXPECT_EQ(hypercube_size(30).edges, 16106127360.0);
  EXPECT_GT(hypercube_size(64).edges, 5e20);
}

TEST(Simplex, CountsLengthsAndCentreForManyN) {
  for (int n = 1; n <= 12; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    // Regular simplex with circumradius 1: edge² = 2(n+1)/n.
    expect_regular(make_simplex(n), {n + 1.0, (n + 1.0) * n / 2, std::sqrt(2.0 * (n + 1) / n), n});
  }
}

TEST(CrossPolytope, CountsLengthsAndCentreForManyN) {
  for (int n = 2; n <= 12; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    expect_regular(make_cross_polytope(n), {2.0 * n, 2.0 * n * (n - 1), std::sqrt(2.0), 2 * n - 2});
  }
  const WireMesh m = make_cross_polytope(3);
  EXPECT_EQ(m.vertices(1, 2), 1);   // vertex 2k = +e_k
  EXPECT_EQ(m.vertices(1, 3), -1);  // vertex 2k+1 = −e_k
}

TEST(Cell24, Has24VerticesAnd96EqualEdges) { expect_regular(make_24_cell(), {24, 96, 1.0, 8}); }

TEST(Cell600, Has120VerticesAnd720EqualEdges) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  expect_regular(make_600_cell(), {120, 720, 1 / phi, 12});
}

TEST(Cell120, Has600VerticesAnd1200EqualEdges) {
  // The standard coordinates have circumradius 2√2 and edge 2/φ² = 3 − √5; scaled to radius 1 the
  // edge is (3 − √5)/(2√2).
  expect_regular(make_120_cell(), {600, 1200, (3 - std::sqrt(5.0)) / (2 * std::sqrt(2.0)), 4});
}

TEST(ShortestEdges, IgnoresCoincidentVerticesAndLongerPairs) {
  Eigen::MatrixXd v(2, 4);
  v << 0, 1, 0, 0,  //
      0, 0, 2, 0;   // vertex 3 coincides with vertex 0
  const std::vector<Edge> edges = shortest_edges(v);
  ASSERT_EQ(edges.size(), 2u);  // 0-1 and 3-1 (length 1); 0-3 has length 0, 0-2 length 2
  EXPECT_EQ(edges[0], (Edge{0, 1}));
  EXPECT_EQ(edges[1], (Edge{1, 3}));
}

}  // namespace
}  // namespace ndr
