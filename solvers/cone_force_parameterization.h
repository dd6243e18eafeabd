// A smooth, unconstrained parameterization of one contact force inside its friction cone, for
// optimizers without constraints (the L-BFGS baseline): every parameter vector maps to a force
// that satisfies nᵀf ≥ 0 and |f − (nᵀf) n| ≤ μ nᵀf (Eq. 4.6) by construction.
#ifndef DEFORMPLAN_SOLVERS_CONE_FORCE_PARAMETERIZATION_H_
#define DEFORMPLAN_SOLVERS_CONE_FORCE_PARAMETERIZATION_H_

#include <Eigen/Core>

namespace deformplan {

// The contact's frame: unit normal n and an orthonormal tangent basis [t_1 t_2] of the plane
// orthogonal to it, with friction coefficient μ.
struct ContactFrame {
  Eigen::Vector3d normal;
  Eigen::Matrix<double, 3, 2> tangents;
  double friction = 0;  // μ > 0.
};

// The frame of a unit normal n (CHECKs |n| ≈ 1, μ > 0); the tangents are any orthonormal pair.
ContactFrame MakeContactFrame(const Eigen::Vector3d& normal, double friction);

// Parameters θ = (a, b_1, b_2) ∈ R³ map to
//   f(θ) = a² (n + μ T b / sqrt(1 + |b|²)),  T = [t_1 t_2],
// so nᵀf = a² ≥ 0 and |f_t| = μ a² |b| / sqrt(1 + |b|²) < μ nᵀf: strictly inside the cone,
// the boundary (sliding) reached only as |b| → ∞.
// Known weaknesses: ∂f/∂a = 0 at a = 0, so a contact whose force reaches zero cannot be
// reloaded by a gradient method (start a > 0); the map is not injective (±a give the same f),
// and near the cone boundary |∂f/∂b| vanishes like 1/|b|², which makes sliding contacts slow
// to converge.
Eigen::Vector3d ConeForce(const ContactFrame& frame, const Eigen::Vector3d& theta);

// The gradient of a scalar through the map: (∂f/∂θ)ᵀ force_gradient ∈ R³.
Eigen::Vector3d ConeForceGradient(const ContactFrame& frame, const Eigen::Vector3d& theta,
                                  const Eigen::Vector3d& force_gradient);

// θ of a purely normal force of magnitude f_n ≥ 0: (sqrt(f_n), 0, 0).
Eigen::Vector3d NormalForceParameters(double normal_force);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONE_FORCE_PARAMETERIZATION_H_
