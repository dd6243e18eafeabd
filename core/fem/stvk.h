// St. Venant–Kirchhoff hyperelasticity on the full tet mesh of a FemModel: the nonlinear
// reference the reduced model is checked against, and the source of modal derivatives.
//
// Energy W(u) = Σ_e V_e ψ(F_e), F_e = I + G_e u_e, ψ(F) = μ E:E + λ/2 tr(E)², E = ½(FᵀF − I).
// All fields are 3V displacements from the rest shape (xyz interleaved per vertex).
#ifndef DEFORMPLAN_CORE_FEM_STVK_H_
#define DEFORMPLAN_CORE_FEM_STVK_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/fem/fem.h"

namespace deformplan {

// First Piola–Kirchhoff stress P(F) = F S, S = 2μ E + λ tr(E) I.
Eigen::Matrix3d StvkStress(const Material& material, const Eigen::Matrix3d& f);

// Its differential dP = dF S + F dS at F in direction dF.
Eigen::Matrix3d StvkStressDifferential(const Material& material, const Eigen::Matrix3d& f,
                                       const Eigen::Matrix3d& df);

// The second differential of P at rest (F = I) in directions a and b, symmetric in (a, b):
// b σ(a) + a σ(b) + σ(aᵀb), with σ(X) = 2μ sym X + λ tr(X) I the linear stress.
Eigen::Matrix3d StvkRestStressSecondDifferential(const Material& material, const Eigen::Matrix3d& a,
                                                 const Eigen::Matrix3d& b);

// W(u), J.
double StvkEnergy(const FemModel& model, const Eigen::VectorXd& displacement);

// Internal force f(u) = ∂W/∂u (the elastic force on the vertices is −f), 3V.
Eigen::VectorXd StvkInternalForce(const FemModel& model, const Eigen::VectorXd& displacement);

// Tangent stiffness K(u) = ∂f/∂u, 3V × 3V; K(0) equals the linear model.stiffness.
Eigen::SparseMatrix<double> StvkTangentStiffness(const FemModel& model,
                                                 const Eigen::VectorXd& displacement);

// (H : a) b = d/dε K(ε a) b at ε = 0, the third derivative of W at rest contracted with a and
// b (3V each); symmetric in (a, b). This is the right-hand side of the modal derivatives.
Eigen::VectorXd StvkRestHessianContraction(const FemModel& model, const Eigen::VectorXd& a,
                                           const Eigen::VectorXd& b);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FEM_STVK_H_
