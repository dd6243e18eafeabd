#include "solvers/modified_cholesky.h"

#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr double kFirstShift = 1e-8;   // λ_0.
constexpr double kDiagonalFloor = 1e-12;  // δ: a zero diagonal entry still gets a shift.

}  // namespace

ModifiedCholesky::ModifiedCholesky(const Eigen::MatrixXd& hessian) {
  CHECK_EQ(hessian.rows(), hessian.cols());
  CHECK(hessian.allFinite()) << "ModifiedCholesky: a non-finite Hessian";
  const Eigen::MatrixXd symmetric = 0.5 * (hessian + hessian.transpose());
  const Eigen::VectorXd magnitude = symmetric.diagonal().cwiseAbs();
  const double largest = magnitude.size() > 0 ? magnitude.maxCoeff() : 0.0;
  const Eigen::VectorXd scale =
      magnitude.cwiseMax(kDiagonalFloor * largest).cwiseMax(kDiagonalFloor);
  llt_.compute(symmetric);
  // λ grows tenfold per try; a large enough λ makes H̃ diagonally dominant (every D_kk > 0),
  // so for a finite H the loop ends.
  for (double shift = kFirstShift; llt_.info() != Eigen::Success; shift *= 10) {
    CHECK_LT(shift, 1e300) << "ModifiedCholesky: no shift made the Hessian positive definite";
    shift_ = shift;
    Eigen::MatrixXd shifted = symmetric;
    shifted.diagonal() += shift * scale;
    llt_.compute(shifted);
  }
}

}  // namespace deformplan
