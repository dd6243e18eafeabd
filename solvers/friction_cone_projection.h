// The Euclidean projection onto one Coulomb friction cone (chapter Eq. 4.6, docs/method.md
// §2) and its derivative: the contact solve's dual Newton (solvers/contact_dual_newton.h)
// is built on them.
#ifndef DEFORMPLAN_SOLVERS_FRICTION_CONE_PROJECTION_H_
#define DEFORMPLAN_SOLVERS_FRICTION_CONE_PROJECTION_H_

#include <Eigen/Core>

namespace deformplan {

// K = {f : |f − (nᵀf) n| ≤ μ nᵀf} for the unit normal n and μ > 0.
struct FrictionConeProjection {
  Eigen::Vector3d point;     // Π_K(w).
  Eigen::Matrix3d jacobian;  // ∂Π_K/∂w: symmetric positive semidefinite; 0 or I off the
                             // cone's boundary, where Π_K is not differentiable on a set of
                             // measure zero (then one element of its generalized Jacobian).
};

// Π_K(w): w itself inside K, 0 inside its polar cone −K* = {w : μ |w_t| ≤ −w_n}, else the
// nearest point of the boundary ray through w's tangential direction.
FrictionConeProjection ProjectOntoFrictionCone(const Eigen::Vector3d& w,
                                               const Eigen::Vector3d& normal, double friction);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_FRICTION_CONE_PROJECTION_H_
