#include "residuals/contact_shuffle_residual.h"

#include <cmath>

#include <glog/logging.h>

namespace deformplan {

ContactShuffleResidual::ContactShuffleResidual(const ReducedModel& model, int vertex,
                                               const Eigen::Vector3d& normal,
                                               double force_magnitude, double time_step,
                                               double weight)
    : model_(model), vertex_(vertex) {
  CHECK_GT(time_step, 0.0);
  CHECK_GE(weight, 0.0);
  CHECK_LT(std::abs(normal.norm() - 1.0), 1e-9) << "normal must be unit length";
  projector_ = (std::sqrt(weight) * force_magnitude / time_step) *
               (Eigen::Matrix3d::Identity() - normal * normal.transpose());
  set_num_residuals(3);
  mutable_parameter_block_sizes()->push_back(model.dof());
  mutable_parameter_block_sizes()->push_back(model.dof());
}

bool ContactShuffleResidual::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  const int n = model_.dof();
  const Derivatives order = jacobians != nullptr ? Derivatives::kFirst : Derivatives::kNone;
  VertexEvaluation next, now;
  model_.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(parameters[0], n), {vertex_}, order,
                          &next);
  model_.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(parameters[1], n), {vertex_}, order,
                          &now);
  Eigen::Map<Eigen::Vector3d> slip(residuals);
  slip = projector_ * (next.positions.col(0) - now.positions.col(0));
  if (jacobians == nullptr) return true;
  using RowMajor = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  if (jacobians[0] != nullptr)
    Eigen::Map<RowMajor>(jacobians[0], 3, n) = projector_ * next.jacobians[0];
  if (jacobians[1] != nullptr)
    Eigen::Map<RowMajor>(jacobians[1], 3, n) = -projector_ * now.jacobians[0];
  return true;
}

}  // namespace deformplan
