// How far a plan turns: the total angle the body's rigid frame R(w) sweeps, frame to frame,
// so that a body rolling one full turn back to its start orientation reports 2π, not 0.
//
// R(w) is what one sees turn: the fast path's shape x̂ = X + U z has a basis mass-orthogonal to
// the rigid modes (method §1), so Σ_j m_j x̂_j X_jᵀ is symmetric and the best-fit (shape
// matching) rotation of x̂ to X is the identity; the vertices' best-fit rotation is R(w).
#ifndef DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_
#define DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_

#include <vector>

#include <Eigen/Core>

#include "solvers/plan_problem.h"

namespace deformplan {

// Σ_i θ_i over consecutive rotations R_i, θ_i the angle of R_{i+1} R_iᵀ ∈ [0, π] (rad). Read
// from the relative rotation, so it does not depend on which of the equivalent rotation
// vectors (w vs. w ± 2π ŵ) a frame carries.
double RotationSwept(const std::vector<Eigen::Matrix3d>& rotations);

// RotationSwept of R(w_0)..R(w_T) of `frames`.
double RotationSwept(const PlanProblem& plan, const Trajectory& frames);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_
