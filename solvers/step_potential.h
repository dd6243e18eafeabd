// The backward-Euler incremental potential of one forward-simulation step (docs/method.md §2,
// C_EOM; §4: the DMP drives the body open-loop). Its gradient is the C_EOM residual g_i of the
// plan with the control applied in full, so a step that minimizes it satisfies the plan's
// equations of motion exactly.
#ifndef DEFORMPLAN_SOLVERS_STEP_POTENTIAL_H_
#define DEFORMPLAN_SOLVERS_STEP_POTENTIAL_H_

#include <vector>

#include <Eigen/Core>

#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// The kinetic vertex sum Σ_k w_k m_k (...) of C_EOM: the plan's kinetic cubature, or every
// vertex with unit weight.
struct KineticSum {
  std::vector<int> vertices;
  Eigen::VectorXd weights;  // One per vertex, > 0.
};

// Contact forces held fixed while the potential is evaluated.
struct HeldForces {
  std::vector<int> vertices;  // K mesh vertices.
  Eigen::Matrix3Xd forces;    // 3 × K world-frame forces f_j, N.
};

// For the step p_i → p (= p_{i+1}) with time step h, control q and held contact forces f,
// with the kinetic term split as C_EOM splits it (exact momentum: the centre of mass c carries
// the total mass M, the kinetic set the motion relative to it, y_k = v_k − c = R x̂_k(u)):
//   E(p) = M / (2 h²) |c − c̃|² + Σ_k w_k m_k / (2 h²) |y_k(p) − ỹ_k|² + P(p) − qᵀu
//          − Σ_j f_jᵀ v_j(p),
//   c̃ = 2 c_i − c_{i−1},  ỹ_k = 2 y_k(p_i) − y_k(p_{i−1})  (the inertial predictions),
// so ∇E is the g_i of EomResidual (residuals/eom_residual.h) without its scaling: its c rows
// M Δ²c / h², its u and w rows Σ_k w_k m_k (∂y_k/∂p)ᵀ Δ²y_k / h², plus ∇P − [q; 0] − Σ_j
// (∂v_j/∂p)ᵀ f_j. An external force Q(p, p_i) (the drag) has no potential in general (its normals
// turn with p): Gradient adds −Q and Hessian −∂Q/∂p, and the line search measures its work
// along a segment with ExternalForce (trapezoidal rule). Q is read through
// GeneralizedForce::EvaluateAtVertices: its vertices at p_i once per step, at p with the other
// sums' vertices, and its curvature in their contraction.
//
// Holds references to its arguments, which must outlive it.
class StepPotential {
 public:
  StepPotential(const ReducedModel& model, const KineticSum& kinetic, double time_step,
                const Eigen::VectorXd& control, const Eigen::VectorXd& current,
                const Eigen::VectorXd& previous, const GeneralizedForce* external_force);

  // E(p) with the forces held; `magnitude` (if non-null) gets the scale of its rounding error
  // (divided by ε): the sizes of its terms, the kinetic one as 2 |v − ṽ| (|v| + |ṽ|)·wm/(2h²).
  double Energy(const Eigen::VectorXd& p, const HeldForces& held, double* magnitude) const;

  // g = ∇E − Q (n) and, if `hessian` is non-null, ∂g/∂p (n × n; symmetric without Q); if
  // `external` is non-null, Q itself (n), which the line search needs at its start.
  void Gradient(const Eigen::VectorXd& p, const HeldForces& held, Eigen::VectorXd* gradient,
                Eigen::MatrixXd* hessian, Eigen::VectorXd* external = nullptr) const;

  // Q(p, p_i) (n); zero without an external force.
  Eigen::VectorXd ExternalForce(const Eigen::VectorXd& p) const;

  const Eigen::VectorXd& current() const { return current_; }
  // ε Σ_k w_k m_k |ṽ_k| / h², N: the rounding error of the kinetic sum in the gradient, which
  // grows as 1/h² and bounds how small |g| can be made.
  double rounding_force() const { return rounding_force_; }

 private:
  const ReducedModel& model_;
  const KineticSum& kinetic_;
  double inv_h2_;
  const Eigen::VectorXd& control_;
  const Eigen::VectorXd& current_;
  const GeneralizedForce* external_force_;
  Eigen::Matrix3Xd predicted_;  // 3 × |kinetic|: ỹ_k.
  Eigen::Vector3d predicted_centre_;  // c̃
  // 3 × |external_force_->vertices()|: their positions at p_i, evaluated once per step.
  Eigen::Matrix3Xd external_now_;
  double rounding_force_ = 0;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_STEP_POTENTIAL_H_
