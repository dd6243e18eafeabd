// Open-loop replay of a planned controller: the DMP D(t; W) that the optimizer fitted drives a
// forward simulation of the same body, world and (for swimmers) fluid drag from p_0, and the
// replayed centre of mass is compared with the plan's. This is what the controller is for
// (docs/method.md §4); the plan itself is only a trajectory with a controller fitted to it.
#ifndef DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_
#define DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_

#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

struct ControllerReplay {
  Trajectory frames;         // n × (S + 1): p_0 … p_S, S ≤ T the steps completed.
  bool all_converged = false;  // Every step met the simulator's tolerances.
  // |c_i(replay) − c_i(plan)| at the last completed frame and its maximum over frames, m.
  double final_com_gap = 0;
  double max_com_gap = 0;
  // |c_S − c_0| of the replay and |c_T − c_0| of the plan, m.
  double replay_travel = 0;
  double plan_travel = 0;
  std::string report;  // The simulator's one-line step report.
};

// Simulates plan.num_frames steps of h = plan.time_step from p_0 at rest with q(t_i) =
// D(t_i; dmp_parameters), Coulomb contact with plan.environment (none if null) at
// plan.friction on plan.contact_candidates, and plan.external_force (the drag). The simulator
// sums the kinetic energy over every vertex, so a plan made with a kinetic cubature is replayed
// with the full mass distribution. Fails on wrong sizes; a step that does not converge ends
// the replay early (all_converged false, frames shorter), which is an outcome, not an error.
StatusOr<ControllerReplay> ReplayController(const PlanProblem& plan,
                                            const Eigen::VectorXd& dmp_parameters,
                                            const Trajectory& planned);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_
