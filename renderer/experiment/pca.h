#pragma once
// Pca: principal component analysis, the feature space of the paper's experiment (§4.2: PCA over
// all images to an 11-D space). For samples X (one per row) with mean m, the K leading right
// singular vectors V_K of the centred data X − 1mᵀ span the K-D subspace of largest variance, and
// a sample y maps to V_Kᵀ (y − m).

#include <Eigen/Dense>

namespace ndr {

// Throws InputError unless 1 ≤ K ≤ min(N − 1, D) for N samples of dimension D: checked before
// the data is gathered for the fit, and by the constructor.
void check_pca_components(int components, Eigen::Index samples, Eigen::Index dims);

class Pca {
 public:
  // Fits K components to `samples` (one per row). Throws InputError unless
  // 1 ≤ K ≤ min(N − 1, D) for N samples of dimension D (check_pca_components).
  Pca(const Eigen::MatrixXd& samples, int components);

  // The coordinates of `samples` (one per row) in the component basis: (Y − 1mᵀ)·V_K.
  Eigen::MatrixXd project(const Eigen::MatrixXd& samples) const;

  const Eigen::VectorXd& mean() const { return mean_; }
  // D × K, orthonormal columns in descending variance; each column's largest-magnitude entry is
  // positive, so the basis is deterministic.
  const Eigen::MatrixXd& components() const { return components_; }
  // The variance along each component (σᵢ² / (N − 1)), descending.
  const Eigen::VectorXd& variances() const { return variances_; }

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd components_;
  Eigen::VectorXd variances_;
};

}  // namespace ndr
