#include <ndrender/core/input_file.h>
#include <ndrender/geometry/point_columns_reader.h>
#include <ndrender/math/guided_search.h>
#include <ndrender/math/plane_geodesic.h>
#include <ndrender/scene/point_data_style.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/shape_type.h>
#include <ndrender/scene/tour.h>
#include <ndrender/scene/tour_frames_builder.h>

#include <numbers>

namespace ndr {
namespace {

enum TourType { kGuided = 2, kLittle = 3, kLocal = 4 };

// The class of every point, from the point file's column `class` (categories in order of first
// appearance).
std::vector<std::uint32_t> point_classes(const BuildState& state, const ObjectDescription& od,
                                         const Located<std::string>& column) {
  const ShapeDescription& shape = od.shape;
  if (shape.type.value != ShapeType::kPoints || !shape.file)
    fail(column.where, "\"class\" names a column of a point file; expected a \"points\" shape");
  const std::filesystem::path p(shape.file->value);
  const std::filesystem::path path =
      p.is_absolute() ? p : std::filesystem::path(state.description.directory) / p;
  const std::string text =
      read_input_file(path, "point file", shape.file->where, kMaxMeshFileBytes);
  PointColumnsRequest request = point_columns_request(shape, state.dim);
  request.color_by = ColumnName{column.value, column.where};
  request.color_categories = true;
  request.size_by.reset();
  const PointColumns columns = parse_point_columns(text, path.string(), request);
  if (columns.categories.size() < 2)
    fail(column.where, "the column '" + column.value + "' has " +
                           std::to_string(columns.categories.size()) +
                           " class; expected at least 2 classes to separate");
  return columns.color_category;
}

TourFrames guided(const BuildState& state, const TourDescription& t, const ObjectDescription& od,
                  const Eigen::MatrixXd& points, int d) {
  const auto index = static_cast<PursuitIndex>(name_index_or(t.index, scene_key::kTourIndex));
  std::vector<std::uint32_t> classes;
  const bool discriminant = index == PursuitIndex::kLda || index == PursuitIndex::kPda;
  if (discriminant && !t.class_column)
    fail(t.index->where, "the index \"" + t.index->value +
                             "\" separates classes; expected \"class\": the point file's column "
                             "that names each point's class");
  if (discriminant) classes = point_classes(state, od, *t.class_column);
  if (points.cols() < 2) fail(t.where, "a guided tour needs at least 2 points to score");
  const long long count = checked(*t.target_count, scene_key::kTourTargets);
  PortableRandom random(
      static_cast<std::uint64_t>(value_or<long long>(t.seed, scene_key::kTourSeed)));
  TourFrames out;
  out.start = haar_rotation(state.dim, random);
  const ProjectionPursuit pursuit(index, standardised(points), std::move(classes));
  for (GuidedTarget& g :
       guided_targets(pursuit, projection_frame(out.start, d), static_cast<int>(count), random)) {
    out.frames.push_back(std::move(g.frame));
    out.index.push_back(g.index);
  }
  out.index_name = std::string(scene_key::kTourIndexNames[static_cast<int>(index)]);
  return out;
}

TourFrames little(int n, int d) {
  TourFrames out;
  out.start = Eigen::MatrixXd::Identity(n, n);
  std::vector<int> axes(static_cast<std::size_t>(d));
  for (int i = 0; i < d; ++i) axes[static_cast<std::size_t>(i)] = i;
  while (true) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n, d);
    for (int i = 0; i < d; ++i) f(axes[static_cast<std::size_t>(i)], i) = 1;
    out.frames.push_back(std::move(f));
    // The next combination in lexicographic order.
    int i = d - 1;
    while (i >= 0 && axes[static_cast<std::size_t>(i)] == n - d + i) --i;
    if (i < 0) break;
    ++axes[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < d; ++j)
      axes[static_cast<std::size_t>(j)] = axes[static_cast<std::size_t>(j - 1)] + 1;
  }
  return out;
}

TourFrames local(const TourDescription& t, int n, int d) {
  PortableRandom random(
      static_cast<std::uint64_t>(value_or<long long>(t.seed, scene_key::kTourSeed)));
  const long long count = checked(*t.target_count, scene_key::kTourTargets);
  const double angle = value_or<double>(t.angle, scene_key::kTourAngle) * std::numbers::pi / 180.0;
  TourFrames out;
  out.start = haar_rotation(n, random);
  const Eigen::MatrixXd home = projection_frame(out.start, d);
  for (long long m = 0; m < count; ++m) {
    if (m % 2 == 0) {
      out.frames.push_back(home);
      continue;
    }
    const PlaneGeodesic away(home, random_frame(n, d, random));
    out.frames.push_back(away.length() > 0 ? away.frame(angle / away.length()) : home);
  }
  return out;
}

}  // namespace

TourFrames tour_frames(const BuildState& state, const TourDescription& t,
                       const ObjectDescription& od, const Eigen::MatrixXd& points, int d) {
  const int type = name_index(t.type, scene_key::kTourType);
  if (type != kLittle && !t.target_count)
    fail(t.where,
         "this " + t.type.value + " tour has no \"targets\"; expected \"targets\": K, " +
             (type == kGuided ? "the most targets to climb through" : "the number of targets"));
  if (type == kLittle && (t.target_count || !t.targets.empty()))
    fail(t.targets_where, "a little tour visits every axis plane; expected no \"targets\"");
  if (!t.targets.empty())
    fail(t.targets_where, "a " + t.type.value +
                              " tour's \"targets\" is a number; expected "
                              "\"targets\": K (for a list of poses, use \"type\": \"planned\")");
  if (type == kGuided) return guided(state, t, od, points, d);
  if (type == kLittle) return little(state.dim, d);
  return local(t, state.dim, d);
}

}  // namespace ndr
