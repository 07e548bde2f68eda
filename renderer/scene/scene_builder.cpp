#include <ndrender/core/input_file.h>
#include <ndrender/core/join_names.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/core/srgb.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/cell600.h>
#include <ndrender/geometry/cross_polytope.h>
#include <ndrender/geometry/explicit_mesh.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/off_reader.h>
#include <ndrender/geometry/point_columns_reader.h>
#include <ndrender/geometry/point_set_reader.h>
#include <ndrender/geometry/shrunk_cells.h>
#include <ndrender/geometry/simplex.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <ndrender/math/rotation_check.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/motion_builder.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/overlay_builder.h>
#include <ndrender/scene/plane_rotation.h>
#include <ndrender/scene/point_data_style.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_keys.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/shape_type.h>
#include <ndrender/scene/tour.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace ndr {
namespace {

// Scene matrices are typed by hand, often to 6 or 7 digits (cos 45° = 0.7071068): accept an
// orthogonality residual up to 1e-6·n and snap the matrix to the nearest rotation, so that every
// key is exactly in SO(n) for the interpolation. Anything farther off is an error.
constexpr RotationTolerance kSceneRotationTolerance{1e-6};
// Symmetry of a covariance, relative to its largest entry: hand-typed values are symmetric
// exactly or not at all, so this only absorbs rounding in generated files.
constexpr double kCovarianceSymmetryTolerance = 1e-9;
// Frames per second: at 0.01 a GIF frame lasts 100 s (its delay is a 16-bit count of 1/100 s),
// and frame/fps stays a normal float for glTF's key times at every frame count the limits allow.
constexpr double kMinFps = 0.01;
constexpr double kMaxFps = 1000;
// Cells drawn without "face_opacity" / "cell_shrink" (scenes/README.md, Style).
constexpr float kDefaultCellOpacity = 0.35f;
constexpr double kDefaultCellShrink = 0.25;

LinearRgb linear_from_srgb(const SrgbColor& c) {
  return {srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b)};
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& message);

// A colour from the scene in linear light, its sRGB components checked to lie in 0 … 1.
LinearRgb checked_color(const Located<SrgbColor>& c) {
  for (const double x : {c.value.r, c.value.g, c.value.b})
    if (!(x >= 0 && x <= 1))
      fail(c.where, JsonDocument::value_name(c.where) + " has the component " + number_text(x, 10) +
                        "; expected sRGB components 0 … 1, or \"#rrggbb\"");
  return linear_from_srgb(c.value);
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
  throw InputError(where, message);
}

// A range check on one value: "<name> is <v>; expected <expected>".
double check_number(const Located<double>& v, bool ok, const std::string& expected) {
  if (!ok)
    fail(v.where, JsonDocument::value_name(v.where) + " is " + number_text(v.value, 10) +
                      "; expected " + expected);
  return v.value;
}
double number_in(const Located<double>& v, double lo, double hi, const std::string& expected) {
  return check_number(v, v.value >= lo && v.value <= hi, expected);
}
double positive(const Located<double>& v, double hi, const std::string& expected) {
  return check_number(v, v.value > 0 && v.value <= hi, expected);
}
long long integer_in(const Located<long long>& v, long long lo, long long hi,
                     const std::string& expected) {
  if (v.value < lo || v.value > hi)
    fail(v.where, JsonDocument::value_name(v.where) + " is " + std::to_string(v.value) +
                      "; expected " + expected);
  return v.value;
}

RotationInterpolation interpolation_from(const Field<std::string>& f) {
  if (!f) return RotationInterpolation::kGeodesic;
  if (const auto method = parse_rotation_interpolation(f->value)) return *method;
  fail(f->where, "unknown interpolation \"" + printable(f->value) + "\"; expected one of " +
                     join_names(interpolation_names()));
}

class Builder {
 public:
  Builder(const SceneDescription& d, int threads) : d_(d), threads_(threads) {}

  Scene build() {
    Scene s;
    s.source_path = d_.file;
    s.name = d_.name ? scene_name(*d_.name) : std::filesystem::path(d_.file).stem().string();
    n_ = static_cast<int>(
        integer_in(d_.dim, kMinDim, kMaxDim,
                   "an integer " + std::to_string(kMinDim) + " … " + std::to_string(kMaxDim)));
    s.dim = n_;

    check_predicted_sizes();
    for (std::size_t i = 0; i < d_.objects.size(); ++i) {
      s.objects.push_back(object(d_.objects[i], i));
      total_.vertices += static_cast<double>(s.objects.back().mesh.vertices.cols());
      total_.edges += static_cast<double>(s.objects.back().mesh.edges.size());
    }
    CameraDescription no_camera;
    no_camera.where = d_.where;
    s.camera = camera(d_.camera ? *d_.camera : no_camera);
    s.animation = animation();
    s.image = image();
    build_overlay(d_, s);
    apply_spins(s);
    s.warnings = std::move(warnings_);
    return s;
  }

 private:
  // The name becomes the default output folder out/<name> and goes into exported files: one path
  // component of safe characters, never a way out of out/ or into a file's syntax.
  static std::string scene_name(const Located<std::string>& name) {
    const std::string& s = name.value;
    const bool safe_characters = std::all_of(s.begin(), s.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '-' || c == '_' || c == '.';  // ASCII only, whatever the locale
    });
    if (s.empty() || s[0] == '.' || !safe_characters)
      fail(name.where, "the scene's name is \"" + printable(s) +
                           "\"; expected a non-empty name of letters, digits, '-', '_' and '.' "
                           "that does not start with '.' (it names the output folder out/<name>)");
    return s;
  }

  // ---- sizes --------------------------------------------------------------------------------
  bool fits(const MeshSize& size, int n) const {
    return size.edges <= kMaxEdges && size.vertices <= kMaxVertices &&
           estimated_bytes(size, n) <= kMaxSceneBytes;
  }
  // what: "a 24-cube has", "the objects up to this one have".
  void check_size(const MeshSize& size, const SourceLocation& where, const std::string& what,
                  const std::string& hint = "") const {
    if (fits(size, n_)) return;
    fail(where, what + " " + format_count(size.vertices) + " vertices and " +
                    format_count(size.edges) + " edges (about " +
                    format_bytes(estimated_bytes(size, n_)) + " to render); the limit is " +
                    format_count(kMaxEdges) + " edges, " + format_count(kMaxVertices) +
                    " vertices and about " + format_bytes(kMaxSceneBytes) +
                    " for the whole scene; expected a smaller shape" + hint);
  }
  // Before a shape is generated (or after a file is read): the shape alone, then with the objects
  // before it, so that a scene of many large objects stops at the one that overflows, before
  // generating it.
  void check_generated_size(const MeshSize& size, const ShapeDescription& shape,
                            const std::string& label) const {
    std::string hint;
    if (shape.type.value == ShapeType::kHypercube && !fits(size, n_)) {
      int largest = 1;
      while (largest < kMaxHypercubeDim && fits(hypercube_size(largest + 1), largest + 1))
        ++largest;
      hint = " (the " + std::to_string(largest) + "-cube is the largest that fits)";
    }
    check_size(size, shape.where, label + " has", hint);
    check_size({total_.vertices + size.vertices, total_.edges + size.edges}, shape.where,
               "with this shape, the objects so far have");
  }

  // The sizes of the generated shapes are known from the description: check the running total
  // before generating anything, so that a scene too large as a whole fails at once.
  void check_predicted_sizes() const {
    MeshSize total;
    for (const ObjectDescription& o : d_.objects) {
      const ShapeType type = o.shape.type.value;
      MeshSize size;
      if (const auto polytope = polytope_size(type))
        size = *polytope;
      else if (type == ShapeType::kGaussian &&
               (!o.shape.segments ||
                (o.shape.segments->value >= 4 && o.shape.segments->value <= 4096)))
        size = gaussian_ellipsoid_template_size(n_, o.shape.segments
                                                        ? static_cast<int>(o.shape.segments->value)
                                                        : kDefaultEllipseSegments);
      else
        continue;  // files are checked once read; the 4-D polytopes and meshes are small
      if (!fits(size, n_)) continue;  // reported with the shape's own message when it is built
      total.vertices += size.vertices;
      total.edges += size.edges;
      check_size(total, o.shape.where, "with this shape, the objects so far have");
    }
  }

  // ---- shapes -------------------------------------------------------------------------------
  // The size of the n-D polytopes, known before they are generated.
  std::optional<MeshSize> polytope_size(ShapeType type) const {
    switch (type) {
      case ShapeType::kHypercube:
        return hypercube_size(n_);
      case ShapeType::kSimplex:
        return simplex_size(n_);
      case ShapeType::kCrossPolytope:
        return cross_polytope_size(n_);
      default:
        return std::nullopt;
    }
  }
  static FacedShape faced_shape(ShapeType type) {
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
  std::string polytope_label(ShapeType type) const {
    const std::string n = std::to_string(n_);
    if (type == ShapeType::kHypercube) return "a " + n + "-cube";
    if (type == ShapeType::kSimplex) return "a " + n + "-simplex";
    return "a " + n + "-cross-polytope";
  }

  // A referenced file, relative to the scene file's folder; InputError at the name if it is
  // missing.
  std::filesystem::path resolve(const Located<std::string>& file, const std::string& what) const {
    const std::filesystem::path p(file.value);
    const std::filesystem::path resolved =
        p.is_absolute() ? p : std::filesystem::path(d_.directory) / p;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec))
      fail(file.where,
           "cannot find the " + what + " '" + printable(file.value, 4096) + "'" +
               (p.is_absolute() ? ""
                                : " (looked for '" + printable(resolved.string(), 4096) + "')") +
               "; expected an existing file" +
               (p.is_absolute() ? "" : ", relative to the scene file's folder"));
    return resolved;
  }

  void require_4d(const ShapeDescription& shape) const {
    if (n_ != 4)
      fail(shape.type.where, "the " + to_string(shape.type.value) +
                                 " is 4-dimensional but the scene's dim is " + std::to_string(n_) +
                                 "; expected dim 4, or a shape that exists in every dimension "
                                 "(hypercube, simplex, cross-polytope)");
  }

  Eigen::MatrixXd vertex_matrix(const MatrixDescription& m) const {
    Eigen::MatrixXd v(n_, static_cast<Eigen::Index>(m.rows.size()));
    for (std::size_t c = 0; c < m.rows.size(); ++c) {
      const NumberList& row = m.rows[c];
      if (row.values.size() != static_cast<std::size_t>(n_))
        fail(row.where, JsonDocument::value_name(row.where) + " has " +
                            std::to_string(row.values.size()) + " coordinates; expected " +
                            std::to_string(n_) + " (the scene's dim)");
      for (int k = 0; k < n_; ++k) v(k, static_cast<Eigen::Index>(c)) = row.values[k].value;
    }
    return v;
  }

  [[noreturn]] static void missing(const ShapeDescription& shape, const char* key,
                                   const char* example) {
    fail(shape.where, "this " + to_string(shape.type.value) + " shape has no \"" + key +
                          "\"; expected \"" + key + "\": " + example);
  }

  WireMesh mesh(const ShapeDescription& shape) const {
    switch (shape.type.value) {
      case ShapeType::kHypercube:
      case ShapeType::kSimplex:
      case ShapeType::kCrossPolytope:
        return polytope(shape);
      case ShapeType::kCell24:
        return require_4d(shape), make_24_cell();
      case ShapeType::kCell120:
        return require_4d(shape), make_120_cell();
      case ShapeType::kCell600:
        return require_4d(shape), make_600_cell();
      case ShapeType::kOff:
        return off_mesh(shape);
      case ShapeType::kPoints:
        return point_mesh(shape);
      case ShapeType::kMesh:
        return explicit_mesh(shape);
      case ShapeType::kGaussian:
        return gaussian_template(shape);
    }
    NDR_DCHECK(false);
    return {};
  }

  WireMesh polytope(const ShapeDescription& shape) const {
    const ShapeType type = shape.type.value;
    check_generated_size(*polytope_size(type), shape, polytope_label(type));
    if (type == ShapeType::kHypercube) return make_hypercube(n_, threads_);
    if (type == ShapeType::kSimplex) return make_simplex(n_);
    return make_cross_polytope(n_);
  }

  // The OFF file's mesh; its colours (if any) go to `colors`, the file's mesh left empty.
  WireMesh off_mesh(const ShapeDescription& shape, OffPolytope* colors = nullptr) const {
    if (!shape.file) missing(shape, "file", "\"data/polytope.off\", an n-D OFF file");
    const std::filesystem::path path = resolve(*shape.file, "OFF file");
    OffPolytope off = read_off(path, shape.file->where);
    if (off.mesh.vertices.rows() != n_)
      fail(shape.file->where, "the OFF file '" + printable(shape.file->value) + "' is " +
                                  std::to_string(off.mesh.vertices.rows()) +
                                  "-dimensional but the scene's dim is " + std::to_string(n_) +
                                  "; expected a " + std::to_string(n_) + "-D OFF file (header " +
                                  std::to_string(n_) + "OFF)");
    check_generated_size(
        {static_cast<double>(off.mesh.vertices.cols()), static_cast<double>(off.mesh.edges.size())},
        shape, "the OFF file");
    WireMesh mesh = std::move(off.mesh);
    if (colors) *colors = std::move(off);
    return mesh;
  }

  WireMesh point_mesh(const ShapeDescription& shape, SceneObject* object = nullptr) const {
    if (!shape.file) missing(shape, "file", "\"data/points.csv\", one point a line");
    const std::filesystem::path path = resolve(*shape.file, "point file");
    const std::string text =
        read_input_file(path, "point file", shape.file->where, kMaxMeshFileBytes);
    // A header names the columns: coordinates, colours and sizes by name (point_data_style.h).
    if (object && (uses_point_columns(shape) || point_file_has_header(text))) {
      PointColumns columns =
          parse_point_columns(text, path.string(), point_columns_request(shape, n_));
      check_generated_size({static_cast<double>(columns.points.cols()), 0}, shape,
                           "the point file");
      apply_point_data_style(shape, columns, path.string(), *object);
      return WireMesh{std::move(columns.points), {}, {}, {}};
    }
    Eigen::MatrixXd points = parse_point_set(text, path.string());
    if (points.rows() != n_)
      fail(shape.file->where, "the points in '" + printable(shape.file->value) + "' have " +
                                  std::to_string(points.rows()) +
                                  " coordinates but the scene's dim is " + std::to_string(n_) +
                                  "; expected " + std::to_string(n_) + " numbers a line");
    check_generated_size({static_cast<double>(points.cols()), 0}, shape, "the point file");
    return WireMesh{std::move(points), {}, {}, {}};
  }

  std::vector<Edge> edges(const std::vector<EdgeDescription>& list, Eigen::Index vertices) const {
    std::vector<Edge> out;
    for (const EdgeDescription& e : list) {
      Edge edge{};
      for (int k = 0; k < 2; ++k) {
        if (e.ends[k].value < 0 || e.ends[k].value >= vertices)
          fail(e.ends[k].where, "vertex index " + std::to_string(e.ends[k].value) +
                                    " is out of range; expected 0 … " +
                                    std::to_string(vertices - 1) + " (the shape has " +
                                    std::to_string(vertices) + " vertices)");
        edge[k] = static_cast<std::uint32_t>(e.ends[k].value);
      }
      out.push_back(edge);
    }
    if (const auto problem = find_edge_problem(out, static_cast<std::size_t>(vertices)))
      fail(list[problem->edge].where, problem->message);
    return out;
  }

  // A mesh's "faces": polygons of distinct, valid vertex indices (their sides need not be edges).
  PolygonList faces(const std::vector<FaceDescription>& list, Eigen::Index vertices) const {
    PolygonList out;
    std::vector<std::uint32_t> face;
    for (const FaceDescription& f : list) {
      face.clear();
      for (const Located<long long>& i : f.vertices) {
        if (i.value < 0 || i.value >= vertices)
          fail(i.where, "vertex index " + std::to_string(i.value) +
                            " is out of range; expected 0 … " + std::to_string(vertices - 1) +
                            " (the shape has " + std::to_string(vertices) + " vertices)");
        const auto v = static_cast<std::uint32_t>(i.value);
        if (std::find(face.begin(), face.end(), v) != face.end())
          fail(i.where, "vertex " + std::to_string(v) +
                            " is repeated in this face; expected each vertex once, in cyclic "
                            "order");
        face.push_back(v);
      }
      out.push_back(face);
    }
    return out;
  }

  WireMesh explicit_mesh(const ShapeDescription& shape) const {
    if (!shape.vertices) missing(shape, "vertices", "[[x, y, …], …]");
    Eigen::MatrixXd v = vertex_matrix(*shape.vertices);
    std::vector<Edge> e = shape.edges ? edges(*shape.edges, v.cols()) : std::vector<Edge>{};
    check_generated_size({static_cast<double>(v.cols()), static_cast<double>(e.size())}, shape,
                         "this mesh");
    PolygonList f = shape.faces ? faces(*shape.faces, v.cols()) : PolygonList{};
    WireMesh mesh = make_explicit_mesh(std::move(v), std::move(e));
    mesh.faces = std::move(f);
    return mesh;
  }

  WireMesh gaussian_template(const ShapeDescription& shape) const {
    int segments = kDefaultEllipseSegments;
    if (shape.segments) {
      segments =
          static_cast<int>(integer_in(*shape.segments, 4, 4096, "a multiple of 4 from 4 to 4096"));
      if (segments % 4 != 0)
        fail(shape.segments->where,
             "\"segments\" is " + std::to_string(segments) +
                 "; expected a multiple of 4 (each ellipse passes through its four axis ends)");
    }
    check_generated_size(gaussian_ellipsoid_template_size(n_, segments), shape,
                         "this Gaussian's ellipsoid");
    return make_gaussian_ellipsoid_template(n_, segments);
  }

  // ---- Gaussians ----------------------------------------------------------------------------
  Eigen::VectorXd vector(const NumberList& list, const std::string& what) const {
    if (list.values.size() != static_cast<std::size_t>(n_))
      fail(list.where, JsonDocument::value_name(list.where) + " has " +
                           std::to_string(list.values.size()) + " numbers; expected " +
                           std::to_string(n_) + " (the scene's dim" +
                           (what.empty() ? "" : ", " + what) + ")");
    Eigen::VectorXd v(n_);
    for (int k = 0; k < n_; ++k) v[k] = list.values[k].value;
    return v;
  }

  Eigen::MatrixXd square(const MatrixDescription& m, const std::string& what) const {
    if (m.rows.size() != static_cast<std::size_t>(n_))
      fail(m.where, JsonDocument::value_name(m.where) + " has " + std::to_string(m.rows.size()) +
                        " rows; expected " + std::to_string(n_) + " rows of " + std::to_string(n_) +
                        " numbers (" + what + ", n = dim)");
    Eigen::MatrixXd r(n_, n_);
    for (int i = 0; i < n_; ++i) {
      const NumberList& row = m.rows[i];
      if (row.values.size() != static_cast<std::size_t>(n_))
        fail(row.where, "row " + std::to_string(i) + " of " + JsonDocument::value_name(m.where) +
                            " has " + std::to_string(row.values.size()) + " numbers; expected " +
                            std::to_string(n_) + " (" + what + ", n = dim)");
      for (int j = 0; j < n_; ++j) r(i, j) = row.values[j].value;
    }
    return r;
  }

  Eigen::MatrixXd covariance(const MatrixDescription& m, bool diagonal) const {
    Eigen::MatrixXd cov;
    if (diagonal) {
      cov = vector(m.rows[0], "one variance per axis").asDiagonal();
    } else {
      cov = square(m, "a covariance matrix");
      const double scale = cov.cwiseAbs().maxCoeff();
      const double asymmetry = (cov - cov.transpose()).cwiseAbs().maxCoeff();
      if (asymmetry > kCovarianceSymmetryTolerance * scale)
        fail(m.where,
             "the covariance is not symmetric (max|Σ − Σᵀ| = " + number_text(asymmetry, 10) +
                 "); expected a symmetric positive-definite matrix");
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(cov, Eigen::EigenvaluesOnly);
    if (eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0))
      fail(m.where, "the covariance is not positive definite (smallest eigenvalue " +
                        number_text(eigen.eigenvalues().minCoeff()) +
                        "); expected a symmetric positive-definite matrix (every variance > 0)");
    return cov;
  }

  GaussianMethod gaussian_method(const Field<std::string>& f) const {
    if (!f) return GaussianMethod::kPaper;
    const std::vector<std::string> names = gaussian_method_names();
    if (std::find(names.begin(), names.end(), f->value) == names.end())
      fail(f->where, "unknown Gaussian method \"" + printable(f->value) + "\"; expected one of " +
                         join_names(names));
    return parse_gaussian_method(f->value);
  }

  // The object's "interpolation" applies to its Gaussian keys too (scenes/README.md).
  GaussianPath gaussian_path(const ShapeDescription& shape, const Field<std::string>& interpolation,
                             const std::optional<EaseDescription>& ease) const {
    std::vector<GaussianKey> keys;
    if (shape.gaussian_keys) {
      if (shape.mean || shape.cov)
        fail(shape.mean ? shape.mean->where : shape.cov->where,
             "this Gaussian has both \"keys\" and a fixed \"mean\"/\"cov\"; expected one or the "
             "other");
      if (shape.gaussian_keys->empty())
        fail(shape.gaussian_keys_where,
             "\"keys\" is empty; expected at least one {\"frame\", \"mean\", \"cov\"}");
      const GaussianKeyDescription* previous = nullptr;
      for (const GaussianKeyDescription& k : *shape.gaussian_keys) {
        if (previous) check_increasing(k.frame, previous->frame);
        keys.push_back({k.frame.value,
                        Gaussian{vector(k.mean, "the mean"), covariance(k.cov, k.cov_is_diagonal)},
                        easing_or(k.ease, ease)});
        previous = &k;
      }
    } else {
      if (!shape.mean || !shape.cov)
        fail(shape.where, std::string("this Gaussian has no \"") +
                              (shape.mean  ? "cov"
                               : shape.cov ? "mean"
                                           : "keys") +
                              "\"; expected \"keys\": [{\"frame\", \"mean\", \"cov\"}, …], or a "
                              "fixed \"mean\" and \"cov\"");
      keys.push_back({0, Gaussian{vector(*shape.mean, "the mean"),
                                  covariance(*shape.cov, shape.cov_is_diagonal)}});
    }
    const GaussianMethod method = gaussian_method(shape.method);
    // With one or two keys every scheme is the geodesic, which every method has.
    const RotationInterpolation scheme =
        keys.size() > 2 ? interpolation_from(interpolation) : RotationInterpolation::kGeodesic;
    if (scheme != RotationInterpolation::kGeodesic && !follows_axes(method))
      fail(interpolation->where,
           "\"" + printable(interpolation->value) +
               "\" interpolation of Gaussian keys follows their axes; expected the Gaussian's "
               "\"method\" to be \"paper\" or \"paper-matched\" (it is \"" +
               to_string(method) + "\"), or \"interpolation\": \"geodesic\"");
    try {
      return GaussianPath(std::move(keys), method, scheme);
    } catch (const InputError& e) {
      throw e.relocated(shape.gaussian_keys ? shape.gaussian_keys_where : shape.where);
    }
  }

  // ---- keys ---------------------------------------------------------------------------------
  static void check_increasing(const Located<double>& frame, const Located<double>& previous) {
    if (!(frame.value > previous.value))
      fail(frame.where,
           "key frame " + number_text(frame.value, 10) + " is not after the previous key's frame " +
               number_text(previous.value, 10) + " (line " + std::to_string(previous.where.line) +
               "); expected strictly increasing frames");
    if (!keys_far_enough_apart(previous.value, frame.value))
      fail(frame.where, "key frame " + number_text(frame.value, 10) + " is only " +
                            number_text(frame.value - previous.value, 10) +
                            " after the previous key's frame (line " +
                            std::to_string(previous.where.line) +
                            "); expected keys at least 1e-9 frames apart (relative to the frame)");
  }

  Eigen::MatrixXd key_rotation(const PoseKeyDescription& k) const {
    if (k.matrix && k.rotations)
      fail(k.rotations_where,
           "this key has both \"matrix\" and \"rotations\"; expected one of them (or neither, for "
           "the identity)");
    if (k.matrix) {
      const Eigen::MatrixXd m = square(*k.matrix, "an n×n rotation matrix");
      try {
        check_rotation(m, kSceneRotationTolerance, {});
      } catch (const RotationError& e) {
        throw RotationError(e.kind(), k.matrix->where,
                            e.message() +
                                "; expected a rotation matrix (R Rᵀ = I and det R = +1, to "
                                "1e-6·n), or give the pose as \"rotations\"",
                            e.residual());
      }
      return nearest_rotation(m, k.matrix->where);
    }
    std::vector<PlaneRotation> planes;
    if (k.rotations)
      for (const PlaneRotationDescription& r : *k.rotations) {
        const std::string axes = "an axis 0 … " + std::to_string(n_ - 1) +
                                 " (axes are numbered from 0; dim is " + std::to_string(n_) + ")";
        const int i = static_cast<int>(integer_in(r.i, 0, n_ - 1, axes));
        const int j = static_cast<int>(integer_in(r.j, 0, n_ - 1, axes));
        if (i == j)
          fail(r.where, "this rotation's plane is [" + std::to_string(i) + ", " +
                            std::to_string(j) + "]; expected two different axes");
        planes.push_back({i, j, r.degrees.value});
      }
    return compose_plane_rotations(n_, planes);
  }

  PosePath pose_path(const std::optional<KeyListDescription>& keys,
                     const Field<std::string>& interpolation,
                     const std::optional<EaseDescription>& ease) {
    const RotationInterpolation method = interpolation_from(interpolation);
    std::vector<PoseKey> out;
    if (keys) {
      const PoseKeyDescription* previous = nullptr;
      for (const PoseKeyDescription& k : keys->keys) {
        if (previous) check_increasing(k.frame, previous->frame);
        PoseKey key = motion_key(k, previous, ease);
        if (previous && !k.turn)
          warn_unreachable(*previous, k, out.back().pose.rotation, key.pose.rotation);
        out.push_back(std::move(key));
        previous = &k;
      }
    }
    // No keys: one identity key, so that every path answers at() in the scene's dimension.
    if (out.empty()) out.push_back({0, Pose::identity(n_)});
    try {
      return PosePath(std::move(out), method);
    } catch (const InputError& e) {
      throw e.relocated(keys ? keys->where : SourceLocation{d_.file, 0, 0, {}});
    }
  }

  // ---- motion beyond the paper: relative turns, easing, spins (motion_builder.h) -------------
  PoseKey motion_key(const PoseKeyDescription& k, const PoseKeyDescription* previous,
                     const std::optional<EaseDescription>& ease) const {
    PoseKey key{k.frame.value, Pose{Eigen::MatrixXd(), Eigen::VectorXd::Zero(n_)}};
    if (k.turn) {
      if (k.matrix || k.rotations)
        fail(k.turn->where, std::string("this key has both \"turn\" and \"") +
                                (k.matrix ? "matrix" : "rotations") +
                                "\"; expected one of them (\"turn\" says how much to turn from "
                                "the previous key, the others where to end up)");
      if (!previous)
        fail(k.turn->where,
             "the first key has a \"turn\", but there is no key before it to turn from; "
             "expected \"rotations\" or \"matrix\" in the first key (or a key before this one)");
      key.turn = build_turn(n_, *k.turn);
    } else {
      key.pose.rotation = key_rotation(k);
    }
    if (k.translation) key.pose.translation = vector(*k.translation, "the translation");
    key.ease = easing_or(k.ease, ease);
    return key;
  }

  void warn_unreachable(const PoseKeyDescription& previous, const PoseKeyDescription& key,
                        const Eigen::MatrixXd& ra, const Eigen::MatrixXd& rb) {
    if (ra.size() == 0) return;  // after a relative key: its pose is known to PosePath only
    // Equal poses: the keys' rotations agree to rounding (both are snapped rotations).
    const bool equal = (ra - rb).cwiseAbs().maxCoeff() <= 1e-9;
    if (auto w = unreachable_rotation_warning(previous, key, equal)) warnings_.push_back(*w);
  }

  // "tour" (scene/tour.h): keys at frames 0, F, 2F, … through the targets.
  PosePath tour_path(const TourDescription& t, const ObjectDescription& od) {
    if (od.keys)
      fail(t.where,
           "this object has both \"tour\" and \"keys\"; expected one of them (a tour "
           "makes the keys)");
    const bool planned = t.type.value == "planned";
    if (!planned && t.type.value != "grand")
      fail(t.type.where, "unknown tour type \"" + printable(t.type.value) +
                             "\"; expected \"grand\" (random targets) or \"planned\" (a list)");
    const int per_target =
        t.frames_per_target
            ? static_cast<int>(integer_in(*t.frames_per_target, 1, kMaxFrames, "an integer ≥ 1"))
            : 60;
    std::vector<Eigen::MatrixXd> targets;
    if (planned) {
      if (t.target_count || t.targets.empty())
        fail(t.target_count ? t.target_count->where : t.where,
             "a planned tour needs \"targets\": [{\"rotations\": […]}, …], a non-empty list of "
             "poses");
      if (t.seed)
        fail(t.seed->where,
             "a planned tour has no \"seed\"; expected no \"seed\" "
             "(only a grand tour draws random targets)");
      for (const PoseKeyDescription& k : t.targets) targets.push_back(key_rotation(k));
    } else {
      if (!t.target_count)
        fail(t.where,
             "this grand tour has no \"targets\"; expected \"targets\": K, the number "
             "of random poses to visit");
      if (!t.targets.empty())
        fail(t.targets_where,
             "a grand tour's \"targets\" is a number; expected \"targets\": K "
             "(for a list of poses, use \"type\": \"planned\")");
      const int count =
          static_cast<int>(integer_in(*t.target_count, 1, 100000, "an integer 1 … 100 000"));
      const long long seed =
          t.seed ? integer_in(*t.seed, 0, (1LL << 62), "an integer 0 … 2^62") : 1;
      targets = grand_tour_targets(n_, count, static_cast<std::uint64_t>(seed));
    }
    const bool loop = d_.animation && d_.animation->loop && d_.animation->loop->value;
    const double last =
        static_cast<double>(targets.size() - (loop && targets.size() > 1 ? 0 : 1)) * per_target;
    if (last > kMaxFrames)
      fail(t.where, "this tour ends at frame " + number_text(last, 10) + "; expected at most " +
                        format_count(kMaxFrames) + " frames (fewer targets or frames_per_target)");
    note_frame({last, t.where});
    try {
      return PosePath(tour_keys(targets, per_target, loop, easing_or(std::nullopt, od.ease)),
                      interpolation_from(od.interpolation));
    } catch (const InputError& e) {
      throw e.relocated(t.where);
    }
  }

  // The spins, once the animation's length is known: the period is the frame count with
  // "loop", else the span from the first frame to the last.
  void apply_spins(Scene& s) const {
    const double period =
        s.animation.loop ? s.animation.frame_count : std::max(1, s.animation.frame_count - 1);
    const auto spin = [&](const std::optional<PlaneAngleListDescription>& d, PosePath& motion) {
      if (d) motion.set_spin({build_spin(n_, *d), period});
    };
    for (std::size_t i = 0; i < d_.objects.size(); ++i)
      spin(d_.objects[i].spin, s.objects[i].motion);
    if (d_.camera) spin(d_.camera->spin, s.camera.motion);
  }

  // The last key of any object, Gaussian or the camera: without "frames", the animation ends there.
  void note_frame(const Located<double>& frame) {
    if (frame.value > last_key_frame_) {
      last_key_frame_ = frame.value;
      last_key_where_ = frame.where;
    }
  }
  void note_frames(const std::optional<KeyListDescription>& keys) {
    if (keys)
      for (const auto& k : keys->keys) note_frame(k.frame);
  }

  // ---- style, trails, objects ---------------------------------------------------------------
  ObjectStyle style(const std::optional<StyleDescription>& sd) const {
    ObjectStyle s;
    if (!sd) return s;
    const auto color = [](const Field<SrgbColor>& c, LinearRgb& out) {
      if (c) out = checked_color(*c);
    };
    color(sd->edge_color, s.edge_color);
    color(sd->vertex_color, s.vertex_color);
    color(sd->depth_color, s.depth_color);
    color(sd->face_color, s.face_color);
    if (sd->face_opacity)
      s.face_opacity = static_cast<float>(
          number_in(*sd->face_opacity, 0, 1, "a face opacity 0 … 1 (0: no faces)"));
    if (sd->opacity)
      s.opacity = static_cast<float>(number_in(*sd->opacity, 0, 1, "an opacity 0 … 1"));
    if (sd->edge_width)
      s.edge_width_px = static_cast<float>(
          number_in(*sd->edge_width, 0, 64, "an edge width 0 … 64 pixels (0: no edges)"));
    if (sd->vertex_radius)
      s.vertex_radius_px = static_cast<float>(
          number_in(*sd->vertex_radius, 0, 64, "a vertex radius 0 … 64 pixels (0: no dots)"));
    if (sd->depth_cue_strength)
      s.depth_cue_strength =
          static_cast<float>(number_in(*sd->depth_cue_strength, 0, 1, "a strength 0 … 1"));
    if (sd->depth_cue) {
      const std::string& v = sd->depth_cue->value;
      if (v == "none")
        s.depth_cue = DepthCue::kNone;
      else if (v == "fade")
        s.depth_cue = DepthCue::kFade;
      else if (v == "hue")
        s.depth_cue = DepthCue::kHue;
      else
        fail(sd->depth_cue->where,
             "unknown depth cue \"" + printable(v) + "\"; expected \"none\", \"fade\" or \"hue\"");
    }
    return s;
  }

  Trail trail(const TrailDescription& td, Eigen::Index vertex_count) const {
    Trail t;
    if (td.vertices.empty())
      fail(td.vertices_where,
           "\"vertices\" is empty; expected at least one vertex index to follow");
    for (const auto& v : td.vertices) {
      if (v.value < 0 || v.value >= vertex_count)
        fail(v.where, "trail vertex " + std::to_string(v.value) +
                          " is out of range; expected 0 … " + std::to_string(vertex_count - 1) +
                          " (the object has " + std::to_string(vertex_count) + " vertices)");
      t.vertices.push_back(static_cast<std::uint32_t>(v.value));
    }
    if (td.color) t.color = checked_color(*td.color);
    if (td.dot_radius)
      t.dot_radius_px =
          static_cast<float>(positive(*td.dot_radius, 64, "a dot radius > 0 and ≤ 64 pixels"));
    if (td.every)
      t.every = static_cast<int>(integer_in(*td.every, 1, kMaxFrames, "an integer ≥ 1"));
    if (td.length)
      t.length = static_cast<int>(
          integer_in(*td.length, 0, kMaxFrames, "an integer ≥ 0 (0: from the first frame)"));
    return t;
  }

  SceneObject object(const ObjectDescription& od, std::size_t index) {
    SceneObject o;
    const ShapeDescription& shape = od.shape;
    if (od.name) {
      o.name = od.name->value;
    } else {
      o.name = shape.file ? std::filesystem::path(shape.file->value).stem().string()
                          : to_string(shape.type.value);
      if (d_.objects.size() > 1) o.name += " " + std::to_string(index);
    }
    OffPolytope off_colors;  // an OFF file's colours per element (its mesh is o.mesh)
    if (shape.type.value == ShapeType::kPoints)
      o.mesh = point_mesh(shape, &o);
    else if (shape.type.value == ShapeType::kOff)
      o.mesh = off_mesh(shape, &off_colors);
    else
      o.mesh = mesh(shape);
    o.faced_shape = faced_shape(shape.type.value);
    if (shape.scale) {
      const double scale = positive(*shape.scale, 1e12, "a scale factor > 0");
      o.mesh.vertices *= scale;
    }
    if (shape.type.value == ShapeType::kGaussian) {
      o.gaussian = gaussian_path(shape, od.interpolation, od.ease);
      if (shape.sigma)
        o.gaussian_scale = positive(*shape.sigma, 1e6, "a number of standard deviations > 0");
      if (shape.gaussian_keys)
        for (const GaussianKeyDescription& k : *shape.gaussian_keys) note_frame(k.frame);
    }
    o.style = style(od.style);
    for (const TrailDescription& t : od.trails)
      o.trails.push_back(trail(t, o.mesh.vertices.cols()));
    faces_and_cells(od, o);
    per_element_colors(shape, od, off_colors, o);
    if (od.tour) {
      o.motion = tour_path(*od.tour, od);
    } else {
      o.motion = pose_path(od.keys, od.interpolation, od.ease);
      note_frames(od.keys);
    }
    return o;
  }

  // ---- colours per vertex, edge and face: an OFF file's, then the scene's -----------------------
  // The file's colours, each element without one in the style's colour; none when the file has
  // none (the style's colour for every element).
  static std::vector<LinearRgb> file_colors(const std::vector<std::optional<OffColor>>& colors,
                                            const LinearRgb& style_color) {
    std::vector<LinearRgb> out;
    out.reserve(colors.size());
    for (const std::optional<OffColor>& c : colors)
      out.push_back(c ? linear_from_srgb({c->r, c->g, c->b}) : style_color);
    return out;
  }

  // per_vertex_colors or per_edge_colors over `colors` (the file's, or empty): a list replaces
  // them all; a map sets the elements it lists, the others keeping the file's or the style's.
  struct ElementKind {
    const char* key;
    const char* element;   // "vertex"
    const char* elements;  // "vertices"
  };
  static void scene_colors(const ElementColorsDescription& d, std::size_t count,
                           const ElementKind& kind, const LinearRgb& style_color,
                           std::vector<LinearRgb>& colors) {
    const std::string key = kind.key, element = kind.element, elements = kind.elements;
    if (!d.is_map) {
      if (d.colors.size() != count)
        fail(d.where, "\"" + key + "\" has " + std::to_string(d.colors.size()) +
                          " colours; expected one per " + element + " (" + std::to_string(count) +
                          "), or a map {\"<index>\": colour, …} for some of them");
      colors.clear();
      colors.reserve(count);
      for (const Located<SrgbColor>& c : d.colors) colors.push_back(checked_color(c));
      return;
    }
    if (colors.empty()) colors.assign(count, style_color);
    for (std::size_t i = 0; i < d.indices.size(); ++i) {
      const Located<std::string>& index = d.indices[i];
      // At most 18 digits fit in an unsigned long long; more are out of range anyway.
      const unsigned long long k =
          index.value.size() > 18 ? ~0ull : std::stoull(index.value);  // decimal (parser)
      if (k >= count)
        fail(index.where, "\"" + key + "\" has the key \"" + printable(index.value) +
                              "\"; expected " +
                              (count == 0 ? "no keys"
                                          : (element == "edge" ? "an " : "a ") + element +
                                                " index 0 … " + std::to_string(count - 1)) +
                              " (the object has " + std::to_string(count) + " " + elements + ")");
      colors[k] = checked_color(d.colors[i]);
    }
  }

  // An OFF file's colours, then the scene's per_vertex_colors and per_edge_colors (which win).
  // Objects that draw their cells use neither: the shrunk cells replace the mesh, and cell_colors
  // colour them.
  void per_element_colors(const ShapeDescription& shape, const ObjectDescription& od,
                          const OffPolytope& file, SceneObject& o) const {
    if (draws_cells(od.style)) {
      if (shape.per_vertex_colors || shape.per_edge_colors)
        fail(
            shape.per_vertex_colors ? shape.per_vertex_colors->where : shape.per_edge_colors->where,
            "colours per vertex or edge cannot colour drawn cells (the shrunk cells replace the "
            "mesh); expected cell_colors instead");
      return;
    }
    // (Only an OFF shape has file colours; a point file's colours from data are set already.)
    if (!file.vertex_colors.empty())
      o.vertex_colors = file_colors(file.vertex_colors, o.style.vertex_color);
    if (!file.edge_colors.empty())
      o.edge_colors = file_colors(file.edge_colors, o.style.edge_color);
    // Face colours only for an object that draws its faces (face_opacity > 0), as faces are built
    // and drawn only then.
    if (!file.face_colors.empty() && o.style.face_opacity > 0)
      o.face_colors = file_colors(file.face_colors, o.style.face_color);
    if (shape.per_vertex_colors)
      scene_colors(*shape.per_vertex_colors, static_cast<std::size_t>(o.mesh.vertices.cols()),
                   {"per_vertex_colors", "vertex", "vertices"}, o.style.vertex_color,
                   o.vertex_colors);
    if (shape.per_edge_colors)
      scene_colors(*shape.per_edge_colors, o.mesh.edges.size(),
                   {"per_edge_colors", "edge", "edges"}, o.style.edge_color, o.edge_colors);
  }

  // ---- faces and cells (issue 14) ------------------------------------------------------------
  static bool draws_cells(const std::optional<StyleDescription>& sd) {
    return sd && (sd->cell_colors || sd->cell_shrink || sd->cells);
  }
  // The key that asks for cells, for messages.
  static SourceLocation cell_key_where(const StyleDescription& sd) {
    if (sd.cells) return sd.cells_where;
    if (sd.cell_colors) return sd.cell_colors_where;
    return sd.cell_shrink->where;
  }

  // Builds what the object draws: its faces when face_opacity > 0; with a cell key, its cells,
  // shrunk into a mesh of their own (geometry/shrunk_cells.h) that replaces the object's mesh.
  void faces_and_cells(const ObjectDescription& od, SceneObject& o) {
    const bool cells = draws_cells(od.style);
    if (!cells && o.style.face_opacity <= 0) return;
    const SourceLocation where = cells ? cell_key_where(*od.style) : od.style->face_opacity->where;
    try {
      ensure_faces(o, cells, d_.file, total_faces_);
    } catch (const InputError& e) {
      throw e.relocated(where);
    }
    if (!cells) {
      if (o.mesh.faces.empty())
        warnings_.push_back(where.to_string() + ": object '" + printable(o.name) +
                            "' has no faces, so face_opacity draws nothing; expected a polytope, "
                            "an OFF file with faces or a mesh with \"faces\"");
      // A file's or a mesh's faces, counted by the same rule as a generated polytope's (which
      // ensure_faces has checked before building them).
      const DrawnPolygons drawn = drawn_polygons(o.mesh);
      const std::string problem =
          o.faced_shape == FacedShape::kNone ? face_size_problem(drawn, total_faces_, 0) : "";
      if (!problem.empty())
        fail(where, "object '" + printable(o.name) + "' has " + problem +
                        "; expected fewer faces, or face_opacity 0");
      total_faces_ += drawn.polygons;
      return;
    }
    const StyleDescription& sd = *od.style;
    if (o.mesh.cells.empty())
      fail(where, "object '" + printable(o.name) +
                      "' has no cells; expected a polytope of dim ≥ 3, or an OFF file that "
                      "lists its cells (4OFF), for the cell keys");
    if (!od.trails.empty())
      fail(od.trails.front().where,
           "this object draws its cells, which replace its vertices by one shrunk copy per "
           "cell; expected no trails on it (put the trail on a second object without cell keys)");
    const std::size_t count = o.mesh.cells.size();
    std::vector<std::uint32_t> chosen;
    if (sd.cells) {
      if (sd.cells->empty())
        fail(sd.cells_where, "\"cells\" is empty; expected at least one cell index");
      std::vector<bool> seen(count, false);
      for (const Located<long long>& c : *sd.cells) {
        const auto i = static_cast<std::size_t>(
            integer_in(c, 0, static_cast<long long>(count) - 1,
                       "a cell index 0 … " + std::to_string(count - 1) + " (the object has " +
                           std::to_string(count) + " cells)"));
        if (seen[i])
          fail(c.where, "cell " + std::to_string(i) + " is listed twice; expected each once");
        seen[i] = true;
        chosen.push_back(static_cast<std::uint32_t>(i));
      }
    } else {
      for (std::size_t c = 0; c < count; ++c) chosen.push_back(static_cast<std::uint32_t>(c));
    }
    const double shrink =
        sd.cell_shrink
            ? check_number(*sd.cell_shrink, sd.cell_shrink->value >= 0 && sd.cell_shrink->value < 1,
                           "a shrink factor 0 ≤ s < 1 (0: cells touch)")
            : kDefaultCellShrink;
    std::vector<LinearRgb> palette;
    if (sd.cell_colors) {
      if (sd.cell_colors->empty())
        fail(sd.cell_colors_where,
             "\"cell_colors\" is empty; expected a palette of colours, or one per cell");
      for (const Located<SrgbColor>& c : *sd.cell_colors) palette.push_back(checked_color(c));
    } else {
      palette = okabe_ito_palette();
      palette.pop_back();  // black, the palette's last, would vanish on a dark background
    }
    // The shrunk copy's size: each chosen cell's distinct vertices, faces and sides.
    double vertices = 0, edges = 0;
    DrawnPolygons drawn;
    for (const std::uint32_t c : chosen)
      for (const std::uint32_t f : o.mesh.cells[c]) {
        drawn.polygons += 1;
        drawn.corners += static_cast<double>(o.mesh.faces[f].size());
      }
    vertices = drawn.corners;  // at most (each corner a vertex), an upper bound
    edges = drawn.corners;
    check_size({total_.vertices + vertices, total_.edges + edges}, where,
               "with its shrunk cells, the objects so far have");
    const std::string problem = face_size_problem(drawn, total_faces_, 0);
    if (!problem.empty())
      fail(where, "the shrunk cells have " + problem + "; expected fewer cells");
    ShrunkCells shrunk = shrink_cells(o.mesh, chosen, shrink);
    o.mesh = std::move(shrunk.mesh);
    o.faced_shape = FacedShape::kNone;  // the faces and cells are built
    o.face_colors.clear();
    for (const std::uint32_t c : shrunk.face_cell)
      o.face_colors.push_back(palette[c % palette.size()]);
    if (!od.style->face_opacity) o.style.face_opacity = kDefaultCellOpacity;
    total_faces_ += drawn_polygons(o.mesh).polygons;
  }

  // ---- camera, animation, image -------------------------------------------------------------
  std::vector<double> per_step(const std::optional<NumberList>& list, bool single, double fallback,
                               const char* what) const {
    const std::size_t steps = static_cast<std::size_t>(n_ - 2);
    std::vector<double> values(steps, fallback);
    if (!list) return values;
    const std::string expected = std::string("a ") + what + " > 0";
    if (single) {
      const double v = positive(list->values[0], 1e12, expected);
      std::fill(values.begin(), values.end(), v);
      return values;
    }
    if (list->values.size() != steps)
      fail(list->where,
           JsonDocument::value_name(list->where) + " lists " + std::to_string(list->values.size()) +
               " values; expected " + std::to_string(steps) +
               ", one per projection step n → n−1, …, 3 → 2 (n = " + std::to_string(n_) +
               "), or a single number for every step");
    for (std::size_t i = 0; i < steps; ++i) values[i] = positive(list->values[i], 1e12, expected);
    return values;
  }

  Camera camera(const CameraDescription& cd) {
    Camera c;
    if (cd.projection) {
      if (cd.projection->value == "perspective")
        c.kind = ProjectionKind::kPerspective;
      else if (cd.projection->value == "orthographic")
        c.kind = ProjectionKind::kOrthographic;
      else
        fail(cd.projection->where, "unknown projection \"" + printable(cd.projection->value) +
                                       "\"; expected \"perspective\" or \"orthographic\"");
    }
    const ProjectionStep defaults;
    const std::vector<double> f =
        per_step(cd.focal_length, cd.focal_length_single, defaults.focal_length, "focal length");
    const std::vector<double> e =
        per_step(cd.eye_distance, cd.eye_distance_single, defaults.eye_distance, "eye distance");
    for (std::size_t i = 0; i < f.size(); ++i) c.steps.push_back({f[i], e[i]});
    if (cd.scale) c.scale = positive(*cd.scale, 1e12, "\"fit\" or a scale > 0 (pixels per unit)");
    if (cd.margin)
      c.margin = check_number(*cd.margin, cd.margin->value >= 0 && cd.margin->value < 0.5,
                              "a margin 0 ≤ margin < 0.5 (a fraction of the shorter image side)");
    c.motion = pose_path(cd.keys, cd.interpolation, cd.ease);
    note_frames(cd.keys);
    return c;
  }

  AnimationSettings animation() const {
    AnimationSettings a;
    // Without "frames", the animation runs to the last key, so a scene need not repeat it.
    if (d_.animation && d_.animation->frames) {
      a.frame_count = static_cast<int>(integer_in(*d_.animation->frames, 1, kMaxFrames,
                                                  "an integer 1 … " + format_count(kMaxFrames)));
    } else {
      // With "loop", the last key is frame N ≡ frame 0, the first frame not rendered.
      const bool loop = d_.animation && d_.animation->loop && d_.animation->loop->value;
      const double frames = loop ? std::max(1.0, std::ceil(last_key_frame_))
                                 : std::max(0.0, std::ceil(last_key_frame_)) + 1;
      if (frames > kMaxFrames)
        fail(last_key_where_, "this key at frame " + number_text(last_key_frame_, 10) +
                                  " would make the animation " + number_text(frames, 10) +
                                  " frames long; expected the last key below frame " +
                                  format_count(kMaxFrames) +
                                  " (the most frames a scene may have), or an explicit "
                                  "\"animation\": {\"frames\": N}");
      a.frame_count = static_cast<int>(frames);
    }
    a.loop = d_.animation && d_.animation->loop && d_.animation->loop->value;
    if (d_.animation && d_.animation->fps)
      a.fps = number_in(*d_.animation->fps, kMinFps, kMaxFps,
                        "a number " + number_text(kMinFps, 10) + " … " + number_text(kMaxFps, 10) +
                            " (a GIF holds frames up to 655 s long; glTF times are floats)");
    return a;
  }

  ImageSettings image() const {
    ImageSettings im;
    if (!d_.image) return im;
    const ImageDescription& id = *d_.image;
    const std::string side = "an integer 1 … " + std::to_string(kMaxImageSide) + " pixels";
    if (id.width) im.width = static_cast<int>(integer_in(*id.width, 1, kMaxImageSide, side));
    if (id.height) im.height = static_cast<int>(integer_in(*id.height, 1, kMaxImageSide, side));
    if (const std::string problem = image_size_problem(im.width, im.height); !problem.empty())
      fail(id.width ? id.width->where : id.height->where,
           "the image is " + problem + "; expected a smaller image");
    if (id.antialias)
      im.antialias =
          static_cast<int>(integer_in(*id.antialias, 0, 3, "a quality 0 (none) … 3 (best)"));
    if (id.background) {
      for (const double x :
           {id.background->value.r, id.background->value.g, id.background->value.b})
        if (!(x >= 0 && x <= 1))
          fail(id.background->where, "\"background\" has the component " + number_text(x, 10) +
                                         "; expected sRGB components 0 … 1, or \"#rrggbb\"");
      im.background = linear_from_srgb(id.background->value);
    }
    if (id.background_alpha)
      im.background_alpha =
          static_cast<float>(number_in(*id.background_alpha, 0, 1, "an opacity 0 … 1"));
    return im;
  }

  const SceneDescription& d_;
  int threads_ = 0;  // for make_hypercube
  int n_ = 4;
  double last_key_frame_ = 0;
  SourceLocation last_key_where_;
  MeshSize total_;          // the objects built so far
  double total_faces_ = 0;  // the polygons they draw
  std::vector<std::string> warnings_;
};

}  // namespace

Scene build_scene(const SceneDescription& description, int threads) {
  return Builder(description, threads).build();
}

}  // namespace ndr
