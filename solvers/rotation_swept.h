// How far a plan turns: the total angle its rigid frame sweeps, frame to frame, so that a
// body rolling one full turn and back to its start orientation reports 2π, not 0.
#ifndef DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_
#define DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_

#include <vector>

#include <Eigen/Core>

#include "solvers/plan_problem.h"

namespace deformplan {

// Σ_i θ_i over consecutive rotation vectors w_i, θ_i the angle of R(w_{i+1}) R(w_i)ᵀ ∈ [0, π]
// (rad). Each step's angle is read from the relative rotation, so it does not depend on which
// of the equivalent rotation vectors (w vs. w ± 2π ŵ) a frame carries.
double RotationSwept(const std::vector<Eigen::Vector3d>& rotation_vectors);

// RotationSwept of the rigid frames w_0..w_T of `frames`.
double RotationSwept(const PlanProblem& plan, const Trajectory& frames);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_ROTATION_SWEPT_H_
