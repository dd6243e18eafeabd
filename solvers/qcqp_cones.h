// Jordan algebra of the product cone the interior-point method works in: three-dimensional
// second-order cones Q = {u : u_0 ≥ |(u_1, u_2)|} followed by nonnegative rows, and the
// Nesterov–Todd scaling of a primal-dual pair of slacks.
#ifndef DEFORMPLAN_SOLVERS_QCQP_CONES_H_
#define DEFORMPLAN_SOLVERS_QCQP_CONES_H_

#include <Eigen/Core>
#include <vector>

namespace deformplan {

// A vector of this cone has 3 · num_soc entries (one 3-block per second-order cone) followed by
// num_nonnegative entries. Both cones are self-dual, so slacks s and multipliers z share it.
class ProductCone {
 public:
  ProductCone(int num_soc, int num_nonnegative);

  int num_soc() const { return num_soc_; }
  int dimension() const { return 3 * num_soc_ + num_nonnegative_; }
  // The barrier degree ν: 1 per second-order cone and per nonnegative row, so sᵀz / ν is the
  // barrier parameter μ of the central path s ∘ z = μ e.
  int degree() const { return num_soc_ + num_nonnegative_; }

  // The identity e of the Jordan product: (1, 0, 0) per second-order cone, 1 per row.
  Eigen::VectorXd Identity() const;
  // The Jordan product u ∘ v: (u_0 v_0 + u_1ᵀv_1, u_0 v_1 + v_0 u_1) per cone, u_i v_i per row.
  Eigen::VectorXd Product(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const;
  // The x with λ ∘ x = v, for λ in the interior.
  Eigen::VectorXd SolveProduct(const Eigen::VectorXd& lambda, const Eigen::VectorXd& v) const;
  // The largest α ≥ 0 with u + α du in the cone (u interior); infinity if there is none.
  double MaxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du) const;
  // The smallest t with u + t e on the cone (negative when u is interior): the worst block's
  // |u_1| − u_0, or −u_i.
  double BoundaryShift(const Eigen::VectorXd& u) const;

 private:
  int num_soc_;
  int num_nonnegative_;
};

// The Nesterov–Todd scaling W of interior slacks (s, z): the symmetric positive definite,
// block-diagonal matrix with W z = W⁻¹ s =: λ. It symmetrizes the linearized complementarity
// condition, so the Newton system reduces to a symmetric positive definite matrix.
class NesterovToddScaling {
 public:
  explicit NesterovToddScaling(const ProductCone& cone);

  void Update(const Eigen::VectorXd& s, const Eigen::VectorXd& z);

  const Eigen::VectorXd& lambda() const { return lambda_; }
  Eigen::VectorXd ApplyW(const Eigen::VectorXd& v) const;
  Eigen::VectorXd ApplyWInverse(const Eigen::VectorXd& v) const;
  // W⁻² restricted to second-order cone `j` (3 × 3), and to the nonnegative rows (diagonal).
  const Eigen::Matrix3d& SocWInverseSquared(int j) const { return soc_w_inverse_squared_[j]; }
  const Eigen::VectorXd& NonnegativeWInverseSquared() const { return nonnegative_w_inv_sq_; }

 private:
  const ProductCone& cone_;
  std::vector<Eigen::Matrix3d> soc_w_;
  std::vector<Eigen::Matrix3d> soc_w_inverse_;
  std::vector<Eigen::Matrix3d> soc_w_inverse_squared_;
  Eigen::VectorXd nonnegative_w_;         // sqrt(s_i / z_i)
  Eigen::VectorXd nonnegative_w_inv_sq_;  // z_i / s_i
  Eigen::VectorXd lambda_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_CONES_H_
