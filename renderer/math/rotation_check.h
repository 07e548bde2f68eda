#pragma once
// Checks that a matrix is a rotation (eq. 1: R Rᵀ = Rᵀ R = I, det R = +1), with typed errors that
// say what is wrong, and the opt-in repair of a slightly-off input (nearest rotation, by polar
// decomposition).

#include <ndrender/core/error.h>

#include <Eigen/Dense>
#include <string>

namespace ndr {

struct RotationTolerance {
  // ‖RᵀR − I‖_max allowed, per unit of dimension: the limit is orthogonality * n.
  double orthogonality = 1e-9;
};

class RotationError : public InputError {
 public:
  enum class Kind { kEmpty, kNotSquare, kNonFinite, kNotOrthogonal, kReflection };
  RotationError(Kind kind, const SourceLocation& where, const std::string& message,
                double residual = 0)
      : InputError(where, message), kind_(kind), residual_(residual) {}
  Kind kind() const { return kind_; }
  double residual() const { return residual_; }  // ‖RᵀR − I‖_max for kNotOrthogonal

 private:
  Kind kind_;
  double residual_;
};

// Throws RotationError if r is not in SO(n) within the tolerance. `where` names the input.
void check_rotation(const Eigen::MatrixXd& r, const RotationTolerance& tolerance = {},
                    const SourceLocation& where = {});

// The rotation nearest to r in the Frobenius norm (polar decomposition, via SVD), for inputs that
// are slightly off. Throws RotationError if r is not square, not finite, or its nearest orthogonal
// matrix is a reflection.
Eigen::MatrixXd nearest_rotation(const Eigen::MatrixXd& r, const SourceLocation& where = {});

}  // namespace ndr
