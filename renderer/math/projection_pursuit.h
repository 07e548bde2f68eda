#pragma once
// ProjectionPursuit: the indices a guided tour climbs (maths notes §12), as R's tourr defines them.
// Each takes the data X (n × N, one point a column, already standardised by the caller) and a frame
// F (n × d, orthonormal columns), and scores the projection Y = Fᵀ X (d × N); higher is more
// interesting.
//  - holes (Cook, Buja and Cabrera 1993): (1 − (1/N) Σₖ exp(−½‖yₖ‖²)) / (1 − exp(−d/2)), large when
//    the projection is empty in the middle (clusters apart from the centre).
//  - cmass (central mass): 1 − holes, large when the points crowd the centre.
//  - lda (Lee, Cook, Klinke and Lumley 2005): 1 − det(W)/det(W + B) of the projected within-class
//    and between-class scatter matrices W and B (classes from a class label per point), large when
//    the classes separate.
//  - pda (Lee and Cook 2010, penalised discriminant analysis): lda's index with W replaced by
//    the projection of W_λ = (1 − λ)·W_full + λ·diag(W_full) (λ = kPdaLambda), which keeps the
//    index defined when there are few points for many variables.
// The projections are computed in blocks of points, in one pass, at O(N·n·d).

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace ndr {

enum class PursuitIndex { kHoles, kCentralMass, kLda, kPda };

inline constexpr double kPdaLambda = 0.2;  // tourr's pda_pp default

class ProjectionPursuit {
 public:
  // `classes` (one label 0 … K − 1 a point) is needed by lda and pda only, K ≥ 2.
  ProjectionPursuit(PursuitIndex index, Eigen::MatrixXd data,
                    std::vector<std::uint32_t> classes = {});
  double operator()(const Eigen::MatrixXd& frame) const;
  PursuitIndex index() const { return index_; }
  int dim() const { return static_cast<int>(data_.rows()); }

 private:
  double holes(const Eigen::MatrixXd& frame) const;
  double discriminant(const Eigen::MatrixXd& frame) const;

  PursuitIndex index_;
  Eigen::MatrixXd data_;
  std::vector<std::uint32_t> classes_;
  // lda/pda: the full-dimensional scatter matrices, computed once (the projected ones are FᵀWF
  // and FᵀBF, so an evaluation costs O(n²d) however many points there are).
  Eigen::MatrixXd within_, between_;
};

// The data standardised for an index: every variable centred and scaled to unit variance (a
// constant variable only centred). Returns a copy.
Eigen::MatrixXd standardised(const Eigen::MatrixXd& data);

}  // namespace ndr
