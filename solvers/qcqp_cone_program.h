// A frame's contact-force problem in the standard conic form the interior-point method solves.
#ifndef DEFORMPLAN_SOLVERS_QCQP_CONE_PROGRAM_H_
#define DEFORMPLAN_SOLVERS_QCQP_CONE_PROGRAM_H_

#include <Eigen/Core>
#include <vector>

#include "solvers/qcqp_cones.h"
#include "solvers/qcqp_problem.h"

namespace deformplan {

// Rows of one contact: the slack of contact j is C_j f_j (C_j is r × 3).
using ContactRows = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// minimize ½ xᵀ P x + qᵀ x  subject to  G x + s = h, s ∈ K,   x = f, P = H, q = g.
// The slack s stacks, per contact j, s_j = C_j f_j (G block −C_j, h block 0), either one
// second-order cone (C_j = [μ_j n_jᵀ; t_j1ᵀ; t_j2ᵀ]: μ_j n_jᵀ f_j ≥ |tangential part|) or r_j
// nonnegative rows (a polyhedral cone); then the linear constraints s_L = b − A f ≥ 0 (G = A,
// h = b). G is never formed: its block structure makes G x and Gᵀ z cost O(rows).
class ConeProgram {
 public:
  // contact_rows: one C_j per contact of `problem`, each 3 × 3 if `second_order`, else r × 3
  // with r the same for all contacts. `problem` must outlive this object.
  ConeProgram(const QcqpProblem& problem, std::vector<ContactRows> contact_rows, bool second_order);

  const QcqpProblem& problem() const { return problem_; }
  const ProductCone& cone() const { return cone_; }
  int num_contacts() const { return static_cast<int>(contact_rows_.size()); }
  const ContactRows& contact_rows(int j) const { return contact_rows_[j]; }
  bool second_order() const { return second_order_; }
  int rows_per_contact() const { return rows_per_contact_; }

  Eigen::VectorXd ApplyG(const Eigen::VectorXd& x) const;           // G x
  Eigen::VectorXd ApplyGTranspose(const Eigen::VectorXd& z) const;  // Gᵀ z
  const Eigen::VectorXd& h() const { return h_; }

 private:
  const QcqpProblem& problem_;
  std::vector<ContactRows> contact_rows_;
  bool second_order_;
  int rows_per_contact_;
  ProductCone cone_;
  Eigen::VectorXd h_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_CONE_PROGRAM_H_
