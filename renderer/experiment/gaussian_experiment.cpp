#include "experiment/gaussian_experiment.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiment/gaussian_fit.h"
#include "experiment/pca.h"
#include "experiment/sample_set.h"

namespace ndr {

std::vector<double> experiment_xs(double step) {
  if (!(step > 0 && step <= 1)) {
    std::ostringstream s;
    s << "--step " << step << ": expected a number in (0, 1]";
    throw InputError(s.str());
  }
  std::vector<double> xs;
  // i·S, not a running sum, so that 0.05·20 is exactly 1 and no error accumulates.
  for (int i = 0; i * step <= 1 + 1e-9; ++i) xs.push_back(std::min(1.0, i * step));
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
  const SampleSet m = read_sample_set(options.middle);
  for (const SampleSet* s : {&b, &m}) {
    if (s->samples.cols() != a.samples.cols()) {
      throw InputError(s->source + ": samples have " + std::to_string(s->samples.cols()) +
                       " values but " + a.source + "'s have " + std::to_string(a.samples.cols()) +
                       "; expected one dimension for all three sets");
    }
  }
  result.input_dims = static_cast<int>(a.samples.cols());
  result.samples_a = static_cast<int>(a.samples.rows());
  result.samples_b = static_cast<int>(b.samples.rows());
  result.samples_middle = static_cast<int>(m.samples.rows());

  Eigen::MatrixXd fa = a.samples, fb = b.samples, fm = m.samples;
  if (options.pca_components > 0) {
    Eigen::MatrixXd all(fa.rows() + fb.rows() + fm.rows(), fa.cols());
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
