// The Hessian H of a frame's contact-force objective, dense or in the low-rank form the planner's
// frames have. A P-step frame's objective is |B f − r|² plus per-contact penalties (docs/method.md
// §5, the Eq. 4.6 terms that depend on f): H = D + F Fᵀ with D diagonal and F = √2 Bᵀ of
// 3k × n, n the reduced model's DOF (r + 6, at most r + 3 planar) however many contacts k the
// frame has. Keeping that form lets the interior-point method factor its KKT matrix in O(k n²)
// instead of O(k³) (see KktSystem).
#ifndef DEFORMPLAN_SOLVERS_QCQP_HESSIAN_H_
#define DEFORMPLAN_SOLVERS_QCQP_HESSIAN_H_

#include <Eigen/Core>

#include "core/base/status.h"

namespace deformplan {

class QcqpHessian {
 public:
  // Any symmetric positive semidefinite 3k × 3k matrix.
  static QcqpHessian Dense(Eigen::MatrixXd matrix);
  // H = diag(diagonal) + factor factorᵀ: diagonal ≥ 0 (3k), factor 3k × p (p may be 0).
  static QcqpHessian LowRank(Eigen::VectorXd diagonal, Eigen::MatrixXd factor);

  int size() const;
  bool is_low_rank() const { return low_rank_; }
  // The dense matrix (Dense only).
  const Eigen::MatrixXd& dense() const;
  // D and F (LowRank only).
  const Eigen::VectorXd& diagonal() const;
  const Eigen::MatrixXd& factor() const;

  Eigen::VectorXd Times(const Eigen::VectorXd& x) const;  // H x, O(k p) for the low-rank form
  Eigen::MatrixXd ToDense() const;                        // H, formed (O(k² p) when low-rank)
  Eigen::VectorXd Diagonal() const;                       // diag H

  // Error naming `field` ("QcqpProblem.hessian") if the sizes do not match 3k = `size`, an
  // entry is not finite, the dense form is not symmetric or D has a negative entry.
  Status Validate(int size, const std::string& field) const;

 private:
  bool low_rank_ = false;
  Eigen::MatrixXd dense_;     // 3k × 3k (Dense)
  Eigen::VectorXd diagonal_;  // 3k (LowRank)
  Eigen::MatrixXd factor_;    // 3k × p (LowRank)
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_HESSIAN_H_
