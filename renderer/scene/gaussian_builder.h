#pragma once
// GaussianBuilder: a "gaussian" shape → its GaussianPath (math/gaussian_path.h): its keys, or one
// fixed "mean" and "cov", each covariance checked symmetric (to rounding) and positive definite,
// interpolated by its "method" and, with three keys or more, by the object's "interpolation"
// (a spline follows the keys' axes, which only "paper" and "paper-matched" have).

#include <ndrender/math/gaussian_path.h>
#include <ndrender/scene/build_state.h>

#include <optional>

namespace ndr {

GaussianPath gaussian_path(const BuildState& state, const ShapeDescription& shape,
                           const Field<std::string>& interpolation,
                           const std::optional<EaseDescription>& ease);

}  // namespace ndr
