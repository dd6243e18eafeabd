#include "residuals/orientation_residual.h"

#include <glog/logging.h>

#include <cmath>

#include "core/math/rotation.h"

namespace deformplan {

OrientationResidual::OrientationResidual(const FrameLayout& layout, const Eigen::Vector3d& target,
                                         double weight)
    : layout_(layout),
      target_rotation_(RotationFromVector(target)),
      sqrt_weight_(std::sqrt(weight)) {
  CHECK_GE(weight, 0.0);
  set_num_residuals(9);
  mutable_parameter_block_sizes()->push_back(layout.dof());
}

bool OrientationResidual::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  const Eigen::Map<const Eigen::Vector3d> w(parameters[0] + layout_.w());
  RotationJet jet;
  EvaluateRotation(w, want_jacobian ? 1 : 0, &jet);
  Eigen::Map<Eigen::Matrix3d> r(residuals);
  r = sqrt_weight_ * (jet.rotation - target_rotation_);
  if (!want_jacobian) return true;
  // Row-major 9 × n: column w_k holds vec(∂R/∂w_k); u and c do not enter.
  Eigen::Map<Eigen::Matrix<double, 9, Eigen::Dynamic, Eigen::RowMajor>> jacobian(jacobians[0], 9,
                                                                                 layout_.dof());
  jacobian.setZero();
  for (int k = 0; k < 3; ++k)
    jacobian.col(layout_.w() + k) = sqrt_weight_ * jet.first[k].reshaped();
  return true;
}

}  // namespace deformplan
