// Solves with M = blockdiag(B_1, …, B_k) + U Uᵀ, the B_j symmetric positive definite 3 × 3 blocks
// and U of 3k × p, by the Woodbury identity
//   M⁻¹ = B⁻¹ − B⁻¹ U (I + Uᵀ B⁻¹ U)⁻¹ Uᵀ B⁻¹:
// k 3 × 3 Cholesky factorizations and one p × p, so O(k p² + p³) to factor and O(k p) per solve
// against O(k³) and O(k²) for the dense matrix. It pays when p is below about 3k.
// Accuracy: the subtraction loses about log10(κ(B) / κ(M)) digits, so it suits a U Uᵀ that is
// no stiffer than B's stiffest direction (iterative refinement on the caller's side recovers a
// few lost digits, not fifteen).
#ifndef DEFORMPLAN_SOLVERS_BLOCK_LOW_RANK_FACTOR_H_
#define DEFORMPLAN_SOLVERS_BLOCK_LOW_RANK_FACTOR_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace deformplan {

class BlockLowRankFactor {
 public:
  // Factors blockdiag(blocks) + u uᵀ (u has 3 · blocks.size() rows). False when a block or the
  // capacitance matrix I + Uᵀ B⁻¹ U is not numerically positive definite.
  bool Compute(const std::vector<Eigen::Matrix3d>& blocks, const Eigen::MatrixXd& u);
  // M⁻¹ rhs for the last successful Compute.
  Eigen::VectorXd Solve(const Eigen::VectorXd& rhs) const;

 private:
  Eigen::VectorXd SolveBlocks(const Eigen::VectorXd& rhs) const;  // B⁻¹ rhs

  std::vector<Eigen::LLT<Eigen::Matrix3d>> blocks_;
  Eigen::MatrixXd u_;                       // U
  Eigen::MatrixXd block_solved_u_;          // B⁻¹ U
  Eigen::LLT<Eigen::MatrixXd> capacitance_;  // I + Uᵀ B⁻¹ U
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_BLOCK_LOW_RANK_FACTOR_H_
