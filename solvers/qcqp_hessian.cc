#include "solvers/qcqp_hessian.h"

#include <glog/logging.h>

#include <algorithm>
#include <sstream>
#include <utility>

namespace deformplan {
namespace {

// Relative asymmetry of a dense H accepted as rounding (H is typically assembled as JᵀJ sums).
constexpr double kSymmetryTolerance = 1e-12;

std::string Shape(const Eigen::MatrixXd& m) {
  std::ostringstream s;
  s << m.rows() << " x " << m.cols();
  return s.str();
}

}  // namespace

QcqpHessian QcqpHessian::Dense(Eigen::MatrixXd matrix) {
  QcqpHessian h;
  h.dense_ = std::move(matrix);
  return h;
}

QcqpHessian QcqpHessian::LowRank(Eigen::VectorXd diagonal, Eigen::MatrixXd factor) {
  QcqpHessian h;
  h.low_rank_ = true;
  h.diagonal_ = std::move(diagonal);
  h.factor_ = std::move(factor);
  return h;
}

int QcqpHessian::size() const {
  return static_cast<int>(low_rank_ ? diagonal_.size() : dense_.rows());
}

const Eigen::MatrixXd& QcqpHessian::dense() const {
  CHECK(!low_rank_) << "dense() of a low-rank QcqpHessian";
  return dense_;
}

const Eigen::VectorXd& QcqpHessian::diagonal() const {
  CHECK(low_rank_) << "diagonal() of a dense QcqpHessian";
  return diagonal_;
}

const Eigen::MatrixXd& QcqpHessian::factor() const {
  CHECK(low_rank_) << "factor() of a dense QcqpHessian";
  return factor_;
}

Eigen::VectorXd QcqpHessian::Times(const Eigen::VectorXd& x) const {
  CHECK_EQ(x.size(), size());
  if (!low_rank_) return dense_ * x;
  Eigen::VectorXd out = diagonal_.cwiseProduct(x);
  out.noalias() += factor_ * (factor_.transpose() * x);
  return out;
}

Eigen::MatrixXd QcqpHessian::ToDense() const {
  if (!low_rank_) return dense_;
  Eigen::MatrixXd out = factor_ * factor_.transpose();
  out.diagonal() += diagonal_;
  return out;
}

Eigen::VectorXd QcqpHessian::Diagonal() const {
  if (!low_rank_) return dense_.diagonal();
  return diagonal_ + factor_.rowwise().squaredNorm();
}

Status QcqpHessian::Validate(int size, const std::string& field) const {
  const std::string n = std::to_string(size);
  if (!low_rank_) {
    if (dense_.rows() != size || dense_.cols() != size)
      return Status::Error(field + ": is " + Shape(dense_) + ", expected 3k x 3k = " + n + " x " +
                           n);
    if (!dense_.allFinite()) return Status::Error(field + ": has a non-finite entry");
    if (size == 0) return Status::Ok();
    const double asymmetry = (dense_ - dense_.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > kSymmetryTolerance * std::max(1.0, dense_.cwiseAbs().maxCoeff()))
      return Status::Error(field + ": is not symmetric (max |H - H^T| = " +
                           std::to_string(asymmetry) + ")");
    return Status::Ok();
  }
  if (diagonal_.size() != size)
    return Status::Error(field + ".diagonal: has " + std::to_string(diagonal_.size()) +
                         " entries, expected 3k = " + n);
  if (factor_.rows() != size)
    return Status::Error(field + ".factor: is " + Shape(factor_) + ", expected 3k = " + n +
                         " rows");
  if (!diagonal_.allFinite() || !factor_.allFinite())
    return Status::Error(field + ": has a non-finite entry");
  if (size > 0 && diagonal_.minCoeff() < 0)
    return Status::Error(field + ".diagonal: has a negative entry (" +
                         std::to_string(diagonal_.minCoeff()) + "); H would not be semidefinite");
  return Status::Ok();
}

}  // namespace deformplan
