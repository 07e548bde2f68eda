// The one compiled copy of each Eigen decomposition that the project uses
// (eigen_decompositions.h says why).
#include <ndrender/math/eigen_decompositions.h>

template class Eigen::BDCSVD<Eigen::MatrixXd>;
template class Eigen::JacobiSVD<Eigen::MatrixXd>;
template Eigen::RealSchur<Eigen::MatrixXd>& Eigen::RealSchur<Eigen::MatrixXd>::compute(
    const Eigen::EigenBase<Eigen::MatrixXd>& matrix, bool compute_u);
template Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& Eigen::SelfAdjointEigenSolver<
    Eigen::MatrixXd>::compute(const Eigen::EigenBase<Eigen::MatrixXd>& matrix, int options);
