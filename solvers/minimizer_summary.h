// What the L-BFGS and Levenberg–Marquardt wrappers report: one status enum and one summary,
// shared so the hybrid loop handles both the same way.
#ifndef DEFORMPLAN_SOLVERS_MINIMIZER_SUMMARY_H_
#define DEFORMPLAN_SOLVERS_MINIMIZER_SUMMARY_H_

#include <string>

#include <ceres/types.h>

namespace deformplan {

// Why a minimizer stopped. The first four are successful terminations.
enum class MinimizerStatus {
  // max_i |∂f/∂x_i| ≤ gradient_tolerance (for LM the gradient of ½|r|²).
  kGradientTolerance,
  // |f_k − f_{k+1}| / f_k ≤ function_tolerance.
  kFunctionTolerance,
  // |x_{k+1} − x_k| ≤ parameter_tolerance (|x_k| + parameter_tolerance).
  kParameterTolerance,
  // LM only: the trust region shrank below its minimum radius (no step decreases the cost).
  kMinTrustRegionRadius,
  // max_iterations iterations ran without meeting a tolerance; x is the best point found.
  kMaxIterations,
  // L-BFGS only: the line search found no acceptable step (f undefined along the direction, or
  // an inconsistent gradient), so x stalled at a point whose gradient is not small; x is the
  // last accepted point.
  kLineSearchFailure,
  // The function could not be evaluated (returned false) at the start, or another failure.
  kFailure,
};

// "GradientTolerance", "FunctionTolerance", … (the enumerator without the k).
const char* ToString(MinimizerStatus status);

// kGradientTolerance … kMinTrustRegionRadius.
bool IsConverged(MinimizerStatus status);

// Ceres reports CONVERGENCE / NO_CONVERGENCE / FAILURE and names the rule that fired only in its
// message; this maps the pair to the rule (Ceres 2.1 message prefixes).
MinimizerStatus StatusFromCeres(ceres::TerminationType type, const std::string& message);

struct MinimizerSummary {
  MinimizerStatus status = MinimizerStatus::kFailure;
  int iterations = 0;         // Minimizer iterations after the initial evaluation.
  double initial_cost = 0.0;  // f(x_0) (LM: ½|r(x_0)|², Ceres' convention).
  double final_cost = 0.0;    // f at the returned x.
  double time_seconds = 0.0;  // Wall time inside the solver.
  std::string message;        // The solver's own explanation of the stop.

  // One line: status, iterations, costs and time.
  std::string BriefReport() const;
};

// Our summary from a ceres::Solver::Summary or a ceres::GradientProblemSolver::Summary (the two
// share these field names).
template <typename CeresSummary>
MinimizerSummary SummaryFromCeres(const CeresSummary& ceres_summary) {
  MinimizerSummary summary;
  summary.status = StatusFromCeres(ceres_summary.termination_type, ceres_summary.message);
  // Ceres records the initial point as iteration 0.
  summary.iterations =
      ceres_summary.iterations.empty() ? 0 : static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  summary.time_seconds = ceres_summary.total_time_in_seconds;
  summary.message = ceres_summary.message;
  return summary;
}

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_MINIMIZER_SUMMARY_H_
