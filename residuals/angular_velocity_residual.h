// The angular-velocity task term for one frame: the body spins at a target rate (rolling).
#ifndef DEFORMPLAN_RESIDUALS_ANGULAR_VELOCITY_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_ANGULAR_VELOCITY_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(weight) (ω_i − ω) ∈ R^3 with the world-frame angular velocity of the step
//   ω_i = log(R(w_i) R(w_{i−1})ᵀ) / h,
// log the rotation vector (|·| < π) of the step rotation Q_i = R_i R_{i−1}ᵀ, which maps the
// body of frame i−1 onto that of frame i (R_i = Q_i R_{i−1}). A body spinning steadily at ω
// (R(t) = exp(t[ω]×) R_0, any axis) gives exactly ω_i = ω, and the value does not depend on how
// many turns w has accumulated. Exact Jacobians: a left perturbation R_i → exp([ε]×) R_i changes
// log Q_i by J_l⁻¹(φ) ε (φ = log Q_i, J_l the left Jacobian of SO(3)), and ∂R/∂w_k Rᵀ = [ε_k]×
// gives ε_k for each rotation-vector entry; R_{i−1} enters as Q_i → Q_i exp(−[ε]×), i.e. the
// left perturbation −Q_i ε.
// Parameter blocks: [p_i, p_{i−1}] (n each); only their w-blocks enter. Evaluate returns false
// (a failed evaluation, which Ceres' LM answers with a shorter step) when |φ| comes within
// kMaxStepAngleGap of π, where log is not differentiable: a step rotation of half a turn is
// not a meaningful angular velocity anyway.
class AngularVelocityResidual final : public ceres::CostFunction {
 public:
  static constexpr double kMaxStepAngleGap = 1e-6;  // rad.

  AngularVelocityResidual(const FrameLayout& layout, const Eigen::Vector3d& omega, double time_step,
                          double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FrameLayout layout_;
  Eigen::Vector3d omega_;  // Target ω, world frame, rad/s.
  double time_step_;       // h, s.
  double sqrt_weight_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_ANGULAR_VELOCITY_RESIDUAL_H_
