// One frame's contact-force problem: a convex quadratic objective over k contact forces, one
// friction cone per contact, and optional linear constraints.
#ifndef DEFORMPLAN_SOLVERS_QCQP_PROBLEM_H_
#define DEFORMPLAN_SOLVERS_QCQP_PROBLEM_H_

#include <Eigen/Core>

#include "core/base/status.h"
#include "solvers/qcqp_hessian.h"

namespace deformplan {

// minimize    ½ fᵀ H f + gᵀ f          over f = (f_1, …, f_k) ∈ R^{3k}, f_j = f[3j, 3j+3)
// subject to  n_jᵀ f_j ≥ 0, |f_j − (n_jᵀ f_j) n_j| ≤ μ_j n_jᵀ f_j   for every contact j
//             A f ≤ b                                                (m rows, m may be 0)
// n_j is the unit environment normal at contact j and μ_j > 0 its friction coefficient; μ = 0
// (frictionless) is rejected because that cone has no interior for an interior-point method.
// H must be symmetric positive semidefinite (symmetry is checked, definiteness is not: an
// indefinite H ends in kNumericalError or a wrong certificate); it is dense or, when the caller
// has it in that form, diagonal plus low rank (QcqpHessian), which the solver exploits. Immutable except through
// UpdateObjective, which the outer optimizer calls when only H and g change between iterations.
class QcqpProblem {
 public:
  // hessian: 3k × 3k H; gradient: 3k g; normals: 3 × k unit n_j; friction: k μ_j;
  // linear_rows: m × 3k A and linear_bounds: m b (both may be empty). Errors name the field.
  static StatusOr<QcqpProblem> Create(QcqpHessian hessian, Eigen::VectorXd gradient,
                                      Eigen::Matrix3Xd normals, Eigen::VectorXd friction,
                                      Eigen::MatrixXd linear_rows = Eigen::MatrixXd(),
                                      Eigen::VectorXd linear_bounds = Eigen::VectorXd());

  // Replaces H and g (same sizes and checks as Create); contacts and constraints are kept.
  Status UpdateObjective(QcqpHessian hessian, Eigen::VectorXd gradient);

  int num_contacts() const { return static_cast<int>(normals_.cols()); }
  int num_variables() const { return 3 * num_contacts(); }
  int num_linear_constraints() const { return static_cast<int>(linear_rows_.rows()); }

  const QcqpHessian& hessian() const { return hessian_; }
  const Eigen::VectorXd& gradient() const { return gradient_; }
  const Eigen::Matrix3Xd& normals() const { return normals_; }
  const Eigen::VectorXd& friction() const { return friction_; }
  const Eigen::MatrixXd& linear_rows() const { return linear_rows_; }
  const Eigen::VectorXd& linear_bounds() const { return linear_bounds_; }
  // Rows (n_j, t_j1, t_j2): an orthonormal contact frame, t_j1 and t_j2 tangent to the ground.
  Eigen::Matrix3d ContactFrame(int contact) const;

  // ½ fᵀ H f + gᵀ f.
  double Objective(const Eigen::VectorXd& forces) const;

 private:
  QcqpProblem() = default;

  QcqpHessian hessian_;            // 3k × 3k
  Eigen::VectorXd gradient_;       // 3k
  Eigen::Matrix3Xd normals_;       // 3 × k
  Eigen::VectorXd friction_;       // k
  Eigen::Matrix3Xd tangents_;      // 3 × 2k: columns 2j and 2j + 1 span contact j's tangent plane
  Eigen::MatrixXd linear_rows_;    // m × 3k
  Eigen::VectorXd linear_bounds_;  // m
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_PROBLEM_H_
