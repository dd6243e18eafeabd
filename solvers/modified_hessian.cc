#include "solvers/modified_hessian.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr double kFirstShift = 1e-8;       // λ_0 of kShift.
constexpr double kEigenvalueFloor = 1e-8;  // kFlip: the smallest λ kept, relative to max |λ|.
constexpr double kDiagonalFloor = 1e-12;   // δ: a zero diagonal entry still gets a scale.

}  // namespace

ModifiedHessian::ModifiedHessian(const Eigen::MatrixXd& hessian,
                                 HessianModification modification) {
  CHECK_EQ(hessian.rows(), hessian.cols());
  CHECK(hessian.allFinite()) << "ModifiedHessian: a non-finite Hessian";
  const Eigen::MatrixXd symmetric = 0.5 * (hessian + hessian.transpose());
  llt_.compute(symmetric);
  if (llt_.info() == Eigen::Success) return;
  modified_ = true;
  const Eigen::VectorXd magnitude = symmetric.diagonal().cwiseAbs();
  const double largest = magnitude.size() > 0 ? magnitude.maxCoeff() : 0.0;
  const Eigen::VectorXd scale =
      magnitude.cwiseMax(kDiagonalFloor * largest).cwiseMax(kDiagonalFloor);
  if (modification == HessianModification::kShift)
    Shift(symmetric, scale);
  else
    Flip(symmetric, scale);
}

void ModifiedHessian::Shift(const Eigen::MatrixXd& symmetric, const Eigen::VectorXd& scale) {
  // λ grows tenfold per try; a large enough λ makes H̃ diagonally dominant (every D_kk > 0),
  // so for a finite H the loop ends.
  for (double shift = kFirstShift; llt_.info() != Eigen::Success; shift *= 10) {
    CHECK_LT(shift, 1e300) << "ModifiedHessian: no shift made the Hessian positive definite";
    Eigen::MatrixXd shifted = symmetric;
    shifted.diagonal() += shift * scale;
    llt_.compute(shifted);
  }
}

void ModifiedHessian::Flip(const Eigen::MatrixXd& symmetric, const Eigen::VectorXd& scale) {
  const Eigen::VectorXd root = scale.cwiseSqrt();
  const Eigen::VectorXd inverse_root = root.cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
      inverse_root.asDiagonal() * symmetric * inverse_root.asDiagonal());
  CHECK_EQ(eigen.info(), Eigen::Success) << "ModifiedHessian: no eigendecomposition";
  const Eigen::VectorXd& values = eigen.eigenvalues();
  const double floor = std::max(kEigenvalueFloor * values.cwiseAbs().maxCoeff(), kDiagonalFloor);
  Eigen::VectorXd modified = values;
  for (int k = 0; k < values.size(); ++k)
    if (values[k] < floor) modified[k] = std::max({std::abs(values[k]), values.maxCoeff(), floor});
  const Eigen::MatrixXd q = root.asDiagonal() * eigen.eigenvectors();
  llt_.compute(q * modified.asDiagonal() * q.transpose());
  CHECK_EQ(llt_.info(), Eigen::Success) << "ModifiedHessian: the modified Hessian is singular";
}

}  // namespace deformplan
