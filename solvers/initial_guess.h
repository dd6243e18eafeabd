// Starting trajectories for the optimizers (n × (T + 1), column 0 = plan.initial); the
// swimming start is in solvers/wave_guess.h.
//
// The objective is not convex: from a static start the hybrid optimizer can settle in a local
// minimum that meets a jump's height task by stretching the body upward with its base on the
// ground. Starting from the shape of a real jump — the rest body on a free-flight arc — lets it
// find the push-off, flight and landing instead (README, "Letter-T jump").
#ifndef DEFORMPLAN_SOLVERS_INITIAL_GUESS_H_
#define DEFORMPLAN_SOLVERS_INITIAL_GUESS_H_

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// p_0 in every frame.
Trajectory StaticGuess(const PlanProblem& plan);

// The rest body (u = 0, w = w_0) whose centre of mass is
//   c_i = c_0 + up · max(0, Δ − ½ |g| (t_i − t_apex)²),  Δ = height − up · c_0,
// with up = −g/|g| and (height, t_apex) from plan.task.height: at rest before take-off and after
// landing, in free flight between. Frame 0 is p_0 even if the arc would start earlier. Fails,
// with the reason, without a height task or gravity, or when Δ ≤ 0.
StatusOr<Trajectory> BallisticGuess(const PlanProblem& plan);

// The scene's choice (initial.guess, with initial.wave for WaveGuess, initial.random and
// initial.seed for RandomGuess). Fails, with the
// reason, when that guess does not apply to the plan.
StatusOr<Trajectory> SceneGuess(const InitialPose& initial, const PlanProblem& plan);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_INITIAL_GUESS_H_
