// The hybrid optimizer (Algorithm 7; docs/method.md §5): alternate the closed-form Q-step,
// the DMP W-step (L-BFGS with the τ multi-start), the per-frame f_E-step (interior-point
// QCQPs) and the P-step (Levenberg–Marquardt on the trajectory), then update the contact sets.
#ifndef DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_
#define DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_

#include <functional>
#include <string>

#include "core/base/status.h"
#include "solvers/controller_step.h"
#include "solvers/hybrid_checkpoint.h"
#include "solvers/levenberg_marquardt.h"
#include "solvers/plan_objective.h"
#include "solvers/plan_result.h"
#include "solvers/qcqp_settings.h"
#include "solvers/touch_continuation.h"

namespace deformplan {

// outer_iterations and lm's iterations, tolerances and threads mirror scene keys (solver.*):
// HybridOptionsFromScene sets them; outer_iterations has no default, so IsValid fails if unset.
struct HybridOptions {
  int outer_iterations = 0;  // ≥ 1: stop with kMaxIterations after this many.
  // Stop with kConverged when the total cost decreased, by less than this fraction, over the
  // last `patience` outer iterations (a rise does not count; solvers/hybrid_convergence.h); ≥ 0.
  double relative_tolerance = 1e-4;
  int patience = 5;  // ≥ 1.
  // Continuation on λ_EOM [deformplan]: outer iteration k < continuation_iterations runs with
  // λ_EOM · continuation_factor^(1 − k / continuation_iterations), a geometric ramp from
  // λ_EOM · factor up to λ_EOM; later ones with λ_EOM. From rest, quadratic drag gives the
  // u-rows no gradient toward thrust: with the physics relaxed the task first pulls the body
  // along, and once it moves through the water the drag's derivatives in u are non-zero, so
  // as λ_EOM returns the P-step can replace the hand of god by strokes. Convergence is not
  // tested during the ramp (the cost's weights change). factor in (0, 1] (1: off);
  // iterations ≥ 0 (0: off).
  double continuation_factor = 1.0;
  int continuation_iterations = 0;
  // The f_E-step's touch distance narrows over the outer iterations and a closing f_E-step
  // follows the last one (solvers/touch_continuation.h; contact.final_touch_distance,
  // contact.touch_iterations).
  TouchContinuation touch;
  LevenbergMarquardtOptions lm;  // The P-step; max_iterations from solver.lm_iterations.
  QcqpSettings qcqp;
  ControllerStepOptions controller;
  // If set, asked after every outer iteration; true stops the run with kInterrupted and the
  // state so far (deformplan_optimize on SIGINT or SIGTERM, so that a deadline keeps the best
  // state reached).
  std::function<bool()> stop_requested;
  // If set, given the loop's state after every outer iteration k with (k + 1) a multiple of
  // checkpoint_every (≥ 0; 0: never) and after the iteration at which stop_requested said
  // yes. An error ends the run with kFailed. Checkpoints never change the iterations.
  std::function<Status(const HybridCheckpoint&)> checkpoint;
  int checkpoint_every = 0;
  // If set, the run continues from this state instead of starting from `initial` (which then
  // only has to have the right size); the caller checks that it came from the same plan and
  // options. Not owned; must outlive the run.
  const HybridCheckpoint* resume = nullptr;

  bool IsValid(std::string* why) const;
};

enum class HybridStatus {
  kInterrupted,    // HybridOptions::stop_requested said so after an outer iteration.
  kConverged,      // A decrease, below relative_tolerance, over `patience` iterations.
  kMaxIterations,  // outer_iterations done without converging.
  kFailed,         // A step failed (message in the result).
  // A phase produced a NaN or Inf (message names the phase and the term or variable): the
  // result is the state at the start of that iteration, the last one whose values were all
  // finite (frames, forces, controller and log).
  kNumericalError,
};
const char* ToString(HybridStatus status);

struct HybridResult : PlanResult {
  HybridStatus status = HybridStatus::kFailed;
};

// Runs the optimizer from `initial` (n × (T + 1); its column 0 must be plan.initial).
// `progress`, if set, is called after every outer iteration.
StatusOr<HybridResult> RunHybridOptimizer(
    const PlanProblem& plan, const HybridOptions& options, const Trajectory& initial,
    const std::function<void(const OuterIterationLog&)>& progress = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_
