// The Newton system of the interior-point method, reduced to the force variables.
#ifndef DEFORMPLAN_SOLVERS_QCQP_KKT_H_
#define DEFORMPLAN_SOLVERS_QCQP_KKT_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

#include "solvers/block_low_rank_factor.h"
#include "solvers/qcqp_cone_program.h"
#include "solvers/qcqp_cones.h"

namespace deformplan {

// Solves the scaled KKT system
//   [ P   Gᵀ  ] [dx]   [r_x]
//   [ G  −W²  ] [dz] = [r_z]
// by eliminating dz = W⁻² (G dx − r_z), which leaves the 3k × 3k system
//   (P + δ I + Gᵀ W⁻² G) dx = r_x + Gᵀ W⁻² r_z.
// Gᵀ W⁻² G is block diagonal over contacts (plus AᵀDA for the linear rows), so the matrix is H
// plus 3 × 3 blocks: it is positive definite once δ > 0 even when H is only semidefinite.
// δ = static_regularization × max(1, max diag H); the residuals the solver iterates on are
// exact, so δ only perturbs the step, not the solution.
// When H = D + F Fᵀ (QcqpHessian::LowRank) with fewer columns than rows and every linear row
// acts on one contact (a bound on its normal force, say), the matrix is 3 × 3 blocks
// (D + δ I + CᵀW⁻²C + that contact's rows aᵀ W⁻² a) plus F Fᵀ, and is factored by the Woodbury
// identity (BlockLowRankFactor): O(k p²) instead of O(k³) per Newton step. A row coupling
// contacts takes the dense path: its weight W⁻² reaches 1e15 when it binds, far stiffer than the
// blocks, and the Woodbury subtraction would lose every digit (measured: 5–480% error).
class KktSystem {
 public:
  // Allocates the reduced matrix once; `program` must outlive this object.
  KktSystem(const ConeProgram& program, double static_regularization);

  // Assembles the matrix for the scaling's current W, in place, and factors it. False when the
  // Cholesky factorization fails (numerically indefinite matrix).
  bool Factor(const NesterovToddScaling& scaling);
  // True when the Woodbury path is taken: H is low-rank with fewer columns than rows and no
  // linear row couples two contacts.
  static bool UseLowRank(const QcqpProblem& problem);

  // Solves for the last factored matrix; r_x has n entries, r_z the cone's dimension.
  void Solve(const NesterovToddScaling& scaling, const Eigen::VectorXd& r_x,
             const Eigen::VectorXd& r_z, Eigen::VectorXd* dx, Eigen::VectorXd* dz) const;

 private:
  // Refinement steps per solve; two recover full accuracy in the tests' worst cases.
  static constexpr int kRefinementSteps = 2;

  bool FactorDense(const NesterovToddScaling& scaling);
  bool FactorLowRank(const NesterovToddScaling& scaling);
  // C_jᵀ W_j⁻² C_j: contact j's 3 × 3 block of Gᵀ W⁻² G.
  Eigen::Matrix3d ContactBlock(const NesterovToddScaling& scaling, int j) const;

  // One solve with the regularized reduced factorization.
  void ReducedSolve(const NesterovToddScaling& scaling, const Eigen::VectorXd& r_x,
                    const Eigen::VectorXd& r_z, Eigen::VectorXd* dx, Eigen::VectorXd* dz) const;

  const ConeProgram& program_;
  double regularization_;
  bool low_rank_;
  Eigen::MatrixXd matrix_;  // n × n reduced matrix (dense path)
  Eigen::LLT<Eigen::MatrixXd> cholesky_;
  std::vector<Eigen::Matrix3d> blocks_;  // per-contact blocks (low-rank path)
  std::vector<int> row_contacts_;        // the contact each linear row acts on (low-rank path)
  BlockLowRankFactor woodbury_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_KKT_H_
