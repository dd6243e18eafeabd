// How close a plan comes to the obstacles (the environment's meshes, not the ground): the
// figure that says a navigating body went around an obstacle and not through it.
#ifndef DEFORMPLAN_SOLVERS_OBSTACLE_CLEARANCE_H_
#define DEFORMPLAN_SOLVERS_OBSTACLE_CLEARANCE_H_

#include <optional>

#include "solvers/plan_problem.h"

namespace deformplan {

// The smallest signed distance, over frames 0..T and the contact candidates v_j(p_i) (the
// body's surface vertices),
// to the union of plan.environment's obstacle meshes, m (negative: a vertex inside one).
// nullopt without an environment or without obstacles. Vertices only: an obstacle's corner
// poking between body vertices is not seen (the obstacle collision term has the same view).
std::optional<double> MinObstacleClearance(const PlanProblem& plan, const Trajectory& frames);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_OBSTACLE_CLEARANCE_H_
