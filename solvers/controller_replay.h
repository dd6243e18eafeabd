// Open-loop replay of a planned controller: the DMP D(t; W) that the optimizer fitted drives a
// forward simulation of the same body, world, kinetic sum, drag and planar restriction from
// p_0, and the replayed centre of mass is compared with the plan's. This is what the
// controller is for (docs/method.md §4); the plan itself is only a trajectory with a
// controller fitted to it. deformplan_simulate and deformplan_optimize --replay both run it.
#ifndef DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_
#define DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "solvers/forward_simulator.h"
#include "solvers/plan_metrics.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// The simulator settings of `plan`: its time step, friction and contact distance ε1.
ForwardSimulationOptions SimulationOptionsFor(const PlanProblem& plan);
// Its contact candidates, drag, kinetic sum and planar restriction.
SimulationCoupling SimulationCouplingFor(const PlanProblem& plan);

// How the replay compares with the plan, over the frames both have (0..min(S, T)).
struct PlanComparison {
  std::vector<double> com_gaps;  // |c_i(replay) − c_i(plan)| per frame, m.
  double max_com_gap = 0;        // Their maximum, m.
  double final_com_gap = 0;      // At the last shared frame, m.
  double plan_travel = 0;        // |c_T − c_0| of the plan, m.
  // (c_T(replay) − c_0) · e / plan_travel, e the plan's direction of travel (0 when the plan
  // does not move, or the replay stopped before frame T).
  double travel_ratio = 0;
  // (c_S(replay) − c_0) · e over the whole replay, m: a periodic gait run longer than the plan
  // keeps going when this grows past plan_travel.
  double travel_along_plan = 0;
};

struct ControllerReplay {
  Trajectory frames;                  // n × (S + 1): p_0 … p_S.
  int requested_steps = 0;            // S asked for; S < it only after a kDiverged step.
  ForwardSimulationResult simulation;  // Per-step statuses, iterations and wall times.
  double travel = 0;                  // |c_S − c_0|, m.
  FlightMetrics flight;               // com_rise, clearance, longest_flight of the replay.
  std::optional<PlanComparison> plan;  // With a planned trajectory only.
};

// Simulates `num_steps` steps of h = plan.time_step from p_0 at rest with q(t_i) =
// D(t_i; dmp_parameters) (a periodic DMP may run past the plan's horizon; a non-periodic one
// past t_end keeps its decayed output), with the world of SimulationCouplingFor(plan).
// `planned` (n × (T + 1)) may be null; `options` null = SimulationOptionsFor(plan). Fails on
// wrong sizes or invalid options; the numerical outcome of each step is a status of
// `simulation`.
StatusOr<ControllerReplay> ReplayController(const PlanProblem& plan,
                                            const Eigen::VectorXd& dmp_parameters, int num_steps,
                                            const Trajectory* planned,
                                            const ForwardSimulationOptions* options = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTROLLER_REPLAY_H_
