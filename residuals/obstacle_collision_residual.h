// Obstacle collision for one surface vertex at one frame: keep a margin from static solids.
#ifndef DEFORMPLAN_RESIDUALS_OBSTACLE_COLLISION_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_OBSTACLE_COLLISION_RESIDUAL_H_

#include <ceres/cost_function.h>

#include "core/world/environment.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_COLL) max(0, δ − d(v_j(p_i))), d the environment's signed distance and δ the
// margin: the squared hinge (docs/method.md §2) is C¹, so LM sees a smooth cost. One parameter
// block: p_i (n).
class ObstacleCollisionResidual final : public ceres::CostFunction {
 public:
  ObstacleCollisionResidual(const ReducedModel& model, const Environment& environment, int vertex,
                            double margin, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const ReducedModel& model_;
  const Environment& environment_;
  int vertex_;
  double margin_;
  double sqrt_weight_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_OBSTACLE_COLLISION_RESIDUAL_H_
