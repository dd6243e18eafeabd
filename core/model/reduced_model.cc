#include "core/model/reduced_model.h"

#include <glog/logging.h>

#include "core/math/rotation.h"

namespace deformplan {

void ReducedModel::ContractVertexHessians(const Eigen::VectorXd& p,
                                          const std::vector<int>& vertices,
                                          const Eigen::Matrix3Xd& weights, Eigen::MatrixXd* out,
                                          const VertexEvaluation* evaluated) const {
  CHECK_EQ(p.size(), dof());
  CHECK_EQ(weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  const FrameLayout layout = this->layout();
  const int r = layout.r;
  RotationJet rotation;
  EvaluateRotation(p.segment<3>(layout.w()), 2, &rotation);
  const Eigen::Matrix3d rt = rotation.rotation.transpose();
  VertexEvaluation own;
  if (evaluated == nullptr) EvaluateVertices(p, vertices, Derivatives::kFirst, &own);
  const VertexEvaluation& eval = evaluated != nullptr ? *evaluated : own;
  CHECK_EQ(eval.jacobians.size(), vertices.size()) << "ContractVertexHessians: `evaluated` "
                                                      "lacks first derivatives";
  out->setZero(dof(), dof());
  out->topLeftCorner(r, r) = ContractShapeHessians(p, vertices, rt * weights);
  // uw: Σ_k W_kᵀ ∂R/∂w_l ∂x̂_k/∂u with ∂x̂_k/∂u = Rᵀ ∂v_k/∂u; ww through M = Σ_k W_k x̂_kᵀ,
  // x̂_k = Rᵀ (v_k − c).
  const Eigen::Vector3d c = p.segment<3>(layout.c());
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < vertices.size(); ++k) {
    moment.noalias() += weights.col(k) * (rt * (eval.positions.col(k) - c)).transpose();
    const auto du = eval.jacobians[k].leftCols(r);
    for (int l = 0; l < 3; ++l)
      out->block(0, layout.w() + l, r, 1).noalias() +=
          du.transpose() * (rotation.rotation * (rotation.first[l].transpose() * weights.col(k)));
  }
  out->block(layout.w(), 0, 3, r) = out->block(0, layout.w(), r, 3).transpose();
  for (int l = 0; l < 3; ++l)
    for (int m = 0; m < 3; ++m)
      (*out)(layout.w() + l, layout.w() + m) = rotation.second[l][m].cwiseProduct(moment).sum();
}

Eigen::MatrixXd ReducedModel::ContractShapeHessians(const Eigen::VectorXd& p,
                                                    const std::vector<int>& vertices,
                                                    const Eigen::Matrix3Xd& body_weights) const {
  CHECK_EQ(body_weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  const int n = dof(), r = num_modes();
  Eigen::VectorXd body = Eigen::VectorXd::Zero(n);
  body.head(r) = p.head(r);
  VertexEvaluation eval;
  EvaluateVertices(body, vertices, Derivatives::kFirstAndSecond, &eval);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(r, r);
  for (size_t k = 0; k < vertices.size(); ++k)
    for (int a = 0; a < 3; ++a)
      out += body_weights(a, k) * eval.hessians[k].block(a * n, 0, r, r);
  return out;
}

}  // namespace deformplan
