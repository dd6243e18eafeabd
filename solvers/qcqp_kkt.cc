#include "solvers/qcqp_kkt.h"

#include <glog/logging.h>

#include <algorithm>

namespace deformplan {
namespace {

// The contact whose three columns hold every nonzero of `row`; −1 for a row touching several
// (or none).
int RowContact(const Eigen::RowVectorXd& row) {
  int contact = -1;
  for (Eigen::Index c = 0; c < row.size(); ++c) {
    if (row[c] == 0) continue;
    const int j = static_cast<int>(c / 3);
    if (contact >= 0 && contact != j) return -1;
    contact = j;
  }
  return contact;
}

}  // namespace

KktSystem::KktSystem(const ConeProgram& program, double static_regularization)
    : program_(program), low_rank_(UseLowRank(program.problem())) {
  const QcqpHessian& hessian = program.problem().hessian();
  const double diagonal = hessian.size() > 0 ? hessian.Diagonal().cwiseAbs().maxCoeff() : 0.0;
  regularization_ = static_regularization * std::max(1.0, diagonal);
  if (low_rank_) {
    blocks_.resize(program.num_contacts());
    const Eigen::MatrixXd& rows = program.problem().linear_rows();
    for (Eigen::Index i = 0; i < rows.rows(); ++i) row_contacts_.push_back(RowContact(rows.row(i)));
  } else {
    matrix_.resize(hessian.size(), hessian.size());
    cholesky_ = Eigen::LLT<Eigen::MatrixXd>(hessian.size());
  }
}

bool KktSystem::UseLowRank(const QcqpProblem& problem) {
  if (!problem.hessian().is_low_rank()) return false;
  if (problem.hessian().factor().cols() >= problem.num_variables()) return false;
  const Eigen::MatrixXd& rows = problem.linear_rows();
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    if (RowContact(rows.row(i)) < 0) return false;
  return true;
}

Eigen::Matrix3d KktSystem::ContactBlock(const NesterovToddScaling& scaling, int j) const {
  const ContactRows& c = program_.contact_rows(j);
  if (program_.second_order()) {
    const Eigen::Matrix3d c3 = c;  // fixed size: Eigen unrolls the 3 × 3 products
    return c3.transpose() * scaling.SocWInverseSquared(j) * c3;
  }
  const int r = program_.rows_per_contact();
  return c.transpose() * scaling.NonnegativeWInverseSquared().segment(r * j, r).asDiagonal() * c;
}

bool KktSystem::Factor(const NesterovToddScaling& scaling) {
  return low_rank_ ? FactorLowRank(scaling) : FactorDense(scaling);
}

bool KktSystem::FactorDense(const NesterovToddScaling& scaling) {
  const QcqpProblem& problem = program_.problem();
  matrix_ = problem.hessian().ToDense();
  matrix_.diagonal().array() += regularization_;
  for (int j = 0; j < program_.num_contacts(); ++j)
    matrix_.block<3, 3>(3 * j, 3 * j) += ContactBlock(scaling, j);
  const int m = problem.num_linear_constraints();
  if (m > 0) {
    const Eigen::MatrixXd& a = problem.linear_rows();
    matrix_.noalias() +=
        a.transpose() * scaling.NonnegativeWInverseSquared().tail(m).asDiagonal() * a;
  }
  cholesky_.compute(matrix_);
  return cholesky_.info() == Eigen::Success;
}

bool KktSystem::FactorLowRank(const NesterovToddScaling& scaling) {
  const QcqpProblem& problem = program_.problem();
  const QcqpHessian& hessian = problem.hessian();
  for (int j = 0; j < program_.num_contacts(); ++j) {
    blocks_[j] = ContactBlock(scaling, j);
    blocks_[j].diagonal() += hessian.diagonal().segment<3>(3 * j);
    blocks_[j].diagonal().array() += regularization_;
  }
  const int m = problem.num_linear_constraints();
  const Eigen::VectorXd& weights = scaling.NonnegativeWInverseSquared();
  for (int i = 0; i < m; ++i) {
    const int j = row_contacts_[i];
    if (j < 0) continue;  // an all-zero row
    const Eigen::RowVector3d a = problem.linear_rows().block<1, 3>(i, 3 * j);
    blocks_[j].noalias() += weights[weights.size() - m + i] * a.transpose() * a;
  }
  return woodbury_.Compute(blocks_, hessian.factor());
}

void KktSystem::Solve(const NesterovToddScaling& scaling, const Eigen::VectorXd& r_x,
                      const Eigen::VectorXd& r_z, Eigen::VectorXd* dx, Eigen::VectorXd* dz) const {
  CHECK(dx != nullptr && dz != nullptr);
  ReducedSolve(scaling, r_x, r_z, dx, dz);
  // Iterative refinement against the unregularized, unreduced system: near the solution W is
  // ill-conditioned and the eliminated dz amplifies the error of dx.
  Eigen::VectorXd correction_x, correction_z;
  for (int i = 0; i < kRefinementSteps; ++i) {
    const Eigen::VectorXd error_x =
        r_x - program_.problem().hessian().Times(*dx) - program_.ApplyGTranspose(*dz);
    const Eigen::VectorXd error_z =
        r_z - program_.ApplyG(*dx) + scaling.ApplyW(scaling.ApplyW(*dz));
    ReducedSolve(scaling, error_x, error_z, &correction_x, &correction_z);
    *dx += correction_x;
    *dz += correction_z;
  }
}

void KktSystem::ReducedSolve(const NesterovToddScaling& scaling, const Eigen::VectorXd& r_x,
                             const Eigen::VectorXd& r_z, Eigen::VectorXd* dx,
                             Eigen::VectorXd* dz) const {
  const Eigen::VectorXd w_inv_sq_rz = scaling.ApplyWInverse(scaling.ApplyWInverse(r_z));
  const Eigen::VectorXd rhs = r_x + program_.ApplyGTranspose(w_inv_sq_rz);
  *dx = low_rank_ ? woodbury_.Solve(rhs) : Eigen::VectorXd(cholesky_.solve(rhs));
  *dz = scaling.ApplyWInverse(scaling.ApplyWInverse(program_.ApplyG(*dx))) - w_inv_sq_rz;
}

}  // namespace deformplan
