#include "residuals/obstacle_collision_residual.h"

#include <cmath>

#include <glog/logging.h>

#include "residuals/vertex_signed_distance.h"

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
  double distance = 0;
  Eigen::RowVectorXd gradient;
  // Only points within the margin matter; the BVH culls everything farther.
  const bool near = VertexSignedDistance(model_, environment_, parameters[0], vertex_, &distance,
                                         want_jacobian ? &gradient : nullptr, margin_);
  const double gap = near ? margin_ - distance : 0.0;
  residuals[0] = gap > 0 ? sqrt_weight_ * gap : 0.0;
  if (want_jacobian) {
    Eigen::Map<Eigen::RowVectorXd> jacobian(jacobians[0], n);
    if (gap > 0)
      jacobian = -sqrt_weight_ * gradient;
    else
      jacobian.setZero();
  }
  return true;
}

}  // namespace deformplan
