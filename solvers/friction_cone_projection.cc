#include "solvers/friction_cone_projection.h"

#include <cmath>

namespace deformplan {

FrictionConeProjection ProjectOntoFrictionCone(const Eigen::Vector3d& w,
                                               const Eigen::Vector3d& normal, double friction) {
  const double w_n = normal.dot(w);
  const Eigen::Vector3d w_t = w - normal * w_n;
  const double t = w_t.norm();
  FrictionConeProjection result;
  if (t <= friction * w_n) {  // Inside K.
    result.point = w;
    result.jacobian.setIdentity();
    return result;
  }
  if (friction * t <= -w_n) {  // Inside the polar cone.
    result.point.setZero();
    result.jacobian.setZero();
    return result;
  }
  // Onto the ray e = n + μ ŵ_t (t > 0 here): Π = α e with α = (w_n + μ t) / (1 + μ²), and
  // ∂Π/∂w = e eᵀ / (1 + μ²) + α μ ∂ŵ_t/∂w, ∂ŵ_t/∂w = (I − n nᵀ − ŵ_t ŵ_tᵀ) / t.
  const Eigen::Vector3d direction = w_t / t;
  const Eigen::Vector3d e = normal + friction * direction;
  const double norm2 = 1 + friction * friction;
  const double alpha = (w_n + friction * t) / norm2;
  result.point = alpha * e;
  result.jacobian = e * e.transpose() / norm2 +
                    (alpha * friction / t) * (Eigen::Matrix3d::Identity() -
                                              normal * normal.transpose() -
                                              direction * direction.transpose());
  return result;
}

}  // namespace deformplan
