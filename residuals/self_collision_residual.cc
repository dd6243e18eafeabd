#include "residuals/self_collision_residual.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace deformplan {

SelfCollisionResidual::SelfCollisionResidual(const ReducedModel& model, int vertex,
                                             const Eigen::Vector3i& corners,
                                             const Eigen::Vector3d& barycentric, double margin,
                                             double weight)
    : model_(model),
      vertices_{vertex, corners[0], corners[1], corners[2]},
      margin_(margin),
      sqrt_weight_(std::sqrt(weight)) {
  for (int v : vertices_) CHECK(v >= 0 && v < model.num_vertices()) << "vertex " << v;
  CHECK(vertex != corners[0] && vertex != corners[1] && vertex != corners[2])
      << "vertex " << vertex << " is a corner of its own triangle";
  CHECK_LT(std::abs(barycentric.sum() - 1.0), 1e-9);
  CHECK_GE(margin, 0.0);
  CHECK_GE(weight, 0.0);
  coefficients_ << 1.0, -barycentric;
  set_num_residuals(1);
  mutable_parameter_block_sizes()->push_back(model.dof());
}

std::unique_ptr<SelfCollisionResidual> SelfCollisionResidual::FromCandidate(
    const ReducedModel& model, const SelfContactCandidate& pair, const Eigen::Matrix3Xi& triangles,
    double margin, double weight) {
  CHECK(pair.closest.triangle >= 0 && pair.closest.triangle < triangles.cols());
  return std::make_unique<SelfCollisionResidual>(model, pair.vertex,
                                                 triangles.col(pair.closest.triangle),
                                                 pair.closest.barycentric, margin, weight);
}

bool SelfCollisionResidual::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const int n = model_.dof();
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  VertexEvaluation eval;
  model_.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(parameters[0], n), vertices_,
                          want_jacobian ? Derivatives::kFirst : Derivatives::kNone, &eval);
  const Eigen::Vector3d separation = eval.positions * coefficients_;  // v_j − Σ β_k v_{t_k}.
  const double distance = separation.norm();
  const double gap = margin_ - distance;
  residuals[0] = gap > 0 ? sqrt_weight_ * gap : 0.0;
  if (!want_jacobian) return true;
  Eigen::Map<Eigen::RowVectorXd> jacobian(jacobians[0], n);
  jacobian.setZero();
  if (gap <= 0) return true;
  Eigen::Vector3d direction;
  if (distance > 0) {
    direction = separation / distance;
  } else {
    const Eigen::Vector3d edge_1 = eval.positions.col(2) - eval.positions.col(1);
    const Eigen::Vector3d edge_2 = eval.positions.col(3) - eval.positions.col(1);
    const Eigen::Vector3d normal = edge_1.cross(edge_2);
    direction = normal.normalized();
  }
  for (int k = 0; k < 4; ++k)
    jacobian.noalias() -=
        (sqrt_weight_ * coefficients_[k]) * direction.transpose() * eval.jacobians[k];
  return true;
}

}  // namespace deformplan
