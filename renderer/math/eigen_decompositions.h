#pragma once
// The Eigen decompositions of Eigen::MatrixXd that the project uses, compiled once
// (eigen_decompositions.cpp) instead of in every translation unit that uses one.
//
// Each is a large template (BDCSVD, with the JacobiSVD it falls back to below 16 columns, is
// 25 s of g++ -O3 and 36 s of the sanitizer build's clang for a file that only computes one; the
// real Schur form 8 s and 15 s; the symmetric eigensolver 5 s and 8 s). The
// explicit instantiation declarations below tell the compiler that their out-of-line members
// exist elsewhere, so a file that includes this header after using one compiles its inline parts
// only (its constructor, its accessors) and calls compute() from eigen_decompositions.cpp.
//
// Include it in every file that uses one of these; a file that does not compiles its own copy,
// which is correct, only slower. Only the argument type Eigen::MatrixXd is declared: RealSchur's
// and SelfAdjointEigenSolver's compute() are templates over the type of the matrix passed in, so
// pass them an Eigen::MatrixXd (an expression would instantiate a compute() of its own).

#include <Eigen/Dense>

extern template class Eigen::BDCSVD<Eigen::MatrixXd>;
extern template class Eigen::JacobiSVD<Eigen::MatrixXd>;
extern template Eigen::RealSchur<Eigen::MatrixXd>& Eigen::RealSchur<Eigen::MatrixXd>::compute(
    const Eigen::EigenBase<Eigen::MatrixXd>& matrix, bool compute_u);
extern template Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& Eigen::SelfAdjointEigenSolver<
    Eigen::MatrixXd>::compute(const Eigen::EigenBase<Eigen::MatrixXd>& matrix, int options);
