#include <ndrender/core/input_file.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/cell600.h>
#include <ndrender/geometry/cross_polytope.h>
#include <ndrender/geometry/explicit_mesh.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/point_columns_reader.h>
#include <ndrender/geometry/point_set_reader.h>
#include <ndrender/geometry/simplex.h>
#include <ndrender/scene/point_data_style.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_size_check.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/shape_builder.h>

#include <algorithm>
#include <filesystem>

namespace ndr {
namespace {

std::string polytope_label(ShapeType type, int n) {
  const std::string dim = std::to_string(n);
  if (type == ShapeType::kHypercube) return "a " + dim + "-cube";
  if (type == ShapeType::kSimplex) return "a " + dim + "-simplex";
  return "a " + dim + "-cross-polytope";
}

// A referenced file, relative to the scene file's folder; InputError at the name if it is
// missing.
std::filesystem::path resolve(const BuildState& state, const Located<std::string>& file,
                              const std::string& what) {
  const std::filesystem::path p(file.value);
  const std::filesystem::path resolved =
      p.is_absolute() ? p : std::filesystem::path(state.description.directory) / p;
  if (const auto problem = input_file_problem(resolved, what, file.value))
    fail(file.where, *problem);
  return resolved;
}

void require_4d(const ShapeDescription& shape, int n) {
  if (n != 4)
    fail(shape.type.where, "the " + to_string(shape.type.value) +
                               " is 4-dimensional but the scene's dim is " + std::to_string(n) +
                               "; expected dim 4, or a shape that exists in every dimension "
                               "(hypercube, simplex, cross-polytope)");
}

Eigen::MatrixXd vertex_matrix(const NumberTable& t, int n) {
  Eigen::MatrixXd v(n, static_cast<Eigen::Index>(t.rows()));
  for (std::size_t c = 0; c < t.rows(); ++c) {
    if (t.row_size(c) != static_cast<std::size_t>(n)) {
      const SourceLocation where = t.row_where(c);
      fail(where, JsonDocument::value_name(where) + " has " + std::to_string(t.row_size(c)) +
                      " coordinates; expected " + std::to_string(n) + " (the scene's dim)");
    }
    for (int k = 0; k < n; ++k) v(k, static_cast<Eigen::Index>(c)) = t.at(c, k);
  }
  return v;
}

[[noreturn]] void missing(const ShapeDescription& shape, const char* key, const char* example) {
  fail(shape.where, "this " + to_string(shape.type.value) + " shape has no \"" + key +
                        "\"; expected \"" + key + "\": " + example);
}

WireMesh polytope(const BuildState& state, const ShapeDescription& shape) {
  const ShapeType type = shape.type.value;
  const int n = state.dim;
  check_generated_size(state, *polytope_size(type, n), shape, polytope_label(type, n));
  if (type == ShapeType::kHypercube) return make_hypercube(n, state.threads);
  if (type == ShapeType::kSimplex) return make_simplex(n);
  return make_cross_polytope(n);
}

// The OFF file's mesh; its colours (if any) go to `colors`, the file's mesh left empty.
WireMesh off_mesh(const BuildState& state, const ShapeDescription& shape,
                  OffPolytope* colors = nullptr) {
  if (!shape.file) missing(shape, "file", "\"data/polytope.off\", an n-D OFF file");
  const int n = state.dim;
  const std::filesystem::path path = resolve(state, *shape.file, "OFF file");
  OffPolytope off = read_off(path, shape.file->where);
  if (off.mesh.vertices.rows() != n)
    fail(shape.file->where, "the OFF file '" + printable(shape.file->value) + "' is " +
                                std::to_string(off.mesh.vertices.rows()) +
                                "-dimensional but the scene's dim is " + std::to_string(n) +
                                "; expected a " + std::to_string(n) + "-D OFF file (header " +
                                std::to_string(n) + "OFF)");
  check_generated_size(
      state,
      {static_cast<double>(off.mesh.vertices.cols()), static_cast<double>(off.mesh.edges.size())},
      shape, "the OFF file");
  WireMesh mesh = std::move(off.mesh);
  if (colors) *colors = std::move(off);
  return mesh;
}

WireMesh point_mesh(const BuildState& state, const ShapeDescription& shape,
                    SceneObject* object = nullptr) {
  const int n = state.dim;
  if (shape.point_table) {  // the points and their data columns in memory (point_table.h)
    PointColumns columns =
        take_point_columns(*shape.point_table, point_columns_request(shape, n), shape.where);
    check_generated_size(state, {static_cast<double>(columns.points.cols()), 0}, shape,
                         "the points");
    if (object) apply_point_data_style(shape, columns, "the shape's data", *object);
    return WireMesh{std::move(columns.points), {}, {}, {}};
  }
  if (!shape.file) missing(shape, "file", "\"data/points.csv\", one point a line");
  const std::filesystem::path path = resolve(state, *shape.file, "point file");
  const std::string text =
      read_input_file(path, "point file", shape.file->where, kMaxMeshFileBytes);
  // A header names the columns: coordinates, colours and sizes by name (point_data_style.h).
  if (object && (uses_point_columns(shape) || point_file_has_header(text))) {
    PointColumns columns =
        parse_point_columns(text, path.string(), point_columns_request(shape, n));
    check_generated_size(state, {static_cast<double>(columns.points.cols()), 0}, shape,
                         "the point file");
    apply_point_data_style(shape, columns, path.string(), *object);
    return WireMesh{std::move(columns.points), {}, {}, {}};
  }
  Eigen::MatrixXd points = parse_point_set(text, path.string());
  if (points.rows() != n)
    fail(shape.file->where, "the points in '" + printable(shape.file->value) + "' have " +
                                std::to_string(points.rows()) +
                                " coordinates but the scene's dim is " + std::to_string(n) +
                                "; expected " + std::to_string(n) + " numbers a line");
  check_generated_size(state, {static_cast<double>(points.cols()), 0}, shape, "the point file");
  return WireMesh{std::move(points), {}, {}, {}};
}

// Element k of row r of an index table, checked to be a vertex of a shape of `vertices`.
std::uint32_t vertex_index(const NumberTable& t, std::size_t r, std::size_t k,
                           Eigen::Index vertices) {
  const double i = t.at(r, k);  // an integer (the parser checked), exact below 2⁵³
  if (i < 0 || i >= static_cast<double>(vertices))
    fail(t.element_where(r, k), "vertex index " + std::to_string(static_cast<long long>(i)) +
                                    " is out of range; expected 0 … " +
                                    std::to_string(vertices - 1) + " (the shape has " +
                                    std::to_string(vertices) + " vertices)");
  return static_cast<std::uint32_t>(i);
}

std::vector<Edge> edges(const NumberTable& list, Eigen::Index vertices) {
  std::vector<Edge> out;
  out.reserve(list.rows());
  for (std::size_t r = 0; r < list.rows(); ++r)
    out.push_back({vertex_index(list, r, 0, vertices), vertex_index(list, r, 1, vertices)});
  if (const auto problem = find_edge_problem(out, static_cast<std::size_t>(vertices)))
    fail(list.row_where(problem->edge), problem->message);
  return out;
}

// A mesh's "faces": polygons of distinct, valid vertex indices (their sides need not be edges).
PolygonList faces(const NumberTable& list, Eigen::Index vertices) {
  PolygonList out;
  std::vector<std::uint32_t> face;
  for (std::size_t r = 0; r < list.rows(); ++r) {
    face.clear();
    for (std::size_t k = 0; k < list.row_size(r); ++k) {
      const std::uint32_t v = vertex_index(list, r, k, vertices);
      if (std::find(face.begin(), face.end(), v) != face.end())
        fail(list.element_where(r, k), "vertex " + std::to_string(v) +
                                           " is repeated in this face; expected each vertex "
                                           "once, in cyclic order");
      face.push_back(v);
    }
    out.push_back(face);
  }
  return out;
}

// A mesh from arrays in memory (mesh_arrays.h); lists given beside them are read as lists.
WireMesh array_mesh(const BuildState& state, const ShapeDescription& shape, MeshArrays& arrays) {
  CheckedMeshArrays a = take_mesh_arrays(arrays, state.dim);
  const Eigen::Index count = a.vertices.cols();
  std::vector<Edge> e = a.edges       ? std::move(*a.edges)
                        : shape.edges ? edges(*shape.edges, count)
                                      : std::vector<Edge>{};
  check_generated_size(state, {static_cast<double>(count), static_cast<double>(e.size())}, shape,
                       "this mesh");
  PolygonList f = a.faces       ? std::move(*a.faces)
                  : shape.faces ? faces(*shape.faces, count)
                                : PolygonList{};
  WireMesh mesh = make_explicit_mesh(std::move(a.vertices), std::move(e));
  mesh.faces = std::move(f);
  return mesh;
}

WireMesh explicit_mesh(const BuildState& state, const ShapeDescription& shape) {
  if (shape.mesh_arrays) return array_mesh(state, shape, *shape.mesh_arrays);
  if (!shape.vertices) missing(shape, "vertices", "[[x, y, …], …]");
  Eigen::MatrixXd v = vertex_matrix(*shape.vertices, state.dim);
  std::vector<Edge> e = shape.edges ? edges(*shape.edges, v.cols()) : std::vector<Edge>{};
  check_generated_size(state, {static_cast<double>(v.cols()), static_cast<double>(e.size())}, shape,
                       "this mesh");
  PolygonList f = shape.faces ? faces(*shape.faces, v.cols()) : PolygonList{};
  WireMesh mesh = make_explicit_mesh(std::move(v), std::move(e));
  mesh.faces = std::move(f);
  return mesh;
}

WireMesh gaussian_template(const BuildState& state, const ShapeDescription& shape) {
  const SceneKey& key = scene_key::kSegments;
  const int segments = value_or<int>(shape.segments, key);
  if (shape.segments && segments % static_cast<int>(key.multiple_of) != 0)
    fail(shape.segments->where,
         "\"segments\" is " + std::to_string(segments) +
             "; expected a multiple of 4 (each ellipse passes through its four axis ends)");
  check_generated_size(state, gaussian_ellipsoid_template_size(state.dim, segments), shape,
                       "this Gaussian's ellipsoid");
  return make_gaussian_ellipsoid_template(state.dim, segments);
}

WireMesh mesh(const BuildState& state, const ShapeDescription& shape) {
  switch (shape.type.value) {
    case ShapeType::kHypercube:
    case ShapeType::kSimplex:
    case ShapeType::kCrossPolytope:
      return polytope(state, shape);
    case ShapeType::kCell24:
      return require_4d(shape, state.dim), make_24_cell();
    case ShapeType::kCell120:
      return require_4d(shape, state.dim), make_120_cell();
    case ShapeType::kCell600:
      return require_4d(shape, state.dim), make_600_cell();
    case ShapeType::kOff:
      return off_mesh(state, shape);
    case ShapeType::kPoints:
      return point_mesh(state, shape);
    case ShapeType::kMesh:
      return explicit_mesh(state, shape);
    case ShapeType::kGaussian:
      return gaussian_template(state, shape);
  }
  NDR_DCHECK(false);
  return {};
}

}  // namespace

WireMesh object_mesh(const BuildState& state, const ShapeDescription& shape, SceneObject& object,
                     OffPolytope& off_colors) {
  if (shape.type.value == ShapeType::kPoints) return point_mesh(state, shape, &object);
  if (shape.type.value == ShapeType::kOff) return off_mesh(state, shape, &off_colors);
  return mesh(state, shape);
}

FacedShape faced_shape(ShapeType type) {
  switch (type) {
    case ShapeType::kHypercube:
      return FacedShape::kHypercube;
    case ShapeType::kSimplex:
      return FacedShape::kSimplex;
    case ShapeType::kCrossPolytope:
      return FacedShape::kCrossPolytope;
    case ShapeType::kCell24:
      return FacedShape::kCell24;
    case ShapeType::kCell120:
      return FacedShape::kCell120;
    case ShapeType::kCell600:
      return FacedShape::kCell600;
    default:
      return FacedShape::kNone;
  }
}

}  // namespace ndr
