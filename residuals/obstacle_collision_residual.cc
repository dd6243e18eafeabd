#include "residuals/obstacle_collision_residual.h"

#include <cmath>

#include <glog/logging.h>

namespace deformplan {

ObstacleCollisionResidual::ObstacleCollisionResidual(const ReducedModel& model,
                                                     const Environment& environment, int vertex,
                                                     double margin, double weight)
    : model_(model),
      environment_(environment),
      vertex_(vertex),
      margin_(margin),
      sqrt_weight_(std::sqrt(weight)) {
  CHECK_GE(margin, 0.0);
  CHECK_GE(weight, 0.0);
  set_num_residuals(1);
  mutable_parameter_block_sizes()->push_back(model.dof());
}

bool ObstacleCollisionResidual::Evaluate(double const* const* parameters, double* residuals,
                                         double** jacobians) const {
  const int n = model_.dof();
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  VertexEvaluation eval;
  model_.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(parameters[0], n), {vertex_},
                          want_jacobian ? Derivatives::kFirst : Derivatives::kNone, &eval);
  // Only points within the margin matter; the BVH culls everything farther.
  const std::optional<EnvironmentPoint> nearest =
      environment_.Query(eval.positions.col(0), margin_);
  const double gap = nearest ? margin_ - nearest->signed_distance : 0.0;
  residuals[0] = gap > 0 ? sqrt_weight_ * gap : 0.0;
  if (want_jacobian) {
    Eigen::Map<Eigen::RowVectorXd> jacobian(jacobians[0], n);
    if (gap > 0)
      jacobian = -sqrt_weight_ * nearest->normal.transpose() * eval.jacobians[0];
    else
      jacobian.setZero();
  }
  return true;
}

}  // namespace deformplan
