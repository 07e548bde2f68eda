// `ndrender interp rotation`: powers of a rotation (paper eq. 8) and pose paths through keys
// (eq. 13 and the splines of pose_path.h), for scripting.
//
//   ndrender interp rotation [--from A.txt] --to B.txt --at X
//     prints R_X = (B·Aᵀ)^X · A  (A = I without --from); any real X, extrapolation included.
//   ndrender interp rotation --keys K.json --at T [--method geodesic|catmull-rom|bspline]
//     prints R(T) of the path through the keys; K.json = [{"t": number, "matrix": [[…], …]}, …].
//
// Matrix files: math/matrix_io.h. Output: the same format, 17 significant digits, on stdout.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/core/error.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/math/json_matrix.h>
#include <ndrender/math/matrix_io.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/math/rotation_power.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace ndr::cli {
namespace {

struct InterpRotationOptions {
  std::string from;
  std::string to;
  std::string keys;
  std::string method = "geodesic";
  double at = 0;
};

SourceLocation located(const std::string& file) { return SourceLocation{file, 0, 0, {}}; }

Eigen::MatrixXd read_rotation_file(const std::string& path) {
  const Eigen::MatrixXd m = read_matrix_file(path);
  check_rotation(m, RotationTolerance{}, located(path));
  return m;
}

const char* const kKeyForm = "{\"t\": number, \"matrix\": [[…], …]}";

// The time of key `k`, after the keys before it.
double key_time(const JsonValue& t, const std::vector<PoseKey>& before) {
  const double time = t.as_number("the key's time, a number");
  if (before.empty()) return time;
  const double previous = before.back().time;
  if (!(time > previous))
    t.fail("\"t\" is " + printable(t.number_text()) +
           ", not after the previous key's time; "
           "expected times that increase strictly from key to key");
  if (!keys_far_enough_apart(previous, time))
    t.fail("\"t\" is " + printable(t.number_text()) + ", only " + number_text(time - previous) +
           " after the previous key's time; expected keys at least 1e-9 apart (relative to the "
           "larger time)");
  return time;
}

PoseKey read_key(const JsonValue& k, const std::vector<PoseKey>& before) {
  k.as_object("key", std::string("a key ") + kKeyForm);
  const auto t = k.member("t");
  const auto matrix = k.member("matrix");
  if (!t || !matrix)
    k.fail(k.name() + " has no \"" + (t ? "matrix" : "t") + "\"; expected " + kKeyForm);
  const double time = key_time(*t, before);
  const Eigen::MatrixXd m = json_matrix(*matrix, "the rotation, a list of rows [[…], …]");
  const auto size = [](Eigen::Index r, Eigen::Index c) {
    return std::to_string(r) + "x" + std::to_string(c);
  };
  if (m.rows() != m.cols())
    matrix->fail("\"matrix\" is " + size(m.rows(), m.cols()) + "; expected a square matrix");
  if (!before.empty() && m.rows() != before.front().pose.rotation.rows()) {
    const Eigen::Index n = before.front().pose.rotation.rows();
    matrix->fail("\"matrix\" is " + size(m.rows(), m.cols()) + " but key 0 is " + size(n, n) +
                 "; expected every key of the same dimension");
  }
  check_rotation(m, RotationTolerance{}, matrix->where());
  return {time, Pose{m, Eigen::VectorXd::Zero(m.rows())}};
}

// Reads K.json: a list of {"t": number, "matrix": [[…], …]}, through the JSON reader.
std::vector<PoseKey> read_keys_file(const std::string& path) {
  const JsonDocument document = JsonDocument::read_file(path, "keys file", "the keys");
  const JsonValue list = document.root();
  if (list.as_array(std::string("a list of keys [") + kKeyForm + ", …]") == 0)
    list.fail(std::string("the list of keys is empty; expected at least one key ") + kKeyForm);
  std::vector<PoseKey> keys;
  for (std::size_t i = 0; i < list.size(); ++i) keys.push_back(read_key(list[i], keys));
  document.report_unused();
  return keys;
}

void run_interp_rotation(const InterpRotationOptions& o) {
  Eigen::MatrixXd result;
  if (!o.keys.empty()) {
    const auto method = parse_rotation_interpolation(o.method);
    if (!method) {
      throw InputError("--method: unknown method '" + o.method +
                       "' (expected geodesic, catmull-rom or bspline)");
    }
    const PosePath path(read_keys_file(o.keys), *method);
    result = path.at(o.at).rotation;
  } else {
    if (o.to.empty()) {
      throw InputError("give --to B.txt (and optionally --from A.txt), or --keys K.json");
    }
    if (o.method != "geodesic") {
      throw InputError("--method applies to --keys only (two matrices give the geodesic)");
    }
    if (o.from.empty()) {
      // A = I: R_X = B^X; the decomposition checks B, naming the file.
      result = RotationPower(read_matrix_file(o.to), {}, located(o.to)).power(o.at);
    } else {
      const Eigen::MatrixXd b = read_rotation_file(o.to);
      const Eigen::MatrixXd a = read_rotation_file(o.from);
      if (a.rows() != b.rows()) {
        throw InputError(located(o.to), "the matrix is " + std::to_string(b.rows()) + "x" +
                                            std::to_string(b.rows()) + " but --from " + o.from +
                                            " is " + std::to_string(a.rows()) + "x" +
                                            std::to_string(a.rows()) +
                                            " (both must have the same dimension)");
      }
      // B·Aᵀ of two rotations within the tolerance is within about twice of it.
      RotationTolerance tolerance;
      tolerance.orthogonality *= 3;
      const Eigen::MatrixXd relative = b * a.transpose();
      result = RotationPower(relative, tolerance).apply_power(o.at, a);  // eq. 13
    }
  }
  const std::string text = format_matrix(result);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace

void add_interp_rotation_command(CLI::App& interp, CommandResult&) {
  auto options = std::make_shared<InterpRotationOptions>();
  CLI::App* cmd = interp.add_subcommand(
      "rotation",
      "Print R_X = (B*A^T)^X * A for rotation matrices A, B (A = I without --from), or the pose "
      "path through --keys at time --at");
  CLI::Option* from =
      cmd->add_option("--from", options->from, "Start rotation A (matrix text file; default I)");
  CLI::Option* to = cmd->add_option("--to", options->to, "End rotation B (matrix text file)");
  CLI::Option* keys = cmd->add_option(
      "--keys", options->keys, "Keys file: JSON list of {\"t\": number, \"matrix\": [[...]]}");
  add_real_option(*cmd, "--at", options->at, "X (any real: 0 gives A, 1 gives B) or the time T", {})
      ->default_str("")
      ->required();
  cmd->add_option("--method", options->method,
                  "With --keys: geodesic (the paper), catmull-rom (C1, through the keys) or "
                  "bspline (C2, approximating)")
      ->capture_default_str();
  keys->excludes(from);
  keys->excludes(to);
  cmd->callback([options] { run_interp_rotation(*options); });
}

}  // namespace ndr::cli
