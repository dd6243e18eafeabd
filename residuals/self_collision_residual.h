// C_COLL,SELF for one (vertex, triangle) pair of the body's own surface at one frame.
#ifndef DEFORMPLAN_RESIDUALS_SELF_COLLISION_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_SELF_COLLISION_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/world/deforming_surface.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_SELF) max(0, δ − d),  d = |v_j(p_i) − Σ_k β_k v_{t_k}(p_i)|,
// v_j a surface vertex, t_0..t_2 the corners of a non-neighbouring surface triangle of the same
// body, β its barycentric weights held fixed from the closest-point query (so the residual is
// smooth in p between contact-set updates), δ the margin. The squared hinge is C¹, as for
// obstacles. One parameter block: p_i (n).
// d is unsigned: a vertex that has passed through the triangle sees the penalty fall again,
// so the margin δ must be large enough for the optimizer never to step across it. At d = 0,
// where d is not differentiable, the Jacobian takes the triangle's normal as the direction of
// the separation (a subgradient).
class SelfCollisionResidual final : public ceres::CostFunction {
 public:
  // `vertex` and `corners` are model vertex indices; `barycentric` sums to 1.
  SelfCollisionResidual(const ReducedModel& model, int vertex, const Eigen::Vector3i& corners,
                        const Eigen::Vector3d& barycentric, double margin, double weight);

  // The pair of a DeformingSurface::FindSelfContactCandidates result. The surface must number
  // its vertices as the model does (a surface over the model's own mesh vertices);
  // `triangles` is DeformingSurface::triangles() (3 × F).
  static std::unique_ptr<SelfCollisionResidual> FromCandidate(const ReducedModel& model,
                                                              const SelfContactCandidate& pair,
                                                              const Eigen::Matrix3Xi& triangles,
                                                              double margin, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const ReducedModel& model_;
  std::vector<int> vertices_;     // {j, t_0, t_1, t_2}.
  Eigen::Vector4d coefficients_;  // (1, −β_0, −β_1, −β_2): x = Σ_k coefficients_k v_k.
  double margin_;
  double sqrt_weight_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_SELF_COLLISION_RESIDUAL_H_
