#include "residuals/contact_env_residual.h"

#include <cmath>

#include <glog/logging.h>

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
  VertexEvaluation eval;
  model_.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(parameters[0], n), {vertex_},
                          want_jacobian ? Derivatives::kFirst : Derivatives::kNone, &eval);
  const std::optional<EnvironmentPoint> nearest = environment_.Query(eval.positions.col(0));
  if (!nearest) return false;  // An empty environment has no distance to penalize.
  residuals[0] = scale_ * nearest->signed_distance;
  if (want_jacobian)
    Eigen::Map<Eigen::RowVectorXd>(jacobians[0], n) =
        scale_ * nearest->normal.transpose() * eval.jacobians[0];
  return true;
}

}  // namespace deformplan
