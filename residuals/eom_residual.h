// C_EOM for one frame: the physics violation of the step that produces p_{i+1}.
#ifndef DEFORMPLAN_RESIDUALS_EOM_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_EOM_RESIDUAL_H_

#include <vector>

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// Data of frame i held constant during a P-step.
struct EomFrameData {
  double time_step = 0;                // h, s.
  Eigen::VectorXd dmp_target;          // r: D(t_i; W), the controller's force on u.
  std::vector<int> contact_vertices;   // K mesh vertices carrying external forces.
  Eigen::Matrix3Xd contact_forces;     // 3 × K world-frame forces f_E,j,i, N.
  // A force that follows from the trajectory, Q(p_{i+1}, p_i), e.g. FluidDrag for swimming
  // (where f_E is not a free variable: leave the contact set empty); null for none. Not owned;
  // must outlive the residual.
  const GeneralizedForce* external_force = nullptr;
};

// Weights of the physics terms and the kinetic vertex sum.
struct EomWeights {
  double eom = 1.0;  // λ_EOM.
  double dmp = 1.0;  // λ_DMP; the control q_i is eliminated in closed form against it.
  // F_ref, N: residuals are divided by it, so that λ_EOM weighs the physics violation in
  // units of a reference force (the planner uses the body's weight) against the task terms.
  double force_scale = 1.0;
  // The kinetic sum Σ_k w_k m_k (...) runs over these vertices with these weights: all
  // vertices with unit weights, or a kinetic cubature set.
  std::vector<int> kinetic_vertices;
  Eigen::VectorXd kinetic_weights;
};

// g_i(p) = K_i + ∇P(p_{i+1}) − Σ_j (∂v_j/∂p)ᵀ f_j − Q(p_{i+1}, p_i) − [D(t_i); 0],
// all derivatives at p_{i+1}, Q the optional external_force (zero when null), and the kinetic
// term K_i (docs/method.md §2) momentum-exact for any kinetic set:
//   c-rows:      M Δ²c / h²   (M the total mass, Δ²c = c_{i+1} − 2 c_i + c_{i−1}),
//   u-, w-rows:  Σ_k w_k m_k (∂y_k/∂p)ᵀ Δ²y_k / h²,  y_k = v_k − c = R(w) x̂_k(u),
// which is Σ_j m_j (∂v_j/∂p)ᵀ A_j / h² (A_j = Δ²v_j) for the full sum, since Σ_j m_j x̂_j = 0. The residual is
// S g_i / F_ref with S = diag(s_u I_r, s_rigid I_6): eliminating
// q_i = (λ_EOM a_i + λ_DMP D_i) / (λ_EOM + λ_DMP) (docs/method.md §5.1) from
// λ_EOM |a_i − q_i|² + λ_DMP |q_i − D_i|² leaves λ_EOM λ_DMP / (λ_EOM + λ_DMP) |a_i − D_i|²
// on the actuated u-block, so s_u = sqrt of that; the rigid block (c, w) is unactuated and
// weighs s_rigid = sqrt(λ_EOM).
//
// Parameter blocks (each n = r + 6): [p_{i+1}, p_i, p_{i−1}]; for the first frame the start
// is at rest (p_{−1} = p_0) and the blocks are [p_1, p_0] with A = v(p_1) − v(p_0).
class EomResidual final : public ceres::CostFunction {
 public:
  EomResidual(const ReducedModel& model, const EomWeights& weights, EomFrameData frame,
              bool first_frame);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  // The unweighted g_i without the control term (n): its u-block is the a_i of the Q-step,
  // its rigid block the "hand of god" force and torque the plan leans on.
  Eigen::VectorXd Force(double const* const* parameters) const;

  // The diagonal of S / F_ref (n): the residual is scale() ⊙ g_i.
  const Eigen::VectorXd& scale() const { return scale_; }

 private:
  // Coefficient of each block in A: {1, −2, 1}, or {1, −1} for the first frame.
  std::vector<double> coefficients_;
  const ReducedModel& model_;
  const EomWeights& weights_;
  EomFrameData frame_;
  Eigen::VectorXd scale_;  // n: diagonal of S.
  std::vector<int> vertices_;  // Kinetic vertices followed by contact vertices.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_EOM_RESIDUAL_H_
