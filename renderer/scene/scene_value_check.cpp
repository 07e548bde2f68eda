#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/scene_value_check.h>

#include <cmath>

namespace ndr {

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
  throw InputError(where, message);
}

double check_number(const Located<double>& v, bool ok, const std::string& expected) {
  if (!ok)
    fail(v.where, JsonDocument::value_name(v.where) + " is " + number_text(v.value, 10) +
                      "; expected " + expected);
  return v.value;
}

long long integer_in(const Located<long long>& v, long long lo, long long hi,
                     const std::string& expected) {
  if (v.value < lo || v.value > hi)
    fail(v.where, JsonDocument::value_name(v.where) + " is " + std::to_string(v.value) +
                      "; expected " + expected);
  return v.value;
}

double checked(const Located<double>& v, const SceneKey& key) {
  NDR_DCHECK(key.type == SceneKeyType::kNumber);
  return check_number(v, key.admits(v.value), std::string(key.range_expected));
}

long long checked(const Located<long long>& v, const SceneKey& key) {
  NDR_DCHECK(key.type == SceneKeyType::kInteger);
  // The integer's bounds are whole numbers within ±2^62, exact as doubles and as long longs.
  const auto lo = static_cast<long long>(key.low->value) + (key.low->exclusive ? 1 : 0);
  const auto hi = static_cast<long long>(key.high->value) - (key.high->exclusive ? 1 : 0);
  return integer_in(v, lo, hi, std::string(key.range_expected));
}

bool value_or(const Field<bool>& f, const SceneKey& key) {
  NDR_DCHECK(key.type == SceneKeyType::kBoolean);
  return f ? f->value : key.fallback<bool>();
}

int name_index(const Located<std::string>& v, const SceneKey& key) {
  NDR_DCHECK(key.type == SceneKeyType::kName);
  for (std::size_t i = 0; i < key.names.size(); ++i)
    if (v.value == key.names[i]) return static_cast<int>(i);
  std::string expected(key.range_expected);
  if (expected.empty()) {
    expected = "one of ";
    for (std::size_t i = 0; i < key.names.size(); ++i)
      expected += (i ? ", " : "") + std::string(key.names[i]);
  }
  fail(v.where, "unknown " + std::string(key.what) + " \"" + printable(v.value) + "\"; expected " +
                    expected);
}

int name_index_or(const Field<std::string>& f, const SceneKey& key) {
  return f ? name_index(*f, key) : key.fallback<int>();
}

RotationInterpolation interpolation_from(const Field<std::string>& f, const SceneKey& key) {
  const int i = name_index_or(f, key);
  const auto method = parse_rotation_interpolation(std::string(key.names[i]));
  NDR_DCHECK(method.has_value());
  return *method;
}

LinearRgb linear_from_srgb(const SrgbColor& c) {
  return {srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b)};
}

LinearRgb checked_color(const Located<SrgbColor>& c) {
  for (const double x : {c.value.r, c.value.g, c.value.b})
    if (!(x >= 0 && x <= 1))
      fail(c.where, JsonDocument::value_name(c.where) + " has the component " + number_text(x, 10) +
                        "; expected sRGB components 0 … 1, or \"#rrggbb\"");
  return linear_from_srgb(c.value);
}

Eigen::VectorXd dim_vector(const NumberList& list, int n, const std::string& what) {
  if (list.values.size() != static_cast<std::size_t>(n))
    fail(list.where, JsonDocument::value_name(list.where) + " has " +
                         std::to_string(list.values.size()) + " numbers; expected " +
                         std::to_string(n) + " (the scene's dim" +
                         (what.empty() ? "" : ", " + what) + ")");
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = list.values[k].value;
  return v;
}

Eigen::MatrixXd square_matrix(const MatrixDescription& m, int n, const std::string& what) {
  if (m.rows.size() != static_cast<std::size_t>(n))
    fail(m.where, JsonDocument::value_name(m.where) + " has " + std::to_string(m.rows.size()) +
                      " rows; expected " + std::to_string(n) + " rows of " + std::to_string(n) +
                      " numbers (" + what + ", n = dim)");
  Eigen::MatrixXd r(n, n);
  for (int i = 0; i < n; ++i) {
    const NumberList& row = m.rows[i];
    if (row.values.size() != static_cast<std::size_t>(n))
      fail(row.where, "row " + std::to_string(i) + " of " + JsonDocument::value_name(m.where) +
                          " has " + std::to_string(row.values.size()) + " numbers; expected " +
                          std::to_string(n) + " (" + what + ", n = dim)");
    for (int j = 0; j < n; ++j) r(i, j) = row.values[j].value;
  }
  return r;
}

}  // namespace ndr
