// The orientation task term for one frame: the body's rotation close to a target rotation.
#ifndef DEFORMPLAN_RESIDUALS_ORIENTATION_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_ORIENTATION_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(weight) vec(R(w_i) − R(target)) ∈ R^9 (column-major vec), so |r|² is the scene's
// OrientationTerm weight · |R(w_i) − R(target)|²_F. Comparing matrices rather than rotation
// vectors makes the term independent of how many turns w_i has accumulated (w and w + 2πŵ give
// the same cost), which a rolling body needs. One parameter block: p_i (n); only its w-block
// enters, through ∂R/∂w_k from EvaluateRotation.
class OrientationResidual final : public ceres::CostFunction {
 public:
  OrientationResidual(const FrameLayout& layout, const Eigen::Vector3d& target, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FrameLayout layout_;
  Eigen::Matrix3d target_rotation_;  // R(target).
  double sqrt_weight_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_ORIENTATION_RESIDUAL_H_
