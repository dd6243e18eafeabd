#include "core/model/rigid_motion.h"

#include <glog/logging.h>

#include "core/math/rotation.h"

namespace deformplan {

void ApplyRigidMotion(const BodyShape& shape, const Eigen::VectorXd& p, Derivatives derivatives,
                      VertexEvaluation* out) {
  const int k = static_cast<int>(shape.positions.cols());
  const int r = static_cast<int>(p.size()) - 6;
  CHECK_GE(r, 0);
  const FrameLayout layout{r};
  const int n = layout.dof();
  const Eigen::Vector3d c = p.segment<3>(layout.c());
  const Eigen::Vector3d w = p.segment<3>(layout.w());
  const int order =
      derivatives == Derivatives::kNone ? 0 : (derivatives == Derivatives::kFirst ? 1 : 2);
  RotationJet jet;
  EvaluateRotation(w, order, &jet);

  out->positions = (jet.rotation * shape.positions).colwise() + c;
  // resize, not clear: a reused `out` (a frame cache's groups) keeps its per-vertex storage.
  out->jacobians.resize(order >= 1 ? k : 0);
  out->hessians.resize(order == 2 ? k : 0);
  if (order == 0) return;
  CHECK_EQ(static_cast<int>(shape.jacobians.size()), k) << "shape lacks Jacobians";
  const bool linear_shape = shape.hessians.empty();
  CHECK(order < 2 || linear_shape || static_cast<int>(shape.hessians.size()) == k)
      << "shape lacks Hessians";

  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d x = shape.positions.col(j);
    const Eigen::Matrix3Xd& dx = shape.jacobians[j];  // 3 × r
    Eigen::Matrix3Xd& jac = out->jacobians[j];
    jac.resize(3, n);
    jac.leftCols(r) = jet.rotation * dx;
    jac.middleCols<3>(layout.c()).setIdentity();
    for (int l = 0; l < 3; ++l) jac.col(layout.w() + l) = jet.first[l] * x;
    if (order < 2) continue;

    Eigen::MatrixXd& hess = out->hessians[j];
    hess.setZero(3 * n, n);
    // ∂²v/∂u∂w_l = ∂R/∂w_l ∂x̂/∂u, ∂²v/∂w_l∂w_m = ∂²R/∂w_l∂w_m x̂.
    for (int l = 0; l < 3; ++l) {
      const Eigen::Matrix3Xd dr_dx = jet.first[l] * dx;
      for (int a = 0; a < 3; ++a) {
        hess.block(a * n, layout.w() + l, r, 1) = dr_dx.row(a).transpose();
        hess.block(a * n + layout.w() + l, 0, 1, r) = dr_dx.row(a);
      }
      for (int m = 0; m < 3; ++m) {
        const Eigen::Vector3d d2 = jet.second[l][m] * x;
        for (int a = 0; a < 3; ++a) hess(a * n + layout.w() + l, layout.w() + m) = d2[a];
      }
    }
    if (linear_shape) continue;
    // ∂²v_a/∂u² = Σ_b R_ab ∂²x̂_b/∂u².
    const Eigen::MatrixXd& h = shape.hessians[j];
    for (int a = 0; a < 3; ++a) {
      Eigen::Block<Eigen::MatrixXd> uu = hess.block(a * n, 0, r, r);
      for (int b = 0; b < 3; ++b) uu += jet.rotation(a, b) * h.middleRows(b * r, r);
    }
  }
}

}  // namespace deformplan
