#pragma once
// orthonormal_complement: a canonical orthonormal basis B (n × (n−1)) of the hyperplane u⊥ of a
// unit vector u, so that [B, u] is an orthonormal basis of Rⁿ. The unit vectors e₁, …, eₙ are
// projected onto u⊥ in that order and orthonormalised by Gram–Schmidt (two passes), skipping any
// whose remainder has norm below 1e-6 (a direction already taken): the rule of the half-turn
// planes' basis (maths notes §1.1), so the basis depends on u alone.
// For u = ±e_k it is the other unit vectors in order.
//
// With `rotation`, the last column of B is negated if needed so that det[B, u] = +1: then
// [B, u] is a rotation.

#include <Eigen/Dense>

namespace ndr {

Eigen::MatrixXd orthonormal_complement(const Eigen::VectorXd& u, bool rotation = false);

}  // namespace ndr
