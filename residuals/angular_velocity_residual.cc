#include "residuals/angular_velocity_residual.h"

#include <glog/logging.h>

#include <array>
#include <cmath>

#include "core/math/rotation.h"

namespace deformplan {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The axial vector a of a skew matrix S = [a]×.
Eigen::Vector3d Axial(const Eigen::Matrix3d& s) {
  return 0.5 * Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

// J_l⁻¹(φ) = I − ½[φ]× + c(θ)[φ]×², c(θ) = 1/θ² − (1 + cos θ)/(2θ sin θ), θ = |φ| < π.
Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  // The closed form cancels catastrophically near 0; its Taylor series is accurate to
  // round-off below 0.01 rad (the next term, θ⁶/1209600, is < 1e-18).
  const double c = theta < 1e-2 ? 1.0 / 12.0 + theta * theta / 720.0 + std::pow(theta, 4) / 30240.0
                                : 1.0 / (theta * theta) -
                                      (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  const Eigen::Matrix3d s = Skew(phi);
  return Eigen::Matrix3d::Identity() - 0.5 * s + c * s * s;
}

}  // namespace

AngularVelocityResidual::AngularVelocityResidual(const FrameLayout& layout,
                                                 const Eigen::Vector3d& omega, double time_step,
                                                 double weight)
    : layout_(layout), omega_(omega), time_step_(time_step), sqrt_weight_(std::sqrt(weight)) {
  CHECK_GT(time_step, 0.0);
  CHECK_GE(weight, 0.0);
  set_num_residuals(3);
  mutable_parameter_block_sizes()->push_back(layout.dof());
  mutable_parameter_block_sizes()->push_back(layout.dof());
}

bool AngularVelocityResidual::Evaluate(double const* const* parameters, double* residuals,
                                       double** jacobians) const {
  const bool want_jacobians =
      jacobians != nullptr && (jacobians[0] != nullptr || jacobians[1] != nullptr);
  std::array<RotationJet, 2> jets;  // Frames i and i − 1.
  for (int b = 0; b < 2; ++b)
    EvaluateRotation(Eigen::Map<const Eigen::Vector3d>(parameters[b] + layout_.w()),
                     want_jacobians ? 1 : 0, &jets[b]);
  const Eigen::Matrix3d step = jets[0].rotation * jets[1].rotation.transpose();  // Q_i.
  const Eigen::Vector3d phi = RotationVectorFromMatrix(step);
  if (phi.norm() > M_PI - kMaxStepAngleGap) return false;
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = sqrt_weight_ * (phi / time_step_ - omega_);
  if (!want_jacobians) return true;

  const Eigen::Matrix3d scaled_inverse = (sqrt_weight_ / time_step_) * InverseLeftJacobian(phi);
  // Frame i perturbs Q_i on the left by ε; frame i − 1 by −Q_i ε.
  const std::array<Eigen::Matrix3d, 2> map = {scaled_inverse, -scaled_inverse * step};
  for (int b = 0; b < 2; ++b) {
    if (jacobians[b] == nullptr) continue;
    Eigen::Map<RowMajorMatrix> jacobian(jacobians[b], 3, layout_.dof());
    jacobian.setZero();
    const Eigen::Matrix3d& rotation = jets[b].rotation;
    for (int k = 0; k < 3; ++k)
      jacobian.col(layout_.w() + k) = map[b] * Axial(jets[b].first[k] * rotation.transpose());
  }
  return true;
}

}  // namespace deformplan
