// L-BFGS on a smooth unconstrained function: a thin wrapper over Ceres'
// GradientProblemSolver (line_search_direction_type = LBFGS, Wolfe line search).
#ifndef DEFORMPLAN_SOLVERS_LBFGS_MINIMIZER_H_
#define DEFORMPLAN_SOLVERS_LBFGS_MINIMIZER_H_

#include <functional>
#include <string>

#include <Eigen/Core>
#include <ceres/first_order_function.h>

#include "core/base/status.h"
#include "solvers/minimizer_options.h"
#include "solvers/minimizer_summary.h"

namespace deformplan {

struct LbfgsOptions : MinimizerOptions {
  LbfgsOptions()
      : MinimizerOptions(/*max_iterations=*/100, /*function_tolerance=*/1e-12,
                         /*gradient_tolerance=*/1e-10, /*parameter_tolerance=*/1e-12) {}

  int lbfgs_rank = 20;  // ≥ 1; number of (s, y) pairs in the inverse-Hessian model.

  // False, with the offending field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// One iteration as an observer of MinimizeLbfgs sees it (Ceres' IterationSummary fields).
struct LbfgsIteration {
  int iteration = 0;           // 0 is the initial point.
  double cost = 0;             // f at the iterate.
  double gradient_max_norm = 0;
  double step_size = 0;        // Accepted line-search step (0 at iteration 0).
  int line_search_evaluations = 0;  // Function evaluations of this iteration's line search.
  double seconds = 0;          // Time spent in this iteration, s.
};
// Called after every iteration with the iterate x.
using LbfgsObserver = std::function<void(const LbfgsIteration&, const Eigen::VectorXd& x)>;

// Minimizes `function` from *x (updated in place to the best point found). Fails, without
// touching *x, on invalid options or when x has the wrong size; every numerical outcome,
// including a failed line search, is a status in the summary. `observer`, if set, sees every
// iteration (then *x holds the iterate during the solve).
StatusOr<MinimizerSummary> MinimizeLbfgs(const ceres::FirstOrderFunction& function,
                                         const LbfgsOptions& options, Eigen::VectorXd* x,
                                         const LbfgsObserver& observer = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_LBFGS_MINIMIZER_H_
