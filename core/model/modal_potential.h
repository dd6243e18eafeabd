// The potential shared by the reduced models whose elastic energy is quadratic in u:
// P(p) = ½ uᵀ K u − M gᵀ c (gravity acts on the centre of mass c).
#ifndef DEFORMPLAN_CORE_MODEL_MODAL_POTENTIAL_H_
#define DEFORMPLAN_CORE_MODEL_MODAL_POTENTIAL_H_

#include <Eigen/Core>

namespace deformplan {

// stiffness: r × r symmetric K; p = (u, c, w) of size r + 6. Fills the gradient (r + 6) and the
// Hessian ((r + 6)²) when non-null.
double QuadraticModalPotential(const Eigen::MatrixXd& stiffness, double total_mass,
                               const Eigen::Vector3d& gravity, const Eigen::VectorXd& p,
                               Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_MODAL_POTENTIAL_H_
