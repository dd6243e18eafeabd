// The rigid part of every reduced model: v_j(p) = R(w) x̂_j(u) + c, with the derivatives in
// p = (u, c, w) assembled from those of the body-frame shape x̂(u).
#ifndef DEFORMPLAN_CORE_MODEL_RIGID_MOTION_H_
#define DEFORMPLAN_CORE_MODEL_RIGID_MOTION_H_

#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// The body-frame shape x̂_j(u) of K vertices (centre of mass at the origin) and its
// derivatives in u.
struct BodyShape {
  Eigen::Matrix3Xd positions;               // 3 × K.
  std::vector<Eigen::Matrix3Xd> jacobians;  // K of 3 × r: ∂x̂_j/∂u (for kFirst and up).
  // K of 3r × r: rows [a r, (a+1) r) hold ∂²(x̂_j)_a/∂u². Left empty when the shape is linear
  // in u (all second derivatives zero).
  std::vector<Eigen::MatrixXd> hessians;
};

// Fills `out` with v_j = R(w) x̂_j + c for the shape's K vertices, and the derivatives asked
// for (which `shape` must carry, except second derivatives of a linear shape).
void ApplyRigidMotion(const BodyShape& shape, const Eigen::VectorXd& p, Derivatives derivatives,
                      VertexEvaluation* out);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RIGID_MOTION_H_
