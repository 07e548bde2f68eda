// `ndrender interp rotation`: powers of a rotation (paper eq. 8) and pose paths through keys
// (eq. 13 and the splines of pose_path.h), for scripting.
//
//   ndrender interp rotation [--from A.txt] --to B.txt --at X
//     prints R_X = (B·Aᵀ)^X · A  (A = I without --from); any real X, extrapolation included.
//   ndrender interp rotation --keys K.json --at T [--method geodesic|catmull-rom|bspline]
//     prints R(T) of the path through the keys; K.json = [{"t": number, "matrix": [[…], …]}, …].
//
// Matrix files: math/matrix_io.h. Output: the same format, 17 significant digits, on stdout.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/number_option.h"
#include "core/error.h"
#include "math/matrix_io.h"
#include "math/pose_path.h"
#include "math/rotation_power.h"

namespace ndr::cli {
namespace {

struct InterpRotationOptions {
  std::string from;
  std::string to;
  std::string keys;
  std::string method = "geodesic";
  double at = 0;
};

SourceLocation located(const std::string& file, int line = 0, int column = 0,
                       const std::string& json_path = "") {
  SourceLocation where;
  where.file = file;
  where.line = line;
  where.column = column;
  where.json_path = json_path;
  return where;
}

Eigen::MatrixXd read_rotation_file(const std::string& path) {
  const Eigen::MatrixXd m = read_matrix_file(path);
  check_rotation(m, RotationTolerance{}, located(path));
  return m;
}

std::pair<int, int> line_col(const std::string& text, std::size_t byte) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// Reads K.json: a list of {"t": number, "matrix": [[…], …]}. Errors name the JSON path.
std::vector<PoseKey> read_keys_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(located(path), "cannot open the keys file");
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, col] = line_col(text, e.byte);
    // nlohmann's message ends in the reason, after "... column N: ".
    const std::string what = e.what();
    const std::size_t column_at = what.find("column");
    const std::size_t reason_at =
        column_at == std::string::npos ? std::string::npos : what.find(": ", column_at);
    const std::string reason =
        reason_at == std::string::npos ? "" : ": " + what.substr(reason_at + 2);
    throw InputError(located(path, line, col), "not valid JSON" + reason);
  }
  auto at = [&](const std::string& pointer) { return located(path, 0, 0, pointer); };
  if (!doc.is_array()) {
    throw InputError(at("/"),
                     "expected a list of keys [{\"t\": number, \"matrix\": [[...]]}, ...]");
  }
  if (doc.empty()) throw InputError(at("/"), "the list of keys is empty");
  std::vector<PoseKey> keys;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const std::string base = "/" + std::to_string(i);
    const nlohmann::json& k = doc[i];
    if (!k.is_object()) throw InputError(at(base), "expected {\"t\": number, \"matrix\": [[...]]}");
    for (const auto& item : k.items()) {
      if (item.key() != "t" && item.key() != "matrix") {
        throw InputError(at(base + "/" + item.key()),
                         "unknown key (a key has only \"t\" and \"matrix\")");
      }
    }
    if (!k.contains("t") || !k["t"].is_number()) {
      throw InputError(at(base + "/t"), "expected the key's time as a number");
    }
    const double t = k["t"].get<double>();
    if (i > 0 && !(t > keys.back().time)) {
      throw InputError(at(base + "/t"), "times must increase strictly from key to key");
    }
    if (!k.contains("matrix") || !k["matrix"].is_array() || k["matrix"].empty()) {
      throw InputError(at(base + "/matrix"),
                       "expected the rotation as a list of rows [[...], ...]");
    }
    const nlohmann::json& rows = k["matrix"];
    const std::size_t n = rows.size();
    Eigen::MatrixXd m(n, n);
    for (std::size_t r = 0; r < n; ++r) {
      const std::string row_path = base + "/matrix/" + std::to_string(r);
      if (!rows[r].is_array() || rows[r].size() != n) {
        throw InputError(at(row_path), "expected a row of " + std::to_string(n) +
                                           " numbers (the matrix is not square)");
      }
      for (std::size_t c = 0; c < n; ++c) {
        if (!rows[r][c].is_number()) {
          throw InputError(at(row_path + "/" + std::to_string(c)), "expected a number");
        }
        m(r, c) = rows[r][c].get<double>();
      }
    }
    if (!keys.empty() && m.rows() != keys.front().pose.rotation.rows()) {
      throw InputError(at(base + "/matrix"),
                       "the matrix is " + std::to_string(n) + "x" + std::to_string(n) +
                           " but key 0 is " + std::to_string(keys.front().pose.rotation.rows()) +
                           "x" + std::to_string(keys.front().pose.rotation.rows()));
    }
    check_rotation(m, RotationTolerance{}, at(base + "/matrix"));
    keys.push_back({t, Pose{m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n))}});
  }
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
    const Eigen::MatrixXd b = read_rotation_file(o.to);
    if (o.from.empty()) {
      result = RotationPower(b).power(o.at);  // A = I: R_X = B^X
    } else {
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
