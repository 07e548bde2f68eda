#include "math/gaussian_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

namespace ndr {

namespace {

SourceLocation at_path(const SourceLocation& where, const std::string& suffix) {
  SourceLocation at = where;
  at.json_path += suffix;
  return at;
}

double number_at(const nlohmann::json& v, const SourceLocation& where) {
  if (!v.is_number())
    throw InputError(where, std::string("expected a number, got ") + v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(where, "expected a finite number");
  return d;
}

Eigen::VectorXd vector_at(const nlohmann::json& v, const SourceLocation& where) {
  if (!v.is_array())
    throw InputError(where, std::string("expected an array of numbers, got ") + v.type_name());
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = number_at(v[i], at_path(where, "/" + std::to_string(i)));
  }
  return out;
}

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// 1-based line and column of the 1-based byte offset nlohmann reports (parse_error::byte).
std::pair<int, int> line_col(const std::string& text, size_t byte) {
  int line = 1, col = 1;
  for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

}  // namespace

nlohmann::json read_json_file(const std::filesystem::path& path) {
  SourceLocation where;
  where.file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where, "is a folder; expected a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(where, std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(where, "the file is empty; expected a JSON object");
  }
  try {
    return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/true,
                                 /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, col] = line_col(text, e.byte);
    where.line = line;
    where.column = col;
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C:
    // <what>"; keep only <what>, the position is ours.
    std::string what = e.what();
    const size_t column_at = what.find("column ");
    const size_t colon =
        column_at == std::string::npos ? std::string::npos : what.find(": ", column_at);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(where, what);
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e999'": no position is known.
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw InputError(where, what + "; expected finite numbers");
  }
}

Gaussian gaussian_from_json(const nlohmann::json& value, const SourceLocation& where) {
  if (!value.is_object()) {
    throw InputError(
        where, std::string("expected an object {\"mean\": [...], \"cov\": [[...], ...]}, got ") +
                   value.type_name());
  }
  for (const auto& item : value.items()) {
    if (item.key() != "mean" && item.key() != "cov") {
      throw InputError(at_path(where, "/" + item.key()),
                       "unknown key; a Gaussian has only \"mean\" and \"cov\"");
    }
  }
  if (!value.contains("mean")) throw InputError(where, "missing key \"mean\"");
  if (!value.contains("cov")) throw InputError(where, "missing key \"cov\"");
  Gaussian g;
  g.mean = vector_at(value["mean"], at_path(where, "/mean"));
  const nlohmann::json& cov = value["cov"];
  const SourceLocation cov_at = at_path(where, "/cov");
  if (!cov.is_array())
    throw InputError(cov_at, std::string("expected an array of rows, got ") + cov.type_name());
  const Eigen::Index n = g.mean.size();
  if (static_cast<Eigen::Index>(cov.size()) != n) {
    throw InputError(cov_at, "has " + std::to_string(cov.size()) + " rows; expected " +
                                 std::to_string(n) + " to match the mean's " + std::to_string(n) +
                                 " entries");
  }
  g.cov.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const SourceLocation row_at = at_path(cov_at, "/" + std::to_string(i));
    const Eigen::VectorXd row = vector_at(cov[static_cast<size_t>(i)], row_at);
    if (row.size() != n) {
      throw InputError(
          row_at, "has " + std::to_string(row.size()) + " entries; expected " + std::to_string(n));
    }
    g.cov.row(i) = row.transpose();
  }
  check_gaussian(g, where);
  return g;
}

Gaussian read_gaussian_file(const std::filesystem::path& path) {
  const nlohmann::json value = read_json_file(path);
  SourceLocation where;
  where.file = path.string();
  return gaussian_from_json(value, where);
}

std::string gaussian_to_json(const Gaussian& g) {
  std::string s = "{\n  \"mean\": [";
  for (Eigen::Index i = 0; i < g.mean.size(); ++i) s += (i ? ", " : "") + format_number(g.mean(i));
  s += "],\n  \"cov\": [\n";
  for (Eigen::Index i = 0; i < g.cov.rows(); ++i) {
    s += "    [";
    for (Eigen::Index j = 0; j < g.cov.cols(); ++j)
      s += (j ? ", " : "") + format_number(g.cov(i, j));
    s += i + 1 < g.cov.rows() ? "],\n" : "]\n";
  }
  s += "  ]\n}\n";
  return s;
}

void write_gaussian_file(const std::filesystem::path& path, const Gaussian& g) {
  write_file_atomically(path, gaussian_to_json(g));
}

}  // namespace ndr
