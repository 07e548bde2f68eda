#include <ndrender/core/number_text.h>
#include <ndrender/math/rotation_check.h>
#include <ndrender/scene/motion_builder.h>
#include <ndrender/scene/plane_rotation.h>
#include <ndrender/scene/pose_path_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/shape_type.h>
#include <ndrender/scene/tour.h>
#include <ndrender/scene/tour_frames_builder.h>

#include <algorithm>
#include <numbers>

namespace ndr {
namespace {

// Scene matrices are typed by hand, often to 6 or 7 digits (cos 45° = 0.7071068): accept an
// orthogonality residual up to 1e-6·n and snap the matrix to the nearest rotation, so that every
// key is exactly in SO(n) for the interpolation. Anything farther off is an error.
constexpr RotationTolerance kSceneRotationTolerance{1e-6};

Eigen::MatrixXd matrix_rotation(const MatrixDescription& matrix, int n) {
  const Eigen::MatrixXd m = square_matrix(matrix, n, "an n×n rotation matrix");
  try {
    check_rotation(m, kSceneRotationTolerance, {});
  } catch (const RotationError& e) {
    throw RotationError(e.kind(), matrix.where,
                        e.message() +
                            "; expected a rotation matrix (R Rᵀ = I and det R = +1, to "
                            "1e-6·n), or give the pose as \"rotations\"",
                        e.residual());
  }
  return nearest_rotation(m, matrix.where);
}

Eigen::MatrixXd key_rotation(const PoseKeyDescription& k, int n) {
  if (k.matrix && k.rotations)
    fail(k.rotations_where,
         "this key has both \"matrix\" and \"rotations\"; expected one of them (or neither, for "
         "the identity)");
  if (k.matrix) return matrix_rotation(*k.matrix, n);
  std::vector<PlaneRotation> planes;
  if (k.rotations)
    for (const PlaneRotationDescription& r : *k.rotations) {
      const std::string axes = "an axis 0 … " + std::to_string(n - 1) +
                               " (axes are numbered from 0; dim is " + std::to_string(n) + ")";
      const int i = static_cast<int>(integer_in(r.i, 0, n - 1, axes));
      const int j = static_cast<int>(integer_in(r.j, 0, n - 1, axes));
      if (i == j)
        fail(r.where, "this rotation's plane is [" + std::to_string(i) + ", " + std::to_string(j) +
                          "]; expected two different axes");
      planes.push_back({i, j, r.degrees.value});
    }
  return compose_plane_rotations(n, planes);
}

// Motion beyond the paper: relative turns and easing (motion_builder.h).
PoseKey motion_key(const PoseKeyDescription& k, const PoseKeyDescription* previous,
                   const std::optional<EaseDescription>& ease, int n) {
  PoseKey key{k.frame.value, Pose{Eigen::MatrixXd(), Eigen::VectorXd::Zero(n)}};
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
    key.turn = build_turn(n, *k.turn);
  } else {
    key.pose.rotation = key_rotation(k, n);
  }
  if (k.translation) key.pose.translation = dim_vector(*k.translation, n, "the translation");
  key.ease = easing_or(k.ease, ease);
  return key;
}

void warn_unreachable(BuildState& state, const PoseKeyDescription& previous,
                      const PoseKeyDescription& key, const Eigen::MatrixXd& ra,
                      const Eigen::MatrixXd& rb) {
  if (ra.size() == 0) return;  // after a relative key: its pose is known to PosePath only
  // Equal poses: the keys' rotations agree to rounding (both are snapped rotations).
  const bool equal = (ra - rb).cwiseAbs().maxCoeff() <= 1e-9;
  if (auto w = unreachable_rotation_warning(previous, key, equal)) state.warnings.push_back(*w);
}

// A tour's targets: the listed poses (planned) or Haar-random ones (grand).
std::vector<Eigen::MatrixXd> tour_targets(const TourDescription& t, bool planned, int n,
                                          RotationInterpolation method) {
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
    for (const PoseKeyDescription& k : t.targets) targets.push_back(key_rotation(k, n));
    return targets;
  }
  if (!t.target_count)
    fail(t.where,
         "this grand tour has no \"targets\"; expected \"targets\": K, the number "
         "of random poses to visit");
  if (!t.targets.empty())
    fail(t.targets_where,
         "a grand tour's \"targets\" is a number; expected \"targets\": K "
         "(for a list of poses, use \"type\": \"planned\")");
  const int count = static_cast<int>(checked(*t.target_count, scene_key::kTourTargets));
  // Before any target is drawn: a 64-D tour of 100 000 targets would hold 39 GiB of keys.
  if (const std::string problem = pose_path_size_problem(n, count + 1.0, method); !problem.empty())
    fail(t.target_count->where,
         "this tour makes " + problem + "; expected fewer targets (or fewer dimensions)");
  const long long seed = value_or<long long>(t.seed, scene_key::kTourSeed);
  return grand_tour_targets(n, count, static_cast<std::uint64_t>(seed));
}

// How a tour moves: its path (rotations or planes, and the frame's dimension d) and its timing.
struct TourPlan {
  bool planes = false;
  int frame_dim =
      2;  // d: 2 for an orthographic picture, else 3 (the 3-D view before the last step)
  TourTiming timing;
};

TourPlan tour_plan(const BuildState& state, const TourDescription& t, const ObjectDescription& od) {
  const SceneDescription& d = state.description;
  const bool orthographic =
      d.camera && name_index_or(d.camera->projection, scene_key::kProjection) == 1;
  TourPlan plan;
  plan.frame_dim = orthographic ? 2 : 3;
  const bool points = od.shape.type.value == ShapeType::kPoints;
  plan.planes = t.path ? name_index(*t.path, scene_key::kTourPath) == 1
                       : orthographic && points && state.dim > plan.frame_dim;
  if (plan.planes && state.dim <= plan.frame_dim)
    fail(t.path->where, "a plane tour in " + std::to_string(state.dim) + "-D moves the " +
                            std::to_string(plan.frame_dim) + "-D view of a " +
                            (orthographic ? "orthographic" : "perspective") +
                            " camera, which already shows every axis; expected \"dim\" above " +
                            std::to_string(plan.frame_dim) + " (or \"path\": \"rotations\")");
  if (plan.planes && od.interpolation &&
      interpolation_from(od.interpolation, scene_key::kObjectInterpolation) !=
          RotationInterpolation::kGeodesic)
    fail(od.interpolation->where,
         "a plane tour moves along the planes' geodesic; expected no \"interpolation\" (or "
         "\"geodesic\"), or \"path\": \"rotations\" for a spline through the poses");
  if (t.angular_speed && t.frames_per_target)
    fail(t.angular_speed->where,
         "this tour has both \"angular_speed\" and \"frames_per_target\"; expected one of "
         "them (a speed times each step by its length, frames_per_target gives every step the "
         "same frames)");
  if (t.angular_speed) {
    const double fps = d.animation ? value_or<double>(d.animation->fps, scene_key::kFps)
                                   : scene_key::kFps.fallback<double>();
    plan.timing.radians_per_frame =
        checked(*t.angular_speed, scene_key::kAngularSpeed) * std::numbers::pi / 180.0 / fps;
  } else {
    plan.timing.frames_per_target = value_or<int>(t.frames_per_target, scene_key::kFramesPerTarget);
  }
  return plan;
}

// Before the path is made: the splines cut every turn into steps of 90°, so that a turn of 10⁸°
// would make 1.1 M keys (pose_path.h, the memory model).
void check_path_size(const std::vector<PoseKey>& keys, RotationInterpolation method, int n,
                     const SourceLocation& where) {
  double count = static_cast<double>(keys.size());
  if (method != RotationInterpolation::kGeodesic) {
    std::vector<double> angles;
    for (const PoseKey& k : keys) angles.push_back(k.turn ? k.turn->largest_angle() : 0.0);
    count = spline_key_count(angles);
  }
  const std::string problem = pose_path_size_problem(n, count, method);
  if (problem.empty()) return;
  fail(where, "these keys make " + problem +
                  (method == RotationInterpolation::kGeodesic
                       ? "; expected fewer keys"
                       : " (the " + to_string(method) +
                             " spline cuts each turn into steps of 90°); expected smaller "
                             "turns, fewer keys or \"interpolation\": \"geodesic\""));
}

}  // namespace

void check_increasing(const Located<double>& frame, const Located<double>& previous) {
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

PosePath pose_path(BuildState& state, const std::optional<KeyListDescription>& keys,
                   const Field<std::string>& interpolation, const SceneKey& interpolation_key,
                   const std::optional<EaseDescription>& ease) {
  const int n = state.dim;
  const RotationInterpolation method = interpolation_from(interpolation, interpolation_key);
  std::vector<PoseKey> out;
  if (keys) {
    const PoseKeyDescription* previous = nullptr;
    for (const PoseKeyDescription& k : keys->keys) {
      if (previous) check_increasing(k.frame, previous->frame);
      PoseKey key = motion_key(k, previous, ease, n);
      if (previous && !k.turn)
        warn_unreachable(state, *previous, k, out.back().pose.rotation, key.pose.rotation);
      out.push_back(std::move(key));
      previous = &k;
    }
  }
  // No keys: one identity key, so that every path answers at() in the scene's dimension.
  if (out.empty()) out.push_back({0, Pose::identity(n)});
  check_path_size(out, method, n, keys ? keys->where : SourceLocation{});
  try {
    return PosePath(std::move(out), method);
  } catch (const InputError& e) {
    throw e.relocated(keys ? keys->where : SourceLocation{state.description.file, 0, 0, {}});
  }
}

PosePath tour_path(BuildState& state, const TourDescription& t, const ObjectDescription& od,
                   const Eigen::MatrixXd& points, TourRecord* record) {
  if (od.keys)
    fail(t.where,
         "this object has both \"tour\" and \"keys\"; expected one of them (a tour "
         "makes the keys)");
  const int type = name_index(t.type, scene_key::kTourType);
  TourPlan plan = tour_plan(state, t, od);
  const bool chooses_planes = type >= 2;  // guided, little, local
  if (chooses_planes && t.path && !plan.planes)
    fail(t.path->where, "a " + t.type.value +
                            " tour chooses planes; expected \"path\": \"planes\" (or no "
                            "\"path\")");
  if (chooses_planes && state.dim <= plan.frame_dim)
    fail(t.type.where, "a " + t.type.value + " tour in " + std::to_string(state.dim) +
                           "-D has no plane to choose; expected \"dim\" above " +
                           std::to_string(plan.frame_dim));
  const RotationInterpolation method =
      interpolation_from(od.interpolation, scene_key::kObjectInterpolation);
  const bool loop = state.loops();
  const Easing ease = easing_or(std::nullopt, od.ease);
  std::vector<PoseKey> keys;
  if (chooses_planes) {
    TourFrames frames = tour_frames(state, t, od, points, plan.frame_dim);
    if (record) {
      record->index = frames.index;
      record->index_name = frames.index_name;
    }
    try {
      keys = plane_tour_keys(frames.start, frames.frames, plan.timing, loop, ease);
    } catch (const InputError& e) {
      throw e.relocated(t.where);
    }
  } else {
    const std::vector<Eigen::MatrixXd> targets = tour_targets(t, type == 1, state.dim, method);
    try {
      keys = plan.planes ? plane_tour_keys(targets, plan.frame_dim, plan.timing, loop, ease)
                         : tour_keys(targets, plan.timing, loop, ease);
    } catch (const InputError& e) {
      throw e.relocated(t.where);
    }
  }
  const double last = keys.back().time;
  if (last > kMaxFrames)
    fail(t.where, "this tour ends at frame " + number_text(last, 10) + "; expected at most " +
                      format_count(kMaxFrames) +
                      " frames (fewer targets, fewer frames_per_target or a faster "
                      "angular_speed)");
  state.note_frame({last, t.where});
  try {
    check_path_size(keys, method, state.dim, t.where);
    return PosePath(std::move(keys), method);
  } catch (const InputError& e) {
    throw e.relocated(t.where);
  }
}

void apply_spins(const BuildState& state, Scene& s) {
  const double period =
      s.animation.loop ? s.animation.frame_count : std::max(1, s.animation.frame_count - 1);
  const auto spin = [&](const std::optional<PlaneAngleListDescription>& d, PosePath& motion) {
    if (d) motion.set_spin({build_spin(state.dim, *d), period});
  };
  const SceneDescription& d = state.description;
  for (std::size_t i = 0; i < d.objects.size(); ++i) spin(d.objects[i].spin, s.objects[i].motion);
  if (d.camera) spin(d.camera->spin, s.camera.motion);
}

}  // namespace ndr
