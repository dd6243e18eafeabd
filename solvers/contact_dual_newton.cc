#include "solvers/contact_dual_newton.h"

#include <Eigen/Cholesky>
#include <glog/logging.h>

#include "solvers/friction_cone_projection.h"

namespace deformplan {
namespace {

constexpr double kArmijo = 1e-4;
constexpr double kShortestStep = 1e-10;

// Why the dual point is in extended precision (ContactDualPoint): at the solution w_j = U_j x − c_j = ε f_j is ε
// relative to U x and c: a double x and w would leave f only 1e-16 / ε relative digits
// (1e-7 at the simulator's ε = 1e-9, measured: the forces' rounding then moved Bᵀf by
// 1e-8 F between solves, above the step's 1e-9 F residual tolerance, and Newton never
// converged). x and w in long double (64-bit mantissa on x86) keep w to 1e-16 of itself.
using ExtendedVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// Σ_j |Π_{K_j}(w_j)|² at x; Π stacked into *projected, and with `hessian` the sum
// Σ_j U_jᵀ ∂Π_{K_j} U_j added to it.
double ConeTerms(const ContactDualProblem& problem, const ExtendedVector& x,
                 Eigen::VectorXd* projected, Eigen::MatrixXd* hessian, double weight) {
  const int k = static_cast<int>(problem.normals.cols());
  const Eigen::Index m = problem.factor.cols();
  CHECK_EQ(problem.factor.rows(), 3 * k);
  CHECK_EQ(problem.offset.size(), 3 * k);
  CHECK_EQ(x.size(), m);
  projected->resize(3 * k);
  double sum = 0;
  for (int j = 0; j < k; ++j) {
    Eigen::Vector3d w;
    for (int i = 0; i < 3; ++i) {
      long double row = -static_cast<long double>(problem.offset[3 * j + i]);
      for (Eigen::Index c = 0; c < m; ++c)
        row += static_cast<long double>(problem.factor(3 * j + i, c)) * x[c];
      w[i] = static_cast<double>(row);
    }
    const FrictionConeProjection p =
        ProjectOntoFrictionCone(w, problem.normals.col(j), problem.friction);
    projected->segment<3>(3 * j) = p.point;
    sum += p.point.squaredNorm();
    if (hessian && !p.point.isZero(0)) {
      const auto u_j = problem.factor.middleRows<3>(3 * j);
      hessian->noalias() += weight * u_j.transpose() * (p.jacobian * u_j);
    }
  }
  return sum;
}

// ∇φ = x + Uᵀ Π / ε (double: its rounding, 1e-16 |x|, is not amplified by 1/ε).
Eigen::VectorXd Gradient(const ContactDualProblem& problem, const ExtendedVector& x,
                         const Eigen::VectorXd& projected) {
  return x.cast<double>() + (problem.factor.transpose() * projected) / problem.compliance;
}

}  // namespace

double EvaluateContactDual(const ContactDualProblem& problem, const Eigen::VectorXd& x,
                           Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian,
                           Eigen::VectorXd* forces) {
  CHECK_GT(problem.compliance, 0.0);
  const double inverse = 1.0 / problem.compliance;
  const ExtendedVector extended = x.cast<long double>();
  if (hessian) hessian->setIdentity(x.size(), x.size());
  Eigen::VectorXd projected;
  const double penalty = ConeTerms(problem, extended, &projected, hessian, inverse);
  if (gradient) *gradient = Gradient(problem, extended, projected);
  if (forces) *forces = inverse * projected;
  return 0.5 * x.squaredNorm() + 0.5 * inverse * penalty;
}

ContactDualResult SolveContactDual(const ContactDualProblem& problem,
                                   const ContactDualPoint& start,
                                   const Eigen::MatrixXd& residual_weight, double tolerance,
                                   int max_iterations) {
  CHECK_GT(problem.compliance, 0.0);
  const double inverse = 1.0 / problem.compliance;
  const Eigen::Index m = start.size();
  ContactDualResult result;
  ExtendedVector& x = result.dual;
  x = start;
  Eigen::VectorXd projected, trial_projected;
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Identity(m, m);
  double penalty = ConeTerms(problem, x, &projected, &hessian, inverse);
  Eigen::VectorXd gradient = Gradient(problem, x, projected);
  for (;; ++result.iterations) {
    if ((residual_weight * gradient).lpNorm<Eigen::Infinity>() <= tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == max_iterations) break;
    const Eigen::LLT<Eigen::MatrixXd> llt(hessian);
    if (llt.info() != Eigen::Success) break;
    const Eigen::VectorXd step = -llt.solve(gradient);
    const double slope = gradient.dot(step);
    if (!(slope < 0)) break;
    // Armijo on φ(x + α s) − φ(x) = α xᵀs + ½ α² |s|² + (P(x + α s) − P(x)) / 2ε, formed as
    // that difference: φ itself is ½|x|² and its decrease near the solution is far below
    // its rounding.
    const double x_step = x.cast<double>().dot(step);
    double alpha = 1;
    double trial_penalty = 0;
    bool accepted = false;
    for (; alpha >= kShortestStep; alpha *= 0.5) {
      trial_penalty = ConeTerms(problem, x + (alpha * step).cast<long double>(),
                                &trial_projected, nullptr, inverse);
      const double decrease = alpha * x_step + 0.5 * alpha * alpha * step.squaredNorm() +
                              0.5 * inverse * (trial_penalty - penalty);
      if (decrease <= kArmijo * alpha * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;  // A stall at φ's rounding.
    x += (alpha * step).cast<long double>();
    hessian.setIdentity();
    penalty = ConeTerms(problem, x, &projected, &hessian, inverse);
    gradient = Gradient(problem, x, projected);
  }
  result.forces = inverse * projected;
  return result;
}

}  // namespace deformplan
