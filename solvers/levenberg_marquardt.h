// Levenberg–Marquardt on a ceres::Problem (the hybrid optimizer's P-step, docs/method.md §5.4):
// a thin wrapper that fixes the trust-region strategy and exposes the few settings we tune.
#ifndef DEFORMPLAN_SOLVERS_LEVENBERG_MARQUARDT_H_
#define DEFORMPLAN_SOLVERS_LEVENBERG_MARQUARDT_H_

#include <string>

#include <ceres/types.h>

#include "core/base/status.h"
#include "solvers/minimizer_options.h"
#include "solvers/minimizer_summary.h"

namespace ceres {
class Problem;
}  // namespace ceres

namespace deformplan {

// The shared fields' f is the cost ½ Σ |r_k|².
struct LevenbergMarquardtOptions : MinimizerOptions {
  LevenbergMarquardtOptions()
      : MinimizerOptions(/*max_iterations=*/50, /*function_tolerance=*/1e-10,
                         /*gradient_tolerance=*/1e-12, /*parameter_tolerance=*/1e-10) {}

  double initial_trust_region_radius = 1e4;  // > 0; 1/λ of the first damped step.
  // The spacetime Jacobian is block-banded (frame i couples to i−1, i+1), so sparse Cholesky of
  // JᵀJ is the default; DENSE_QR suits only a few hundred parameters.
  ceres::LinearSolverType linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  int num_threads = 1;  // ≥ 1; Jacobian evaluation and linear algebra threads.

  // False, with the offending field and value in *why, if a field is out of range or the
  // linear solver is not available in this Ceres build.
  bool IsValid(std::string* why) const;
};

// Minimizes ½ Σ |r_k|² over the problem's parameter blocks, updating them in place. Fails on
// invalid options; numerical outcomes are statuses in the summary.
StatusOr<MinimizerSummary> SolveLevenbergMarquardt(const LevenbergMarquardtOptions& options,
                                                   ceres::Problem* problem);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_LEVENBERG_MARQUARDT_H_
