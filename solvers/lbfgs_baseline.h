// The L-BFGS baseline of paper §4.3.1 (Table 4.1): the objective the hybrid optimizer minimizes,
// C(P, f_E, W) with Q eliminated, minimized by off-the-shelf L-BFGS over all variables jointly
// (JointPlanFunction; friction cones through ConeForce). The contact sets follow the hybrid's
// rule (ContactSet), re-evaluated every lbfgs.max_iterations iterations.
#ifndef DEFORMPLAN_SOLVERS_LBFGS_BASELINE_H_
#define DEFORMPLAN_SOLVERS_LBFGS_BASELINE_H_

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/control/dmp.h"
#include "core/base/status.h"
#include "solvers/lbfgs_minimizer.h"
#include "solvers/plan_objective.h"
#include "solvers/plan_result.h"

namespace deformplan {

struct LbfgsBaselineOptions {
  int max_iterations = 1000;  // ≥ 1: L-BFGS iterations in all, over every restart.
  // One L-BFGS run between contact-set updates: lbfgs.max_iterations ≥ 1 iterations (each
  // update restarts L-BFGS, which drops its curvature pairs), its tolerances and rank.
  LbfgsOptions lbfgs = [] {
    LbfgsOptions run;
    run.max_iterations = 25;
    run.function_tolerance = 1e-8;
    return run;
  }();
  // A contact entering the set starts with the normal force initial_support · F_ref / K_i
  // (F_ref = plan.eom.force_scale, K_i the frame's members) and no friction: the cone
  // parameterization has zero gradient at zero force, so contacts must start loaded; ≥ 0.
  double initial_support = 1.0;
  DmpInitOptions init;  // Initial W; a periodic DMP starts at init.tau (no τ multi-start).
  int num_threads = 1;  // ≥ 1: Ceres evaluation and per-frame chain rule.

  bool IsValid(std::string* why) const;
};

enum class LbfgsBaselineStatus {
  kConverged,          // An L-BFGS run met a tolerance and the contact sets then stayed.
  kMaxIterations,      // max_iterations iterations done.
  kLineSearchFailure,  // L-BFGS stalled (no acceptable step) and the contact sets then stayed.
  kFailed,             // The objective could not be evaluated (message in the result).
};
const char* ToString(LbfgsBaselineStatus status);

// Each log entry is one L-BFGS iteration: total_cost, terms, dmp_cost (C_DMP with q
// eliminated), contacts, contacts_added and contacts_removed (on the first iteration after an
// update), tau and seconds_total (the iteration's time inside L-BFGS) apply; candidates is 1
// and qcqp_failures and the seconds_controller / seconds_forces / seconds_trajectory phase
// times are 0 (no phases). state.dmp_targets is D(t_i; W); wall_seconds includes the
// per-iteration term breakdown of the log.
struct LbfgsBaselineResult : PlanResult {
  LbfgsBaselineStatus status = LbfgsBaselineStatus::kFailed;
  double initial_cost = 0;       // C at the start.
  double gradient_max_norm = 0;  // max |∂C/∂x_k| at the last iterate (small at a minimum).
  int evaluations = 0;           // Objective evaluations, line searches included.
  int restarts = 0;              // L-BFGS runs after the first.
};

// Runs the baseline from `initial` (n × (T + 1); its column 0 is replaced by plan.initial).
// `progress`, if set, is called after every L-BFGS iteration.
StatusOr<LbfgsBaselineResult> RunLbfgsBaseline(
    const PlanProblem& plan, const LbfgsBaselineOptions& options, const Trajectory& initial,
    const std::function<void(const OuterIterationLog&)>& progress = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_LBFGS_BASELINE_H_
