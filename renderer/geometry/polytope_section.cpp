#include <ndrender/geometry/polytope_section.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace ndr {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

Edge ordered(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// Sorts and removes repeated edges (each stored with its smaller end first).
void unique_edges(std::vector<Edge>& edges) {
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

// The section edges of one face whose boundary meets H in `points` (cyclic order), `face_in_plane`
// when every corner lies on H.
void face_section_edges(const WireMesh& section, const std::vector<std::uint32_t>& points,
                        bool face_in_plane, std::vector<Edge>& out) {
  const std::size_t k = points.size();
  if (face_in_plane) {
    for (std::size_t i = 0; i < k; ++i) out.push_back(ordered(points[i], points[(i + 1) % k]));
    return;
  }
  if (k < 2) return;
  if (k == 2) {
    if (points[0] != points[1]) out.push_back(ordered(points[0], points[1]));
    return;
  }
  // A non-convex face: its points along the line through the two farthest apart, in pairs.
  const auto at = [&](std::uint32_t p) { return section.vertices.col(p); };
  std::size_t far = 1;
  for (std::size_t i = 2; i < k; ++i)
    if ((at(points[i]) - at(points[0])).squaredNorm() >
        (at(points[far]) - at(points[0])).squaredNorm())
      far = i;
  const Eigen::VectorXd direction = at(points[far]) - at(points[0]);
  std::vector<std::pair<double, std::uint32_t>> along;
  for (const std::uint32_t p : points) along.emplace_back(direction.dot(at(p) - at(points[0])), p);
  std::sort(along.begin(), along.end());
  for (std::size_t i = 0; i + 1 < along.size(); i += 2)
    if (along[i].second != along[i + 1].second)
      out.push_back(ordered(along[i].second, along[i + 1].second));
}

// The cycle the edges form, into `cycle`; false unless they are exactly one closed cycle of at
// least three vertices.
bool single_cycle(const std::vector<Edge>& edges, std::vector<std::uint32_t>& cycle) {
  cycle.clear();
  if (edges.size() < 3) return false;
  std::vector<bool> used(edges.size(), false);
  const std::uint32_t start = edges[0][0];
  std::uint32_t at = edges[0][1];
  used[0] = true;
  cycle.push_back(start);
  while (at != start) {
    cycle.push_back(at);
    std::size_t next = edges.size();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (used[e] || (edges[e][0] != at && edges[e][1] != at)) continue;
      if (next != edges.size()) return false;  // a vertex of degree > 2
      next = e;
    }
    if (next == edges.size()) return false;  // an open chain
    used[next] = true;
    at = edges[next][0] == at ? edges[next][1] : edges[next][0];
  }
  return cycle.size() == edges.size();  // every edge on the one cycle
}

}  // namespace

SectionTables section_tables(const WireMesh& mesh) {
  SectionTables t;
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  const auto segment = [&](std::uint32_t a, std::uint32_t b) {
    const Edge e = ordered(a, b);
    const std::uint64_t key = (std::uint64_t{e[0]} << 32) | e[1];
    const auto [it, added] = index.try_emplace(key, static_cast<std::uint32_t>(t.segments.size()));
    if (added) t.segments.push_back(e);
    return it->second;
  };
  for (const Edge& e : mesh.edges) segment(e[0], e[1]);
  std::vector<std::uint32_t> sides;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto corners = mesh.faces[f];
    sides.clear();
    for (std::size_t i = 0; i < corners.size(); ++i)
      sides.push_back(segment(corners[i], corners[(i + 1) % corners.size()]));
    t.face_sides.push_back(sides);
  }
  const double largest = mesh.vertices.size() > 0 ? mesh.vertices.cwiseAbs().maxCoeff() : 0.0;
  t.tolerance = std::max(1e-9 * largest, 1e-300);
  t.face_count = mesh.faces.size();
  t.cell_count = mesh.cells.size();
  return t;
}

void polytope_section(const WireMesh& mesh, const SectionTables& tables,
                      const Eigen::VectorXd& normal, double offset, SectionScratch& s,
                      WireMesh& out) {
  const Eigen::Index n = mesh.vertices.rows();
  const std::size_t vertex_count = static_cast<std::size_t>(mesh.vertices.cols());
  s.distance.resize(vertex_count);
  Eigen::Map<Eigen::VectorXd>(s.distance.data(), static_cast<Eigen::Index>(vertex_count)) =
      mesh.vertices.transpose() * normal - Eigen::VectorXd::Constant(mesh.vertices.cols(), offset);
  s.side.resize(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const double d = s.distance[v];
    s.side[v] = d > tables.tolerance ? 1 : (d < -tables.tolerance ? -1 : 0);
  }
  // The section vertices: the vertices on H, then the segments that cross it.
  std::uint32_t count = 0;
  s.vertex_point.assign(vertex_count, kNone);
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (s.side[v] == 0) s.vertex_point[v] = count++;
  s.segment_point.assign(tables.segments.size(), kNone);
  for (std::size_t k = 0; k < tables.segments.size(); ++k) {
    const Edge& e = tables.segments[k];
    if (s.side[e[0]] * s.side[e[1]] < 0) s.segment_point[k] = count++;
  }
  out.vertices.resize(n, count);
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (s.vertex_point[v] != kNone) out.vertices.col(s.vertex_point[v]) = mesh.vertices.col(v);
  for (std::size_t k = 0; k < tables.segments.size(); ++k) {
    if (s.segment_point[k] == kNone) continue;
    const Edge& e = tables.segments[k];
    const double t = s.distance[e[0]] / (s.distance[e[0]] - s.distance[e[1]]);
    out.vertices.col(s.segment_point[k]) =
        mesh.vertices.col(e[0]) + t * (mesh.vertices.col(e[1]) - mesh.vertices.col(e[0]));
  }

  // Edges, face by face; the faces that lie in H are section faces.
  out.edges.clear();
  out.faces = PolygonList{};
  out.cells = PolygonList{};
  s.face_edges.clear();
  s.face_first.assign(1, 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto corners = mesh.faces[f];
    const auto sides = tables.face_sides[f];
    s.boundary.clear();
    bool in_plane = true;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (s.vertex_point[corners[i]] != kNone)
        s.boundary.push_back(s.vertex_point[corners[i]]);
      else
        in_plane = false;
      if (s.segment_point[sides[i]] != kNone) s.boundary.push_back(s.segment_point[sides[i]]);
    }
    face_section_edges(out, s.boundary, in_plane, s.face_edges);
    s.face_first.push_back(static_cast<std::uint32_t>(s.face_edges.size()));
    if (in_plane) out.faces.push_back(s.boundary);
  }
  out.edges = s.face_edges;
  unique_edges(out.edges);

  // Faces, cell by cell: the section edges of its faces, when they close into one polygon.
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    s.cell_edges.clear();
    for (const std::uint32_t f : mesh.cells[c])
      s.cell_edges.insert(s.cell_edges.end(), s.face_edges.begin() + s.face_first[f],
                          s.face_edges.begin() + s.face_first[f + 1]);
    unique_edges(s.cell_edges);
    if (single_cycle(s.cell_edges, s.cycle)) out.faces.push_back(s.cycle);
  }

  // The same polygon from two cells (a face of both lying in H), or a face in H that a cell found
  // again: kept once, the first.
  const std::size_t found = out.faces.size();
  if (found < 2) return;
  s.polygon_keys.resize(found);
  for (std::size_t f = 0; f < found; ++f) {
    const auto p = out.faces[f];
    s.polygon_keys[f].assign(p.begin(), p.end());
    std::sort(s.polygon_keys[f].begin(), s.polygon_keys[f].end());
  }
  std::vector<std::uint32_t> order(found);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return s.polygon_keys[a] < s.polygon_keys[b];
  });
  std::vector<bool> keep(found, true);
  for (std::size_t i = 1; i < found; ++i)
    if (s.polygon_keys[order[i]] == s.polygon_keys[order[i - 1]]) keep[order[i]] = false;
  if (std::all_of(keep.begin(), keep.end(), [](bool k) { return k; })) return;
  PolygonList kept;
  for (std::size_t f = 0; f < found; ++f)
    if (keep[f]) kept.push_back(out.faces[f]);
  out.faces = std::move(kept);
}

}  // namespace ndr
