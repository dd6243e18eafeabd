// Anderson acceleration of a fixed-point iteration x ← G(x) (Walker & Ni, "Anderson
// acceleration for fixed-point iterations", SIAM J. Numer. Anal. 49(4), 2011, type II). The
// forward simulator's contact solve uses it for the De Saxcé shift (solvers/step_contacts.h),
// whose plain iteration only contracts by a constant factor per solve.
#ifndef DEFORMPLAN_SOLVERS_ANDERSON_ACCELERATION_H_
#define DEFORMPLAN_SOLVERS_ANDERSON_ACCELERATION_H_

#include <vector>

#include <Eigen/Core>

namespace deformplan {

// With residuals f_k = G(x_k) − x_k and the last m differences ΔF, ΔG of the f's and G's,
//   x_{k+1} = G(x_k) − ΔG γ,  γ = argmin |f_k − ΔF γ|₂,
// which for an affine G is GMRES on x = G(x): it reaches the fixed point of an n-dimensional
// affine map in at most n + 1 evaluations with m ≥ n, where the plain iteration only
// contracts by G's spectral radius per evaluation.
class AndersonAcceleration {
 public:
  explicit AndersonAcceleration(int memory);  // m ≥ 1.

  // The next iterate from x_k and G(x_k) (the same size on every call).
  Eigen::VectorXd Next(const Eigen::VectorXd& x, const Eigen::VectorXd& g);

 private:
  int memory_;
  std::vector<Eigen::VectorXd> residual_differences_;  // ΔF, oldest first.
  std::vector<Eigen::VectorXd> value_differences_;     // ΔG.
  Eigen::VectorXd last_residual_, last_value_;         // f_{k−1}, G(x_{k−1}); empty at first.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_ANDERSON_ACCELERATION_H_
