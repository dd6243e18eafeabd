#include "residuals/contact_env_residual.h"

#include <cmath>

#include <glog/logging.h>

#include "residuals/vertex_signed_distance.h"

namespace deformplan {

ContactEnvResidual::ContactEnvResidual(const ReducedModel& model, const Environment& environment,
                                       int vertex, double force_magnitude, double weight)
    : model_(model),
      environment_(environment),
      vertex_(vertex),
      scale_(std::sqrt(weight) * force_magnitude) {
  CHECK_GE(weight, 0.0);
  CHECK_GE(force_magnitude, 0.0);
  set_num_residuals(1);
  mutable_parameter_block_sizes()->push_back(model.dof());
}

bool ContactEnvResidual::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  const int n = model_.dof();
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  double distance = 0;
  Eigen::RowVectorXd gradient;
  // An empty environment has no distance to penalize.
  if (!VertexSignedDistance(model_, environment_, parameters[0], vertex_, &distance,
                            want_jacobian ? &gradient : nullptr))
    return false;
  residuals[0] = scale_ * distance;
  if (want_jacobian) Eigen::Map<Eigen::RowVectorXd>(jacobians[0], n) = scale_ * gradient;
  return true;
}

}  // namespace deformplan
