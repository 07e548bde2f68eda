#include <ndrender/core/number_text.h>
#include <ndrender/experiment/gaussian_experiment.h>
#include <ndrender/experiment/gaussian_fit.h>
#include <ndrender/experiment/pca.h>
#include <ndrender/experiment/sample_set.h>
#include <ndrender/scene/scene_limits.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace ndr {

namespace {

std::size_t sweep_values(double step) {
  if (!(step > 0 && step <= 1))
    throw InputError("--step " + number_text(step) + ": expected a number in (0, 1]");
  const double values = std::floor((1 + 1e-9) / step) + 1;
  if (values > static_cast<double>(kMaxSweepValues))
    throw InputError("--step " + number_text(step) + " gives " + format_count(values) +
                     " values of x; expected at most " +
                     format_count(static_cast<double>(kMaxSweepValues)) + " (a step of at least " +
                     number_text(1.0 / (kMaxSweepValues - 1)) + ")");
  return static_cast<std::size_t>(values);
}

void check_same_dimension(const SampleSet& a, const SampleSet& s) {
  if (s.samples.cols() != a.samples.cols()) {
    throw InputError(SourceLocation{s.source, 0, 0, {}},
                     "samples have " + std::to_string(s.samples.cols()) + " values but " +
                         a.source + "'s have " + std::to_string(a.samples.cols()) +
                         "; expected one dimension for all three sets");
  }
}

// The fit works in K dimensions (K = --pca, or D without PCA): checked before the union is
// gathered, the PCA run or a K×K covariance formed.
void check_run_cost(const GaussianExperimentOptions& options, const SampleSet& a,
                    Eigen::Index count, std::size_t xs) {
  const Eigen::Index dims = a.samples.cols();
  if (static_cast<double>(count) * static_cast<double>(dims) >
      static_cast<double>(kMaxSampleValues))
    throw InputError("the three sets hold " + format_count(double(count) * double(dims)) +
                     " values; expected at most " + format_count(double(kMaxSampleValues)) +
                     " together (fewer or smaller samples)");
  if (options.pca_components > 0) check_pca_components(options.pca_components, count, dims);
  const int k = options.pca_components > 0
                    ? options.pca_components
                    : static_cast<int>(std::min<Eigen::Index>(dims, INT32_MAX));
  const std::string which =
      options.pca_components > 0
          ? "--pca " + std::to_string(k)
          : "--pca 0 keeps the " + std::to_string(dims) + " values of a sample";
  if (k > kMaxFeatureDims)
    throw InputError(which + ": the Gaussians would be " + std::to_string(k) +
                     "-D; expected at most " + std::to_string(kMaxFeatureDims) +
                     " dimensions (give --pca K with K ≤ " + std::to_string(kMaxFeatureDims) + ")");
  const double cost = static_cast<double>(xs) * k * k;
  if (cost > kMaxSweepCost)
    throw InputError(std::to_string(xs) + " values of x in " + std::to_string(k) +
                     " dimensions cost " + format_count(cost) +
                     " (values of x × K²); expected at most " + format_count(kMaxSweepCost) +
                     " (a larger --step or a smaller --pca)");
}

}  // namespace

std::vector<double> experiment_xs(double step) {
  const std::size_t count = sweep_values(step);
  std::vector<double> xs;
  xs.reserve(count);
  // i·S, not a running sum, so that 0.05·20 is exactly 1 and no error accumulates.
  for (std::size_t i = 0; i < count; ++i)
    xs.push_back(std::min(1.0, static_cast<double>(i) * step));
  return xs;
}

GaussianExperimentResult run_gaussian_experiment(const GaussianExperimentOptions& options) {
  if (options.pca_components < 0) {
    throw InputError("--pca " + std::to_string(options.pca_components) +
                     ": expected 0 (none) or a positive number");
  }
  GaussianExperimentResult result;
  result.xs = experiment_xs(options.step);
  result.methods = options.methods;

  const SampleSet a = read_sample_set(options.a);
  const SampleSet b = read_sample_set(options.b);
  check_same_dimension(a, b);
  const SampleSet m = read_sample_set(options.middle);
  check_same_dimension(a, m);
  result.input_dims = static_cast<int>(a.samples.cols());
  result.samples_a = static_cast<int>(a.samples.rows());
  result.samples_b = static_cast<int>(b.samples.rows());
  result.samples_middle = static_cast<int>(m.samples.rows());
  const Eigen::Index count = a.samples.rows() + b.samples.rows() + m.samples.rows();
  check_run_cost(options, a, count, result.xs.size());

  Eigen::MatrixXd fa = a.samples, fb = b.samples, fm = m.samples;
  if (options.pca_components > 0) {
    Eigen::MatrixXd all(count, fa.cols());
    all << fa, fb, fm;
    const Pca pca(all, options.pca_components);
    fa = pca.project(fa);
    fb = pca.project(fb);
    fm = pca.project(fm);
  }
  result.feature_dims = static_cast<int>(fa.cols());
  result.a = fit_gaussian(fa, "set A (" + a.source + ")");
  result.b = fit_gaussian(fb, "set B (" + b.source + ")");
  result.middle = fit_gaussian(fm, "middle set (" + m.source + ")");

  result.distances.resize(static_cast<Eigen::Index>(result.xs.size()),
                          static_cast<Eigen::Index>(result.methods.size()));
  for (size_t j = 0; j < result.methods.size(); ++j) {
    const GaussianInterpolation interp(result.a, result.b, result.methods[j]);
    for (size_t i = 0; i < result.xs.size(); ++i) {
      result.distances(i, j) = bhattacharyya_distance(interp.at(result.xs[i]), result.middle);
    }
  }
  return result;
}

std::vector<MethodMinimum> GaussianExperimentResult::minima() const {
  std::vector<MethodMinimum> out;
  for (size_t j = 0; j < methods.size(); ++j) {
    MethodMinimum best{methods[j], xs.empty() ? 0.0 : xs[0],
                       distances.rows() ? distances(0, j) : 0.0};
    for (size_t i = 1; i < xs.size(); ++i) {
      if (distances(i, j) < best.distance) best = {methods[j], xs[i], distances(i, j)};
    }
    out.push_back(best);
  }
  return out;
}

std::string GaussianExperimentResult::csv() const {
  std::string s = "x";
  for (GaussianMethod method : methods) s += "," + to_string(method);
  s += "\n";
  char buf[40];
  for (size_t i = 0; i < xs.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.10g", xs[i]);
    s += buf;
    for (size_t j = 0; j < methods.size(); ++j) {
      std::snprintf(buf, sizeof buf, ",%.17g", distances(i, j));
      s += buf;
    }
    s += "\n";
  }
  return s;
}

}  // namespace ndr
