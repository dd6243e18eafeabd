#include "solvers/qcqp_kkt.h"

#include <glog/logging.h>

#include <algorithm>

namespace deformplan {

KktSystem::KktSystem(const ConeProgram& program, double static_regularization)
    : program_(program), cholesky_(program.problem().num_variables()) {
  const Eigen::MatrixXd& hessian = program.problem().hessian();
  const double diagonal = hessian.size() > 0 ? hessian.diagonal().cwiseAbs().maxCoeff() : 0.0;
  regularization_ = static_regularization * std::max(1.0, diagonal);
  matrix_.resize(hessian.rows(), hessian.cols());
}

bool KktSystem::Factor(const NesterovToddScaling& scaling) {
  const QcqpProblem& problem = program_.problem();
  matrix_ = problem.hessian();
  matrix_.diagonal().array() += regularization_;
  const int r = program_.rows_per_contact();
  const Eigen::VectorXd& diagonal = scaling.NonnegativeWInverseSquared();
  for (int j = 0; j < program_.num_contacts(); ++j) {
    const ContactRows& c = program_.contact_rows(j);
    if (program_.second_order()) {
      const Eigen::Matrix3d c3 = c;  // fixed size: Eigen unrolls the 3 × 3 products
      matrix_.block<3, 3>(3 * j, 3 * j).noalias() +=
          c3.transpose() * scaling.SocWInverseSquared(j) * c3;
    } else {
      matrix_.block<3, 3>(3 * j, 3 * j).noalias() +=
          c.transpose() * diagonal.segment(r * j, r).asDiagonal() * c;
    }
  }
  const int m = problem.num_linear_constraints();
  if (m > 0) {
    const Eigen::MatrixXd& a = problem.linear_rows();
    matrix_.noalias() += a.transpose() * diagonal.tail(m).asDiagonal() * a;
  }
  cholesky_.compute(matrix_);
  return cholesky_.info() == Eigen::Success;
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
        r_x - program_.problem().hessian() * *dx - program_.ApplyGTranspose(*dz);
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
  *dx = cholesky_.solve(r_x + program_.ApplyGTranspose(w_inv_sq_rz));
  *dz = scaling.ApplyWInverse(scaling.ApplyWInverse(program_.ApplyG(*dx))) - w_inv_sq_rz;
}

}  // namespace deformplan
