// A positive definite stand-in for an indefinite or singular Hessian, so that a Newton step is
// a descent direction (Nocedal & Wright §3.4, "Hessian modification"); the forward
// simulator's steps use it (docs/method.md §4).
#ifndef DEFORMPLAN_SOLVERS_MODIFIED_CHOLESKY_H_
#define DEFORMPLAN_SOLVERS_MODIFIED_CHOLESKY_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace deformplan {

// The Cholesky factor of H̃ = S + λ D, S = ½ (H + Hᵀ), D = diag(max(|S_kk|, δ max_k |S_kk|)),
// with λ = 0 when S is positive definite and otherwise the smallest λ = λ_0 10^m (λ_0 = 1e-8,
// m = 0, 1, …) for which the factorization succeeds. D scales the shift per coordinate:
// p mixes strains, metres and radians, whose Hessian entries differ by orders of magnitude,
// and a shift of the identity would be tiny for one and huge for another.
class ModifiedCholesky {
 public:
  explicit ModifiedCholesky(const Eigen::MatrixXd& hessian);

  // H̃⁻¹ b (b: n or n × k), of b's plain type.
  template <typename Rhs>
  typename Rhs::PlainObject Solve(const Eigen::MatrixBase<Rhs>& b) const {
    return llt_.solve(b);
  }
  // λ (0: H was used as it is).
  double shift() const { return shift_; }

 private:
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double shift_ = 0;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_MODIFIED_CHOLESKY_H_
