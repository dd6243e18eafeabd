// The hybrid optimizer's state between two outer iterations (Algorithm 7; docs/method.md §5):
// everything the loop carries from iteration k to k + 1, so that a run continued from it
// (HybridOptions::resume) computes the same iterations, bit for bit, as one that never
// stopped. deformplan_optimize writes it every --checkpoint_every iterations and on SIGINT or
// SIGTERM (solvers/hybrid_checkpoint_file.h).
#ifndef DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_H_
#define DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_H_

#include <optional>
#include <vector>

#include "solvers/controller_step.h"
#include "solvers/plan_result.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {

struct HybridCheckpoint {
  int next_iteration = 0;  // k of the next outer iteration; log has this many rows.
  Trajectory frames;       // n × (T + 1), as the last P-step left it (w not yet unwrapped).
  // Controller targets, contact forces and C_ENV per frame (C_SHUFFLE equals C_ENV). The
  // self-contact pairs are not kept: every P-step refits them to the trajectory first.
  PlanState state;
  ControllerStepState controller;  // W (or the τ candidates), q_i and the step flags.
  // The f_E-step's per-frame QCQP warm starts (ContactForceBatch).
  std::vector<std::optional<QcqpWarmStart>> warm_starts;
  std::vector<OuterIterationLog> log;  // The rows so far, wall times included.
  double wall_seconds = 0;             // Spent up to the checkpoint.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_H_
