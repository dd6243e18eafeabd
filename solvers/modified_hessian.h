// A positive definite stand-in for an indefinite or singular Hessian, so that a Newton step is
// a descent direction (Nocedal & Wright §3.4, "Hessian modification"); the forward
// simulator's steps use it (docs/method.md §4).
#ifndef DEFORMPLAN_SOLVERS_MODIFIED_HESSIAN_H_
#define DEFORMPLAN_SOLVERS_MODIFIED_HESSIAN_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace deformplan {

// How an indefinite S = ½ (H + Hᵀ) is made positive definite, in the diagonally scaled
// coordinates S̄ = D^{-1/2} S D^{-1/2}, D = diag(max(|S_kk|, δ max_k |S_kk|)) (p mixes
// strains, metres and radians, whose Hessian entries differ by orders of magnitude).
enum class HessianModification {
  // H̃ = S + λ D with the smallest λ = λ_0 10^m (λ_0 = 1e-8) that factors: a damped step
  // in every direction, like a trust region. Without contacts the negative curvature is the
  // inertial term's own (large rotations), and this keeps Newton in the start's basin: on a
  // box spinning 3 rad per step the flip below jumped out of it and stalled.
  kShift,
  // S̄ = Q Λ Qᵀ, H̃ = D^{1/2} Q Λ̃ Qᵀ D^{1/2}, Λ̃ = Λ where λ > 0 and max(|λ|, max Λ) where
  // λ ≤ 0: the positive curvature is kept exactly, and only the negative directions get a
  // short, stiff step. With contacts held, E's negative curvature comes from the forces'
  // −Σ fᵀ ∂²v/∂p², in directions the contact QCQP holds anyway; a shift there also stiffens
  // the free directions (λ = 10–10⁴ on a letter-T landing, where Newton then crept at
  // |g| × 0.9 per iteration).
  kFlip,
};

class ModifiedHessian {
 public:
  ModifiedHessian(const Eigen::MatrixXd& hessian, HessianModification modification);

  // H̃⁻¹ b (b: n or n × k), of b's plain type.
  template <typename Rhs>
  typename Rhs::PlainObject Solve(const Eigen::MatrixBase<Rhs>& b) const {
    return llt_.solve(b);
  }
  // L⁻¹ b for the Cholesky factor H̃ = L Lᵀ: a Schur complement B H̃⁻¹ Bᵀ is then U Uᵀ with
  // U = (L⁻¹ Bᵀ)ᵀ, symmetric by construction (the contact solve's Delassus matrix).
  template <typename Rhs>
  typename Rhs::PlainObject HalfSolve(const Eigen::MatrixBase<Rhs>& b) const {
    return llt_.matrixL().solve(b);
  }
  // L b, so that |L r| measures in the units of H̃'s right-hand side a residual r taken in
  // U's coordinates (the contact solve's dual, solvers/contact_dual_newton.h).
  template <typename Rhs>
  typename Rhs::PlainObject HalfMultiply(const Eigen::MatrixBase<Rhs>& b) const {
    return llt_.matrixL() * b;
  }
  // False when H̃ = S (S was positive definite).
  bool modified() const { return modified_; }

 private:
  void Shift(const Eigen::MatrixXd& symmetric, const Eigen::VectorXd& scale);
  void Flip(const Eigen::MatrixXd& symmetric, const Eigen::VectorXd& scale);

  Eigen::LLT<Eigen::MatrixXd> llt_;
  bool modified_ = false;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_MODIFIED_HESSIAN_H_
