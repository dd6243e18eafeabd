#include "solvers/contact_dual_newton.h"

#include <algorithm>
#include <utility>

#include <Eigen/Cholesky>
#include <glog/logging.h>

#include "solvers/friction_cone_projection.h"

namespace deformplan {
namespace {

// Bisection steps of the line search: the bracket [0, 1] shrinks to 2^-48 of the step.
constexpr int kBisections = 48;

// Why the dual point is in extended precision (ContactDualPoint): at the solution
// w_j = U_j x − c_j = ε f_j is ε relative to U x and c: a double x and w would leave f only
// 1e-16 / ε relative digits (1e-7 at the simulator's ε = 1e-9, measured: the forces'
// rounding then moved Bᵀf by 1e-8 F between solves, above the step's 1e-9 F residual
// tolerance, and Newton never converged). x and w in long double (64-bit mantissa on x86)
// keep w to 1e-16 of itself.
using ExtendedVector = ContactDualPoint;

// w = U x − c (3K), in extended precision.
ExtendedVector ConeArguments(const ContactDualProblem& problem, const ExtendedVector& x) {
  const Eigen::Index rows = problem.factor.rows(), m = problem.factor.cols();
  CHECK_EQ(problem.offset.size(), rows);
  CHECK_EQ(problem.normals.cols() * 3, rows);
  CHECK_EQ(x.size(), m);
  ExtendedVector w(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    long double row = -static_cast<long double>(problem.offset[i]);
    for (Eigen::Index c = 0; c < m; ++c)
      row += static_cast<long double>(problem.factor(i, c)) * x[c];
    w[i] = row;
  }
  return w;
}

// Π_{K_j}(w_j) stacked into *projected; with `hessian`, (1/ε) Σ_j U_jᵀ ∂Π_{K_j} U_j added.
void Project(const ContactDualProblem& problem, const ExtendedVector& w,
             Eigen::VectorXd* projected, Eigen::MatrixXd* hessian) {
  const int k = static_cast<int>(problem.normals.cols());
  projected->resize(3 * k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d w_j = w.segment<3>(3 * j).cast<double>();
    const FrictionConeProjection p =
        ProjectOntoFrictionCone(w_j, problem.normals.col(j), problem.friction);
    projected->segment<3>(3 * j) = p.point;
    if (hessian && !p.point.isZero(0)) {
      const auto u_j = problem.factor.middleRows<3>(3 * j);
      hessian->noalias() += u_j.transpose() * (p.jacobian * u_j) / problem.compliance;
    }
  }
}

// ∇φ = x + Uᵀ Π / ε (double: its rounding, 1e-16 |x|, is not amplified by 1/ε).
Eigen::VectorXd Gradient(const ContactDualProblem& problem, const ExtendedVector& x,
                         const Eigen::VectorXd& projected) {
  return x.cast<double>() + (problem.factor.transpose() * projected) / problem.compliance;
}

// φ'(α) along x + α s, with w and v = U s: xᵀs + α |s|² + (1/ε) Σ_j Π_{K_j}(w_j + α v_j)ᵀ v_j,
// nondecreasing in α since φ is convex.
double Slope(const ContactDualProblem& problem, const ExtendedVector& w,
             const Eigen::VectorXd& v, double x_step, double step_norm2, double alpha) {
  const int k = static_cast<int>(problem.normals.cols());
  double cones = 0;
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d v_j = v.segment<3>(3 * j);
    const Eigen::Vector3d w_j =
        (w.segment<3>(3 * j) + (alpha * v_j).cast<long double>()).cast<double>();
    cones += ProjectOntoFrictionCone(w_j, problem.normals.col(j), problem.friction).point.dot(v_j);
  }
  return x_step + alpha * step_norm2 + cones / problem.compliance;
}

}  // namespace

double EvaluateContactDual(const ContactDualProblem& problem, const Eigen::VectorXd& x,
                           Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian,
                           Eigen::VectorXd* forces) {
  CHECK_GT(problem.compliance, 0.0);
  const ExtendedVector extended = x.cast<long double>();
  if (hessian) hessian->setIdentity(x.size(), x.size());
  Eigen::VectorXd projected;
  Project(problem, ConeArguments(problem, extended), &projected, hessian);
  if (gradient) *gradient = Gradient(problem, extended, projected);
  if (forces) *forces = projected / problem.compliance;
  return 0.5 * x.squaredNorm() + 0.5 * projected.squaredNorm() / problem.compliance;
}

ContactDualResult SolveContactDual(const ContactDualProblem& problem,
                                   const ContactDualPoint& start,
                                   const Eigen::MatrixXd& residual_weight, double tolerance,
                                   int max_iterations) {
  CHECK_GT(problem.compliance, 0.0);
  const Eigen::Index m = start.size();
  ContactDualResult result;
  ExtendedVector& x = result.dual;
  x = start;
  Eigen::VectorXd projected;
  Eigen::MatrixXd hessian(m, m);
  for (;; ++result.iterations) {
    const ExtendedVector w = ConeArguments(problem, x);
    hessian.setIdentity();
    Project(problem, w, &projected, &hessian);
    const Eigen::VectorXd gradient = Gradient(problem, x, projected);
    if ((residual_weight * gradient).lpNorm<Eigen::Infinity>() <= tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == max_iterations) break;
    const Eigen::LLT<Eigen::MatrixXd> llt(hessian);
    if (llt.info() != Eigen::Success) break;
    const Eigen::VectorXd step = -llt.solve(gradient);
    // Exact line search: φ is convex and piecewise smooth along the step, and with the huge
    // curvature 1/ε of a contact that turns active an Armijo backtracking cut the step to
    // ~ε of its length whenever the direction crossed a contact's mode (measured: a third
    // of the letter T's solves ran out of 100 Newton steps). The root of the nondecreasing
    // φ'(α) on [0, 1] by bisection costs O(K) per trial, without m.
    const Eigen::VectorXd v = problem.factor * step;
    const double x_step = x.cast<double>().dot(step), step_norm2 = step.squaredNorm();
    double alpha = 1;
    if (Slope(problem, w, v, x_step, step_norm2, 1.0) > 0) {
      double low = 0, high = 1;
      for (int b = 0; b < kBisections; ++b) {
        const double middle = 0.5 * (low + high);
        (Slope(problem, w, v, x_step, step_norm2, middle) > 0 ? high : low) = middle;
      }
      alpha = high;
    }
    x += (alpha * step).cast<long double>();
  }
  result.forces = projected / problem.compliance;
  return result;
}

ContactDualResult SolveContactDualByContinuation(const ContactDualProblem& problem,
                                                 const ContactDualPoint& start,
                                                 const Eigen::MatrixXd& residual_weight,
                                                 double tolerance, int max_iterations,
                                                 double first_compliance, double ratio) {
  CHECK_GT(ratio, 1.0);
  ContactDualProblem level = problem;
  ContactDualPoint x = start;
  int iterations = 0;
  for (level.compliance = std::max(first_compliance, problem.compliance);
       level.compliance > problem.compliance; level.compliance /= ratio) {
    ContactDualResult solved = SolveContactDual(level, x, residual_weight, tolerance,
                                                max_iterations);
    iterations += solved.iterations;
    x = std::move(solved.dual);
  }
  ContactDualResult result = SolveContactDual(problem, x, residual_weight, tolerance,
                                              max_iterations);
  result.iterations += iterations;
  return result;
}

}  // namespace deformplan
