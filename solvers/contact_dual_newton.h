// The contact problem of one forward-simulation Newton iteration (solvers/step_contacts.h)
// solved in its dual, whose unknowns are the step's free coordinates rather than the forces:
// 13 against up to 3K = 129 on the planar letter T standing on 43 contacts.
#ifndef DEFORMPLAN_SOLVERS_CONTACT_DUAL_NEWTON_H_
#define DEFORMPLAN_SOLVERS_CONTACT_DUAL_NEWTON_H_

#include <Eigen/Core>

namespace deformplan {

// The primal: min_f ½ fᵀ (U Uᵀ + ε I) f + cᵀ f over the friction cones f_j ∈ K_j (the QCQP
// of solvers/step_contacts.h with its compliance ε > 0, Delassus matrix A = U Uᵀ + ε I).
// Writing ½|Uᵀf|² = max_x (−xᵀUᵀf − ½|x|²) and ½ε|f|² = max_s (−sᵀf − |s|²/2ε) and
// exchanging min and max (strong duality: the primal is strictly convex and f = 0 is
// feasible) gives its dual, an unconstrained convex minimization over x ∈ R^m:
//   φ(x) = ½ |x|² + (1 / 2ε) Σ_j |Π_{K_j}(U_j x − c_j)|²,   f_j(x) = Π_{K_j}(U_j x − c_j) / ε,
// with ∇φ = x + Uᵀ f(x): at its minimizer x = −Uᵀf, f(x) is the primal's unique solution,
// and the contacts' motions y = A f + c = Π_{K*}(c − U x) lie in the dual cones with
// f_j ⊥ y_j by Moreau's decomposition. Only stationarity is approximate at an iterate; the
// cones and complementarity hold exactly. The compliance is what makes the dual smooth
// and picks one force distribution among redundant contacts (the one of least ε|f|²
// among those with the same Uᵀf); without it (ε = 0) the dual has no f(x) and the caller
// must use the interior-point QCQP.
struct ContactDualProblem {
  Eigen::MatrixXd factor;    // U: 3K × m.
  Eigen::VectorXd offset;    // c: 3K.
  Eigen::Matrix3Xd normals;  // 3 × K unit normals n_j.
  double friction = 0;       // μ > 0.
  double compliance = 0;     // ε > 0.
};

// φ(x); with `gradient`, ∇φ; with `hessian`, the generalized Hessian
// I + (1/ε) Σ_j U_jᵀ ∂Π_{K_j} U_j (positive definite); with `forces`, f(x). Null to skip.
double EvaluateContactDual(const ContactDualProblem& problem, const Eigen::VectorXd& x,
                           Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian,
                           Eigen::VectorXd* forces);

// x in extended precision: at the solution U_j x − c_j = ε f_j is ε relative to its terms,
// so a double x would leave f only 1e-16 / ε relative digits.
using ContactDualPoint = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

struct ContactDualResult {
  bool converged = false;  // |W ∇φ|∞ ≤ tolerance was reached.
  ContactDualPoint dual;   // x, m.
  Eigen::VectorXd forces;  // f(x), 3K.
  int iterations = 0;      // Newton steps taken.
};

// Semismooth Newton on φ from `start` (m) with an exact line search (φ is convex and C¹, so
// the root of the nondecreasing φ′ along a Newton direction exists and is found by
// bisection at O(K) per trial; a backtracking line search was cut to ~ε of the step
// whenever the step crossed a contact's change of mode). Near the solution, once the
// contacts' modes (separated, sticking, sliding) are settled, Newton's full step is taken.
// Each iteration is one m × m Cholesky factorization and O(K m²) to form the matrix.
// Converged when |W ∇φ(x)|∞ ≤ tolerance for the m × m `residual_weight` W (the caller maps
// ∇φ to its own units); not converged after max_iterations steps. x and U x − c are carried
// in extended precision, so f keeps about 1e-19 / ε relative digits.
ContactDualResult SolveContactDual(const ContactDualProblem& problem,
                                   const ContactDualPoint& start,
                                   const Eigen::MatrixXd& residual_weight, double tolerance,
                                   int max_iterations);

// The same from a start far from the solution: φ's curvature jumps by 1/ε where a contact
// changes mode, so from afar Newton's generalized Hessian does not describe φ and the
// iteration crawls. This follows the solutions for the compliances ε_0 = first_compliance,
// ε_0 / ratio, … down to ε (ratio > 1), each started at the last and given max_iterations
// steps; the result is the last level's, with the steps of all levels counted.
ContactDualResult SolveContactDualByContinuation(const ContactDualProblem& problem,
                                                 const ContactDualPoint& start,
                                                 const Eigen::MatrixXd& residual_weight,
                                                 double tolerance, int max_iterations,
                                                 double first_compliance, double ratio);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_DUAL_NEWTON_H_
