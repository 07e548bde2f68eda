// viewer_motion: pose paths for the HTML viewer, as keys and decompositions or as frames.
#include <ndrender/export/json_object.h>
#include <ndrender/export/viewer_motion.h>

namespace ndr {
namespace {

json planes(const Eigen::MatrixXd& basis, const Eigen::VectorXd& angles, ViewerBlob& blob) {
  return json_object(
      {{"B", blob.add_matrix(basis)},
       {"angles", std::vector<double>(angles.data(), angles.data() + angles.size())}});
}

json ease_json(const Easing& ease) {
  switch (ease.kind()) {
    case Easing::Kind::kLinear:
      return "linear";
    case Easing::Kind::kSmooth:
      return "smooth";
    case Easing::Kind::kCubicBezier:
      break;
  }
  const auto c = ease.control_points();
  return std::vector<double>(c.begin(), c.end());
}

// The segment a → b as PosePath's constructor decomposes it (the same calls, so the same planes).
json segment_json(const PoseKey& a, const PoseKey& b, ViewerBlob& blob) {
  if (b.turn) return planes(b.turn->basis(), b.turn->angles(), blob);
  RotationTolerance tolerance;  // as PosePath: the product of two rotations within the tolerance
  tolerance.orthogonality *= 3;
  const RotationPower relative(b.pose.rotation * a.pose.rotation.transpose(), tolerance);
  const int p = relative.rotating_planes();
  return planes(relative.rotating_basis(), relative.angles().head(p), blob);
}

json keyed_path(const PosePath& path, ViewerBlob& blob) {
  nlohmann::ordered_json keys = nlohmann::ordered_json::array(),
                         segments = nlohmann::ordered_json::array();
  const std::vector<PoseKey>& k = path.keys();
  for (std::size_t i = 0; i < k.size(); ++i) {
    const Eigen::VectorXd& t = k[i].pose.translation;
    keys.push_back(json_object({{"t", k[i].time},
                                {"R", blob.add_matrix(k[i].pose.rotation)},
                                {"T", std::vector<double>(t.data(), t.data() + t.size())},
                                {"ease", ease_json(k[i].ease)}}));
    if (i > 0) segments.push_back(segment_json(k[i - 1], k[i], blob));
  }
  nlohmann::ordered_json out = json_object({{"keys", keys}, {"segments", segments}});
  if (path.spin() && path.spin()->generator.angles().size() > 0) {
    const PoseSpin& s = *path.spin();
    out["spin"] = planes(s.generator.basis(), s.generator.angles(), blob);
    out["spin"]["period"] = s.period;
  }
  return out;
}

}  // namespace

bool viewer_evaluates(const PosePath& path) {
  return path.method() == RotationInterpolation::kGeodesic || path.keys().size() < 2;
}

json viewer_path(const PosePath& path, int n, int first, int last, ViewerBlob& blob) {
  const bool spins = path.spin() && path.spin()->generator.angles().size() > 0;
  if (path.keys().empty() && !spins) return nullptr;
  if (viewer_evaluates(path)) return keyed_path(path, blob);
  std::vector<double> rotations, translations;
  for (int f = first; f <= last; ++f) {
    const Pose pose = path.at(f, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) rotations.push_back(pose.rotation(i, j));
    translations.insert(translations.end(), pose.translation.data(), pose.translation.data() + n);
  }
  return json_object({{"first", first},
                      {"count", last - first + 1},
                      {"R", blob.add(rotations)},
                      {"T", blob.add(translations)}});
}

}  // namespace ndr
