#pragma once
// SceneValueCheck: the scene builder's checks of single values. Each failure is an InputError at
// the value, in one form: "<key> is <v>; expected <…>" for a number out of range, "unknown <what>
// "<v>"; expected …" for a name. The bounds, phrases and defaults of the table's keys come from
// scene_key_table.h; the other checks here take their range from the caller (an axis 0 … n − 1),
// or check sRGB colours and the vectors and square matrices of the scene's dimension.

#include <ndrender/core/join_names.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>
#include <ndrender/scene/scene_key_table.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ndr {

[[noreturn]] void fail(const SourceLocation& where, const std::string& message);

// "<key> is <v>; expected <expected>" unless `ok`; the value otherwise.
double check_number(const Located<double>& v, bool ok, const std::string& expected);
long long integer_in(const Located<long long>& v, long long lo, long long hi,
                     const std::string& expected);

// The value, checked against the key's bounds (and multiple, for an integer).
double checked(const Located<double>& v, const SceneKey& key);
long long checked(const Located<long long>& v, const SceneKey& key);
// The checked value, or the key's default when the field is absent.
template <class T>
T value_or(const Field<double>& f, const SceneKey& key) {
  return f ? static_cast<T>(checked(*f, key)) : key.fallback<T>();
}
template <class T>
T value_or(const Field<long long>& f, const SceneKey& key) {
  return f ? static_cast<T>(checked(*f, key)) : key.fallback<T>();
}
bool value_or(const Field<bool>& f, const SceneKey& key);
// The index of the value in the key's names.
int name_index(const Located<std::string>& v, const SceneKey& key);
int name_index_or(const Field<std::string>& f, const SceneKey& key);
// "interpolation" (kObjectInterpolation or kCameraInterpolation).
RotationInterpolation interpolation_from(const Field<std::string>& f, const SceneKey& key);

LinearRgb linear_from_srgb(const SrgbColor& c);
// A colour from the scene in linear light, its sRGB components checked to lie in 0 … 1.
LinearRgb checked_color(const Located<SrgbColor>& c);

// n numbers; `what` ("the mean") goes into the message.
Eigen::VectorXd dim_vector(const NumberList& list, int n, const std::string& what);
// n rows of n numbers; `what`: "a covariance matrix".
Eigen::MatrixXd square_matrix(const MatrixDescription& m, int n, const std::string& what);

}  // namespace ndr
