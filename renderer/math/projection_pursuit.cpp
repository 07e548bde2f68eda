// ProjectionPursuit: holes, central mass, lda and pda (projection_pursuit.h).
#include <ndrender/core/error.h>
#include <ndrender/math/projection_pursuit.h>

#include <algorithm>
#include <cmath>

namespace ndr {
namespace {

constexpr Eigen::Index kBlock = 4096;  // points projected at a time

}  // namespace

Eigen::MatrixXd standardised(const Eigen::MatrixXd& data) {
  Eigen::MatrixXd x = data;
  if (x.cols() == 0) return x;
  const Eigen::VectorXd mean = x.rowwise().mean();
  x.colwise() -= mean;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double sd = std::sqrt(x.row(i).squaredNorm() / static_cast<double>(x.cols()));
    if (sd > 0) x.row(i) /= sd;
  }
  return x;
}

ProjectionPursuit::ProjectionPursuit(PursuitIndex index, Eigen::MatrixXd data,
                                     std::vector<std::uint32_t> classes)
    : index_(index), data_(std::move(data)), classes_(std::move(classes)) {
  if (index_ != PursuitIndex::kLda && index_ != PursuitIndex::kPda) return;
  NDR_DCHECK(classes_.size() == static_cast<std::size_t>(data_.cols()));
  const Eigen::Index n = data_.rows();
  const std::uint32_t k =
      classes_.empty() ? 0 : *std::max_element(classes_.begin(), classes_.end()) + 1;
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(n, k);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
  for (Eigen::Index p = 0; p < data_.cols(); ++p) {
    sums.col(classes_[p]) += data_.col(p);
    counts(classes_[p]) += 1;
  }
  const Eigen::VectorXd mean = data_.rowwise().mean();
  within_ = Eigen::MatrixXd::Zero(n, n);
  between_ = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd class_means(n, k);
  for (std::uint32_t c = 0; c < k; ++c) {
    class_means.col(c) = counts(c) > 0 ? Eigen::VectorXd(sums.col(c) / counts(c)) : mean;
    const Eigen::VectorXd gap = class_means.col(c) - mean;
    between_.noalias() += counts(c) * gap * gap.transpose();
  }
  for (Eigen::Index start = 0; start < data_.cols(); start += kBlock) {
    const Eigen::Index len = std::min(kBlock, data_.cols() - start);
    Eigen::MatrixXd centred = data_.middleCols(start, len);
    for (Eigen::Index p = 0; p < len; ++p) centred.col(p) -= class_means.col(classes_[start + p]);
    within_.noalias() += centred * centred.transpose();
  }
  if (index_ == PursuitIndex::kPda) {
    const Eigen::MatrixXd diagonal = within_.diagonal().asDiagonal();
    within_ = (1 - kPdaLambda) * within_ + kPdaLambda * diagonal;
  }
}

double ProjectionPursuit::operator()(const Eigen::MatrixXd& frame) const {
  NDR_DCHECK(frame.rows() == data_.rows());
  if (index_ == PursuitIndex::kLda || index_ == PursuitIndex::kPda) return discriminant(frame);
  const double h = holes(frame);
  return index_ == PursuitIndex::kHoles ? h : 1 - h;
}

double ProjectionPursuit::holes(const Eigen::MatrixXd& frame) const {
  const double d = static_cast<double>(frame.cols());
  const Eigen::MatrixXd ft = frame.transpose();
  double sum = 0;
  Eigen::MatrixXd y;
  for (Eigen::Index start = 0; start < data_.cols(); start += kBlock) {
    const Eigen::Index len = std::min(kBlock, data_.cols() - start);
    y.noalias() = ft * data_.middleCols(start, len);
    for (Eigen::Index p = 0; p < len; ++p) sum += std::exp(-0.5 * y.col(p).squaredNorm());
  }
  const double mean = data_.cols() > 0 ? sum / static_cast<double>(data_.cols()) : 1.0;
  return (1 - mean) / (1 - std::exp(-0.5 * d));
}

double ProjectionPursuit::discriminant(const Eigen::MatrixXd& frame) const {
  const Eigen::MatrixXd w = frame.transpose() * within_ * frame;
  const Eigen::MatrixXd total = w + frame.transpose() * between_ * frame;
  const double det_total = total.determinant();
  if (!(det_total > 0)) return 0;
  return 1 - w.determinant() / det_total;
}

}  // namespace ndr
