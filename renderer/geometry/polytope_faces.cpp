#include <ndrender/core/error.h>
#include <ndrender/geometry/polytope_faces.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <unordered_map>

namespace ndr {
namespace {

double binomial(double n, int k) {
  if (k < 0 || n < k) return 0;
  double c = 1;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return std::round(c);
}

using Adjacency = std::vector<std::vector<std::uint32_t>>;  // sorted neighbour lists

Adjacency adjacency(const WireMesh& mesh) {
  Adjacency adj(static_cast<std::size_t>(mesh.vertices.cols()));
  for (const Edge& e : mesh.edges) {
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  for (auto& list : adj) std::sort(list.begin(), list.end());
  return adj;
}

bool adjacent(const Adjacency& adj, std::uint32_t a, std::uint32_t b) {
  return std::binary_search(adj[a].begin(), adj[a].end(), b);
}

// ---- hypercube: squares and cubes by bits ----------------------------------------------------
// v without the bits in `removed` (ascending), the higher bits shifted down: the index of a base
// vertex among those with these bits clear.
std::uint64_t compress(std::uint64_t v, std::initializer_list<int> removed) {
  std::uint64_t out = 0;
  int shift = 0;
  int last = 0;
  for (const int bit : removed) {
    const std::uint64_t part = (v >> last) & ((std::uint64_t{1} << (bit - last)) - 1);
    out |= part << shift;
    shift += bit - last;
    last = bit + 1;
  }
  return out | ((v >> last) << shift);
}

// The pair (i, j), i < j, in lexicographic order among the C(n, 2) pairs.
std::uint64_t pair_index(int n, int i, int j) {
  return static_cast<std::uint64_t>(i) * (2 * n - i - 1) / 2 + (j - i - 1);
}

void hypercube_faces(WireMesh& mesh, bool cells) {
  const int n = static_cast<int>(mesh.vertices.rows());
  const std::uint64_t count = std::uint64_t{1} << n;
  const auto bit = [](int k) { return std::uint64_t{1} << k; };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (std::uint64_t v = 0; v < count; ++v) {
        if (v & (bit(i) | bit(j))) continue;
        const std::uint32_t square[4] = {static_cast<std::uint32_t>(v),
                                         static_cast<std::uint32_t>(v | bit(i)),
                                         static_cast<std::uint32_t>(v | bit(i) | bit(j)),
                                         static_cast<std::uint32_t>(v | bit(j))};
        mesh.faces.push_back(square);
      }
  if (!cells || n < 3) return;
  const std::uint64_t per_pair = count >> 2;
  const auto face = [&](int i, int j, std::uint64_t v) {
    return static_cast<std::uint32_t>(pair_index(n, i, j) * per_pair + compress(v, {i, j}));
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        for (std::uint64_t v = 0; v < count; ++v) {
          if (v & (bit(i) | bit(j) | bit(k))) continue;
          const std::uint32_t cube[6] = {face(i, j, v), face(i, j, v | bit(k)),
                                         face(i, k, v), face(i, k, v | bit(j)),
                                         face(j, k, v), face(j, k, v | bit(i))};
          mesh.cells.push_back(cube);
        }
}

// ---- simplicial shapes: cliques of the edge graph ----------------------------------------------
std::uint64_t triple_key(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return (std::uint64_t{a} << 42) | (std::uint64_t{b} << 21) | c;  // a < b < c < 2²¹
}

void clique_triangles(WireMesh& mesh, const Adjacency& adj) {
  std::vector<Edge> edges = mesh.edges;
  for (Edge& e : edges)
    if (e[0] > e[1]) std::swap(e[0], e[1]);
  std::sort(edges.begin(), edges.end());
  for (const Edge& e : edges)
    for (const std::uint32_t c : adj[e[1]])
      if (c > e[1] && adjacent(adj, e[0], c)) {
        const std::uint32_t triangle[3] = {e[0], e[1], c};
        mesh.faces.push_back(triangle);
      }
}

// The tetrahedra (4-cliques) over the triangles that clique_triangles() listed.
void clique_tetrahedra(WireMesh& mesh, const Adjacency& adj) {
  NDR_DCHECK(mesh.vertices.cols() < (1 << 21));
  std::unordered_map<std::uint64_t, std::uint32_t> face_of;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto t = mesh.faces[f];
    face_of.emplace(triple_key(t[0], t[1], t[2]), static_cast<std::uint32_t>(f));
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto t = mesh.faces[f];
    const std::uint32_t a = t[0], b = t[1], c = t[2];
    for (const std::uint32_t d : adj[c])
      if (d > c && adjacent(adj, a, d) && adjacent(adj, b, d)) {
        const std::uint32_t tetrahedron[4] = {
            static_cast<std::uint32_t>(f), face_of.at(triple_key(a, b, d)),
            face_of.at(triple_key(a, c, d)), face_of.at(triple_key(b, c, d))};
        mesh.cells.push_back(tetrahedron);
      }
  }
}

// ---- 120-cell: the pentagon through each pair of edges at a vertex ---------------------------
void pentagons(WireMesh& mesh, const Adjacency& adj) {
  const auto vertices = static_cast<std::uint32_t>(adj.size());
  for (std::uint32_t v = 0; v < vertices; ++v)
    for (const std::uint32_t a : adj[v])
      for (const std::uint32_t b : adj[v]) {
        if (!(a < b) || a < v || b < v) continue;  // each cycle once: from its smallest vertex
        for (const std::uint32_t x : adj[a]) {
          if (x == v || x < v) continue;
          for (const std::uint32_t y : adj[b])
            if (y != v && y > v && y != x && adjacent(adj, x, y)) {
              const std::uint32_t pentagon[5] = {v, a, x, y, b};
              mesh.faces.push_back(pentagon);
            }
        }
      }
}

// ---- cells of a convex 4-polytope as supporting hyperplanes ------------------------------------
// The unit normal of the 3-flat through p and p + a, p + b, p + c in 4-D (the generalised cross
// product: cofactors of the 3×4 matrix of a, b, c); zero when they are dependent.
Eigen::Vector4d flat_normal(const Eigen::Vector4d& a, const Eigen::Vector4d& b,
                            const Eigen::Vector4d& c) {
  Eigen::Vector4d normal;
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix3d m;
    for (int col = 0, k = 0; k < 4; ++k) {
      if (k == i) continue;
      m.col(col++) = Eigen::Vector3d(a[k], b[k], c[k]);
    }
    normal[i] = ((i % 2) ? -1 : 1) * m.determinant();
  }
  const double length = normal.norm();
  return length > 0 ? Eigen::Vector4d(normal / length) : Eigen::Vector4d::Zero();
}

void hyperplane_cells(WireMesh& mesh) {
  NDR_DCHECK(mesh.vertices.rows() == 4);
  const Eigen::MatrixXd& x = mesh.vertices;
  const double radius = x.colwise().norm().maxCoeff();
  const double tolerance = 1e-9 * radius;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> faces_at_edge;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto face = mesh.faces[f];
    for (std::size_t i = 0; i < face.size(); ++i)
      faces_at_edge[std::minmax(face[i], face[(i + 1) % face.size()])].push_back(
          static_cast<std::uint32_t>(f));
  }
  std::vector<Eigen::Vector4d> normals;
  std::vector<double> offsets;
  const auto point = [&](std::uint32_t v) -> Eigen::Vector4d { return x.col(v); };
  for (const auto& [edge, faces] : faces_at_edge)
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (std::size_t j = i + 1; j < faces.size(); ++j) {
        const auto f = mesh.faces[faces[i]];
        const auto g = mesh.faces[faces[j]];
        // A vertex of g off f's plane: any of g's not on the shared edge.
        std::uint32_t apex = g[0];
        for (const std::uint32_t v : g)
          if (v != edge.first && v != edge.second) apex = v;
        const Eigen::Vector4d p = point(f[0]);
        Eigen::Vector4d normal = flat_normal(point(f[1]) - p, point(f[2]) - p, point(apex) - p);
        if (normal.isZero()) continue;
        double offset = normal.dot(p);
        if (offset < 0) {
          normal = -normal;
          offset = -offset;
        }
        if (((normal.transpose() * x).array() > offset + tolerance).any()) continue;
        const bool known = std::any_of(normals.begin(), normals.end(),
                                       [&](const auto& m) { return m.dot(normal) > 1 - 1e-9; });
        if (known) continue;
        normals.push_back(normal);
        offsets.push_back(offset);
      }
  for (std::size_t c = 0; c < normals.size(); ++c) {
    std::vector<std::uint32_t> cell;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const auto face = mesh.faces[f];
      const bool inside = std::all_of(face.begin(), face.end(), [&](std::uint32_t v) {
        return std::abs(normals[c].dot(point(v)) - offsets[c]) <= tolerance;
      });
      if (inside) cell.push_back(static_cast<std::uint32_t>(f));
    }
    mesh.cells.push_back(cell);
  }
}

}  // namespace

FaceSize face_size(FacedShape shape, int n) {
  const auto polygons = [](double faces, int corners, double cells, int faces_per_cell) {
    return FaceSize{faces, faces * corners, cells, cells * faces_per_cell};
  };
  switch (shape) {
    case FacedShape::kNone:
      return {};
    case FacedShape::kHypercube:
      return polygons(binomial(n, 2) * std::ldexp(1.0, n - 2), 4,
                      binomial(n, 3) * std::ldexp(1.0, n - 3), 6);
    case FacedShape::kSimplex:
      return polygons(binomial(n + 1.0, 3), 3, binomial(n + 1.0, 4), 4);
    case FacedShape::kCrossPolytope:
      if (n == 2) return polygons(1, 4, 0, 0);
      if (n == 3) return polygons(8, 3, 1, 8);
      return polygons(8 * binomial(n, 3), 3, 16 * binomial(n, 4), 4);
    case FacedShape::kCell24:
      return polygons(96, 3, 24, 8);
    case FacedShape::kCell120:
      return polygons(720, 5, 120, 12);
    case FacedShape::kCell600:
      return polygons(1200, 3, 600, 4);
  }
  return {};
}

void build_polytope_faces(WireMesh& mesh, FacedShape shape, bool cells) {
  mesh.faces = {};
  mesh.cells = {};
  const int n = static_cast<int>(mesh.vertices.rows());
  if (shape == FacedShape::kHypercube) return hypercube_faces(mesh, cells);
  if (shape == FacedShape::kCrossPolytope && n == 2) {
    const std::uint32_t square[4] = {0, 2, 1, 3};  // +e₀, +e₁, −e₀, −e₁
    mesh.faces.push_back(square);
    return;
  }
  const Adjacency adj = adjacency(mesh);
  if (shape == FacedShape::kCell120)
    pentagons(mesh, adj);
  else if (shape != FacedShape::kNone)
    clique_triangles(mesh, adj);
  if (!cells) return;
  if (shape == FacedShape::kCrossPolytope && n == 3) {
    std::vector<std::uint32_t> all(mesh.faces.size());
    for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<std::uint32_t>(f);
    mesh.cells.push_back(all);
  } else if (shape == FacedShape::kCell24 || shape == FacedShape::kCell120) {
    hyperplane_cells(mesh);
  } else if (shape != FacedShape::kNone) {
    clique_tetrahedra(mesh, adj);
  }
}

}  // namespace ndr
