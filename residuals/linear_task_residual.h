// Task terms that are linear in the frame configurations: centre-of-mass targets and
// velocities, jump height, waypoints. (Orientation and angular velocity are not linear in p:
// see orientation_residual.h and angular_velocity_residual.h.)
#ifndef DEFORMPLAN_RESIDUALS_LINEAR_TASK_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_LINEAR_TASK_RESIDUAL_H_

#include <memory>
#include <vector>

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(weight) (Σ_b coefficient_b · S p_b − target), with S (m × n) a fixed selection of
// the frame configuration (e.g. the c-block), one parameter block p_b (n) per coefficient.
class LinearTaskResidual final : public ceres::CostFunction {
 public:
  LinearTaskResidual(Eigen::MatrixXd selection, std::vector<double> coefficients,
                     Eigen::VectorXd target, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::MatrixXd selection_;  // m × n.
  std::vector<double> coefficients_;
  Eigen::VectorXd target_;     // m.
  double sqrt_weight_;
};

// Centre of mass c_i at `point` (blocks: [p_i]). Waypoints are one of these per waypoint.
std::unique_ptr<ceres::CostFunction> MakeComTargetResidual(const FrameLayout& layout,
                                                           const Eigen::Vector3d& point,
                                                           double weight);
// Centre-of-mass velocity (c_{i+1} − c_i)/h = `velocity` (blocks: [p_{i+1}, p_i]).
std::unique_ptr<ceres::CostFunction> MakeComVelocityResidual(const FrameLayout& layout,
                                                             const Eigen::Vector3d& velocity,
                                                             double time_step, double weight);
// Height of the centre of mass along unit `up`: upᵀ c_i = `height` (blocks: [p_i]).
std::unique_ptr<ceres::CostFunction> MakeHeightResidual(const FrameLayout& layout,
                                                        const Eigen::Vector3d& up,
                                                        double height, double weight);

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_LINEAR_TASK_RESIDUAL_H_
