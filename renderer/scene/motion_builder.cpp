#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/motion_builder.h>

#include <cmath>
#include <map>
#include <utility>

namespace ndr {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<TurnPlane> planes(int n, const PlaneAngleListDescription& list, double to_radians) {
  std::vector<TurnPlane> out;
  const std::string axes = "an axis 0 … " + std::to_string(n - 1) +
                           " (axes are numbered from 0; dim is " + std::to_string(n) + ")";
  for (const PlaneAngleDescription& p : list.planes) {
    for (const auto& [axis, where] : {std::pair{p.i, p.i_where}, std::pair{p.j, p.j_where}})
      if (axis < 0 || axis >= n)
        throw InputError(where, JsonDocument::value_name(where) + " is " + std::to_string(axis) +
                                    "; expected " + axes);
    if (p.i == p.j)
      throw InputError(p.where, "this plane is [" + std::to_string(p.i) + ", " +
                                    std::to_string(p.j) + "]; expected two different axes");
    if (!(std::abs(p.angle) <= 1e9))
      throw InputError(p.where, "this angle is " + number_text(p.angle, 10) +
                                    "; expected a number of at most 1e9 in magnitude");
    out.push_back({static_cast<int>(p.i), static_cast<int>(p.j), p.angle * to_radians});
  }
  return out;
}

// The plane angles of a "rotations" list, in degrees: planes (i < j) → summed angle.
std::map<std::pair<long long, long long>, double> plane_angles(const PoseKeyDescription& k) {
  std::map<std::pair<long long, long long>, double> out;
  if (!k.rotations) return out;
  for (const PlaneRotationDescription& r : *k.rotations) {
    const long long i = r.i.value, j = r.j.value;
    if (i < j)
      out[{i, j}] += r.degrees.value;
    else
      out[{j, i}] -= r.degrees.value;
  }
  return out;
}

std::string angle_text(double degrees) { return number_text(degrees, 10); }

}  // namespace

Easing build_easing(const EaseDescription& e) {
  const std::string expected =
      "\"linear\", \"smooth\", \"ease-in\", \"ease-out\", \"ease-in-out\", or a cubic Bézier "
      "[x1, y1, x2, y2] with x1 and x2 in 0 … 1";
  if (e.name) {
    if (const auto easing = Easing::from_name(*e.name)) return *easing;
    throw InputError(e.where,
                     "unknown easing \"" + printable(*e.name) + "\"; expected " + expected);
  }
  if (e.bezier.size() != 4)
    throw InputError(e.where, JsonDocument::value_name(e.where) + " has " +
                                  std::to_string(e.bezier.size()) + " numbers; expected " +
                                  expected);
  for (const int k : {0, 2})
    if (!(e.bezier[k] >= 0 && e.bezier[k] <= 1))
      throw InputError(e.where, "x" + std::to_string(k / 2 + 1) + " of " +
                                    JsonDocument::value_name(e.where) + " is " +
                                    number_text(e.bezier[k], 10) + "; expected " + expected +
                                    " (so that the timing never runs backwards)");
  for (const int k : {1, 3})
    if (!(std::abs(e.bezier[k]) <= 1e6))
      throw InputError(e.where, "y" + std::to_string(k / 2 + 1) + " of " +
                                    JsonDocument::value_name(e.where) + " is " +
                                    number_text(e.bezier[k], 10) +
                                    "; expected a number of at most 1e6 in magnitude");
  return Easing::cubic_bezier(e.bezier[0], e.bezier[1], e.bezier[2], e.bezier[3]);
}

Easing easing_or(const std::optional<EaseDescription>& own,
                 const std::optional<EaseDescription>& fallback) {
  if (own) return build_easing(*own);
  if (fallback) return build_easing(*fallback);
  return Easing();
}

RelativeTurn build_turn(int n, const PlaneAngleListDescription& turn) {
  return RelativeTurn(n, planes(n, turn, kPi / 180));
}

RelativeTurn build_spin(int n, const PlaneAngleListDescription& spin) {
  return RelativeTurn(n, planes(n, spin, 2 * kPi));
}

std::optional<std::string> unreachable_rotation_warning(const PoseKeyDescription& previous,
                                                        const PoseKeyDescription& key,
                                                        bool poses_equal) {
  if (previous.matrix || previous.turn || key.matrix || key.turn) return std::nullopt;
  auto before = plane_angles(previous);
  const auto after = plane_angles(key);
  for (const auto& entry : after) before.try_emplace(entry.first, 0.0);
  std::string turn, too_far;
  bool differs = false;
  for (const auto& [plane, angle_before] : before) {
    const auto it = after.find(plane);
    const double change = (it == after.end() ? 0.0 : it->second) - angle_before;
    if (change == 0.0) continue;
    differs = true;
    const std::string p = std::to_string(plane.first) + ", " + std::to_string(plane.second);
    turn += std::string(turn.empty() ? "" : ", ") + "[" + p + ", " + angle_text(change) + "]";
    if (std::abs(change) > 180 && too_far.empty())
      too_far = "the angle in plane [" + p + "] changes by " + angle_text(change) + "°";
  }
  if (!differs || (too_far.empty() && !poses_equal)) return std::nullopt;
  const SourceLocation& where = key.rotations ? key.rotations_where : key.where;
  const std::string frame = "(frame " + number_text(previous.frame.value, 10) + ")";
  const std::string what =
      too_far.empty()
          ? "the pose equals the previous key's " + frame +
                " while its angles differ, so the object does not move between them"
          : too_far + " from the previous key " + frame +
                ", but between two poses the geodesic turns each plane by at most 180°, so the "
                "object does not turn that way";
  return where.to_string() + ": " + what + "; to turn by these angles, write \"turn\": [" + turn +
         "] instead of \"rotations\" in this key";
}

}  // namespace ndr
