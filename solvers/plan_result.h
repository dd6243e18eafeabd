// What every spacetime optimizer returns (the hybrid optimizer, the L-BFGS baseline): the plan
// it found and its per-iteration log, so that tools write the same files for either. Each
// optimizer's result derives from PlanResult and adds its own status enum and figures.
#ifndef DEFORMPLAN_SOLVERS_PLAN_RESULT_H_
#define DEFORMPLAN_SOLVERS_PLAN_RESULT_H_

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/plan_objective.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// One outer iteration, as logged.
struct OuterIterationLog {
  int iteration = 0;
  double total_cost = 0;              // C after the P-step.
  std::map<PlanTerm, double> terms;   // Each term's share of it.
  double dmp_cost = 0;                // C_DMP = Σ |q_i − D(t_i)|² before the P-step.
  int contacts = 0;                   // (frame, vertex) pairs in C_ENV.
  int contacts_added = 0, contacts_removed = 0;
  int self_contacts = 0;              // (frame, vertex, triangle) pairs in C_COLL,SELF.
  int candidates = 1;                 // DMP period candidates alive.
  double tau = 0;                     // Best period τ, s (0: non-periodic).
  int qcqp_failures = 0;              // Frames whose QCQP did not reach kSolved.
  double seconds_controller = 0, seconds_forces = 0, seconds_trajectory = 0, seconds_total = 0;
  std::string event;                  // Why the cost may have risen (τ switch, contact change).
};

struct PlanResult {
  std::string message;                 // Why the run failed (empty otherwise).
  Trajectory frames;                   // n × (T + 1).
  PlanState state;                     // DMP targets, contact forces and sets at the end.
  Eigen::VectorXd dmp_parameters;      // W (Dmp layout of PlanProblem::dmp).
  double tau = 0;                      // Periodic DMPs: τ, s; 0 otherwise.
  std::vector<OuterIterationLog> log;  // One entry per outer iteration.
  double wall_seconds = 0;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_RESULT_H_
