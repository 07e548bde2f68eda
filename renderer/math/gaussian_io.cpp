#include <ndrender/core/atomic_file.h>
#include <ndrender/math/gaussian_io.h>
#include <ndrender/math/json_matrix.h>

#include <cstdio>

namespace ndr {
namespace {

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

Gaussian gaussian_from_json(const JsonValue& value) {
  const std::string form = "{\"mean\": […], \"cov\": [[…], …]}";
  value.as_object("Gaussian", "a Gaussian " + form);
  const auto mean = value.member("mean");
  const auto cov = value.member("cov");
  if (!mean || !cov)
    value.fail(value.name() + " has no \"" + (mean ? "cov" : "mean") + "\"; expected " + form);
  Gaussian g;
  g.mean = json_vector(*mean, "a mean [μ₁, …, μₙ]");
  const std::size_t n = static_cast<std::size_t>(g.mean.size());
  if (cov->as_array("a covariance [[Σ₁₁, …], …], n rows of n numbers") != n)
    cov->fail(cov->name() + " has " + std::to_string(cov->size()) + " rows; expected " +
              std::to_string(n) + ", one per entry of the mean");
  g.cov = n == 0 ? Eigen::MatrixXd(0, 0) : json_matrix(*cov, "a covariance, n rows of n numbers");
  if (static_cast<std::size_t>(g.cov.cols()) != n)
    (*cov)[0].fail((*cov)[0].name() + " has " + std::to_string(g.cov.cols()) +
                   " numbers; expected " + std::to_string(n) + ", one per entry of the mean");
  try {
    check_gaussian(g, value.where());
  } catch (const InputError& e) {  // at the value check_gaussian names by its pointer
    throw e.relocated(value.document().locate(e.where().json_path));
  }
  return g;
}

Gaussian read_gaussian_file(const std::filesystem::path& path, const SourceLocation& where) {
  const JsonDocument document =
      JsonDocument::read_file(path, "Gaussian file", "the Gaussian", where);
  const Gaussian g = gaussian_from_json(document.root());
  document.report_unused();
  return g;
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
