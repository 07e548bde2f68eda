#include <ndrender/core/number_text.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <ndrender/scene/gaussian_builder.h>
#include <ndrender/scene/motion_builder.h>
#include <ndrender/scene/pose_path_builder.h>
#include <ndrender/scene/scene_value_check.h>

#include <algorithm>

namespace ndr {
namespace {

// Symmetry of a covariance, relative to its largest entry: hand-typed values are symmetric
// exactly or not at all, so this only absorbs rounding in generated files.
constexpr double kCovarianceSymmetryTolerance = 1e-9;

Eigen::MatrixXd covariance(const MatrixDescription& m, bool diagonal, int n) {
  Eigen::MatrixXd cov;
  if (diagonal) {
    cov = dim_vector(m.rows[0], n, "one variance per axis").asDiagonal();
  } else {
    cov = square_matrix(m, n, "a covariance matrix");
    const double scale = cov.cwiseAbs().maxCoeff();
    const double asymmetry = (cov - cov.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > kCovarianceSymmetryTolerance * scale)
      fail(m.where, "the covariance is not symmetric (max|Σ − Σᵀ| = " + number_text(asymmetry, 10) +
                        "); expected a symmetric positive-definite matrix");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(cov, Eigen::EigenvaluesOnly);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0))
    fail(m.where, "the covariance is not positive definite (smallest eigenvalue " +
                      number_text(eigen.eigenvalues().minCoeff()) +
                      "); expected a symmetric positive-definite matrix (every variance > 0)");
  return cov;
}

GaussianMethod gaussian_method(const Field<std::string>& f) {
  if (!f) return GaussianMethod::kPaper;
  const std::vector<std::string> names = gaussian_method_names();
  if (std::find(names.begin(), names.end(), f->value) == names.end())
    fail(f->where, "unknown Gaussian method \"" + printable(f->value) + "\"; expected one of " +
                       join_names(names));
  return parse_gaussian_method(f->value);
}

// The Gaussian's keys, or its one fixed mean and covariance as a key at frame 0.
std::vector<GaussianKey> gaussian_keys(const ShapeDescription& shape,
                                       const std::optional<EaseDescription>& ease, int n) {
  std::vector<GaussianKey> keys;
  if (!shape.gaussian_keys) {
    if (!shape.mean || !shape.cov)
      fail(shape.where, std::string("this Gaussian has no \"") +
                            (shape.mean  ? "cov"
                             : shape.cov ? "mean"
                                         : "keys") +
                            "\"; expected \"keys\": [{\"frame\", \"mean\", \"cov\"}, …], or a "
                            "fixed \"mean\" and \"cov\"");
    keys.push_back({0, Gaussian{dim_vector(*shape.mean, n, "the mean"),
                                covariance(*shape.cov, shape.cov_is_diagonal, n)}});
    return keys;
  }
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
    keys.push_back(
        {k.frame.value,
         Gaussian{dim_vector(k.mean, n, "the mean"), covariance(k.cov, k.cov_is_diagonal, n)},
         easing_or(k.ease, ease)});
    previous = &k;
  }
  return keys;
}

}  // namespace

// The object's "interpolation" applies to its Gaussian keys too (scenes/README.md).
GaussianPath gaussian_path(const BuildState& state, const ShapeDescription& shape,
                           const Field<std::string>& interpolation,
                           const std::optional<EaseDescription>& ease) {
  std::vector<GaussianKey> keys = gaussian_keys(shape, ease, state.dim);
  const GaussianMethod method = gaussian_method(shape.method);
  // With one or two keys every scheme is the geodesic, which every method has.
  const RotationInterpolation scheme =
      keys.size() > 2 ? interpolation_from(interpolation, scene_key::kObjectInterpolation)
                      : RotationInterpolation::kGeodesic;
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

}  // namespace ndr
