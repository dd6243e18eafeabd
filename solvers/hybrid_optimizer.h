// The hybrid optimizer (seed: Algorithm 7; method.md §5): alternate the closed-form Q-step,
// the DMP W-step (L-BFGS with the τ multi-start), the per-frame f_E-step (interior-point
// QCQPs) and the P-step (Levenberg–Marquardt on the trajectory), then update the contact sets.
#ifndef DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_
#define DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/controller_step.h"
#include "solvers/levenberg_marquardt.h"
#include "solvers/plan_objective.h"
#include "solvers/qcqp_settings.h"

namespace deformplan {

struct HybridOptions {
  int outer_iterations = 100;  // ≥ 1: stop with kMaxIterations after this many.
  // Stop with kConverged when the total cost decreased by less than this fraction over the
  // last `patience` outer iterations; ≥ 0.
  double relative_tolerance = 1e-4;
  int patience = 5;  // ≥ 1.
  LevenbergMarquardtOptions lm = [] {
    LevenbergMarquardtOptions few;
    few.max_iterations = 10;
    return few;
  }();
  QcqpSettings qcqp;
  ControllerStepOptions controller;

  bool IsValid(std::string* why) const;
};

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

enum class HybridStatus {
  kConverged,      // Relative decrease below relative_tolerance over `patience` iterations.
  kMaxIterations,  // outer_iterations done without converging.
  kFailed,         // A step failed (message in the result).
};
const char* ToString(HybridStatus status);

struct HybridResult {
  HybridStatus status = HybridStatus::kFailed;
  std::string message;
  Trajectory frames;               // n × (T + 1).
  PlanState state;                 // DMP targets, contact forces and sets at the end.
  Eigen::VectorXd dmp_parameters;  // W (Dmp layout of PlanProblem::dmp).
  double tau = 0;
  std::vector<OuterIterationLog> log;
  double wall_seconds = 0;
};

// Runs the optimizer from `initial` (n × (T + 1); its column 0 must be plan.initial).
// `progress`, if set, is called after every outer iteration.
StatusOr<HybridResult> RunHybridOptimizer(
    const PlanProblem& plan, const HybridOptions& options, const Trajectory& initial,
    const std::function<void(const OuterIterationLog&)>& progress = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_HYBRID_OPTIMIZER_H_
