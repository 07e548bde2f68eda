#pragma once
// GaussianExperiment: the paper's experiment (§4.2, Fig. 3) as a procedure on any data.
//
//  1. Read three sample sets A, B and M (sample_set.h): the distributions at the two ends and the
//     one really observed between them.
//  2. PCA over the union of the three down to K dimensions (pca.h; K = 0 keeps the vectors).
//  3. One Gaussian per set: mean and unbiased covariance (gaussian_fit.h).
//  4. For x = 0, S, 2S, … ≤ 1 and every interpolation method (math/gaussian_interpolation.h),
//     the Bhattacharyya distance D_B(N_x, N_M) (math/bhattacharyya.h).
//
// The paper's finding, on Yale Face Database B: its method is closest to N_M near x = 0.5, and
// closer than the linear method.

#include <ndrender/math/gaussian_interpolation.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace ndr {

// What a run may cost, checked before the expensive steps with a message that says which option
// to change. The sweep's work grows as (values of x) × K² per method (a K×K covariance
// interpolated and compared at each x, with K³ decompositions on K ≤ kMaxFeatureDims).
inline constexpr std::size_t kMaxSweepValues = 100'001;   // --step ≥ 1e-5
inline constexpr int kMaxFeatureDims = 1024;              // K, or D with --pca 0
inline constexpr double kMaxSweepCost = double(1 << 26);  // values of x × K²

struct GaussianExperimentOptions {
  std::filesystem::path a, b, middle;  // folders of images or CSV files
  int pca_components = 11;             // K; 0 = none
  double step = 0.05;                  // S, in (0, 1]
  std::vector<GaussianMethod> methods = all_gaussian_methods();
};

struct MethodMinimum {
  GaussianMethod method;
  double x = 0;
  double distance = 0;
};

struct GaussianExperimentResult {
  int input_dims = 0;    // dimension of the samples as read
  int feature_dims = 0;  // after PCA
  int samples_a = 0, samples_b = 0, samples_middle = 0;
  Gaussian a, b, middle;  // the fitted Gaussians, in feature space
  std::vector<double> xs;
  std::vector<GaussianMethod> methods;
  Eigen::MatrixXd distances;  // xs.size() × methods.size(): D_B(N_x, N_M)

  // Per method, the smallest distance and the x where it falls (the first on a tie).
  std::vector<MethodMinimum> minima() const;
  // "x,<method>,<method>,…" then one row per x; x with 10 and distances with 17 significant digits.
  std::string csv() const;
};

// The sweep's x values: i·S for i = 0, 1, … while i·S ≤ 1 (+1e-9 for rounding). Throws InputError
// unless 0 < S ≤ 1 and the values are at most kMaxSweepValues.
std::vector<double> experiment_xs(double step);

// Runs steps 1-4. Throws InputError on bad or inconsistent inputs (unreadable sets, different
// dimensions, a singular covariance, K out of range) and on a run beyond the limits above.
GaussianExperimentResult run_gaussian_experiment(const GaussianExperimentOptions& options);

}  // namespace ndr
