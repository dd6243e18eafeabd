#include "solvers/cone_force_parameterization.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <cmath>

namespace deformplan {

ContactFrame MakeContactFrame(const Eigen::Vector3d& normal, double friction) {
  CHECK_NEAR(normal.norm(), 1.0, 1e-9);
  CHECK_GT(friction, 0.0);
  ContactFrame frame;
  frame.normal = normal;
  // Cross with the world axis least aligned with n: well conditioned for every n.
  int axis = 0;
  normal.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d t1 = normal.cross(Eigen::Vector3d::Unit(axis)).normalized();
  frame.tangents.col(0) = t1;
  frame.tangents.col(1) = normal.cross(t1);
  frame.friction = friction;
  return frame;
}

Eigen::Vector3d ConeForce(const ContactFrame& frame, const Eigen::Vector3d& theta) {
  const double a2 = theta[0] * theta[0];
  const Eigen::Vector2d b = theta.tail<2>();
  const double rho = std::sqrt(1.0 + b.squaredNorm());
  return a2 * (frame.normal + frame.friction * frame.tangents * (b / rho));
}

Eigen::Vector3d ConeForceGradient(const ContactFrame& frame, const Eigen::Vector3d& theta,
                                  const Eigen::Vector3d& force_gradient) {
  const double a = theta[0];
  const Eigen::Vector2d b = theta.tail<2>();
  const double rho2 = 1.0 + b.squaredNorm();
  const double rho = std::sqrt(rho2);
  // ∂(b/ρ)/∂b = (I − b bᵀ/ρ²)/ρ, symmetric.
  const Eigen::Matrix2d dphi = (Eigen::Matrix2d::Identity() - b * b.transpose() / rho2) / rho;
  const Eigen::Vector2d tangential = frame.tangents.transpose() * force_gradient;
  Eigen::Vector3d gradient;
  gradient[0] =
      2.0 * a * (frame.normal + frame.friction * frame.tangents * (b / rho)).dot(force_gradient);
  gradient.tail<2>() = a * a * frame.friction * dphi * tangential;
  return gradient;
}

Eigen::Vector3d NormalForceParameters(double normal_force) {
  CHECK_GE(normal_force, 0.0);
  return Eigen::Vector3d(std::sqrt(normal_force), 0.0, 0.0);
}

}  // namespace deformplan
