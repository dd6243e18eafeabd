#include "solvers/lbfgs_minimizer.h"

#include <sstream>
#include <string>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <glog/logging.h>

namespace deformplan {
namespace {

// GradientProblem takes ownership of its function; this forwards to one the caller keeps.
class BorrowedFunction final : public ceres::FirstOrderFunction {
 public:
  explicit BorrowedFunction(const ceres::FirstOrderFunction& function) : function_(function) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    return function_.Evaluate(parameters, cost, gradient);
  }
  int NumParameters() const override { return function_.NumParameters(); }

 private:
  const ceres::FirstOrderFunction& function_;
};

// Forwards Ceres' per-iteration summaries, with the iterate, to an LbfgsObserver.
class ObserverCallback final : public ceres::IterationCallback {
 public:
  ObserverCallback(const LbfgsObserver& observer, const Eigen::VectorXd& x)
      : observer_(observer), x_(x) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    LbfgsIteration iteration;
    iteration.iteration = summary.iteration;
    iteration.cost = summary.cost;
    iteration.gradient_max_norm = summary.gradient_max_norm;
    iteration.step_size = summary.step_size;
    iteration.line_search_evaluations = summary.line_search_function_evaluations;
    iteration.seconds = summary.iteration_time_in_seconds;
    observer_(iteration, x_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const LbfgsObserver& observer_;
  const Eigen::VectorXd& x_;
};

}  // namespace

bool LbfgsOptions::IsValid(std::string* why) const {
  if (!SharedFieldsValid("LbfgsOptions", why)) return false;
  if (lbfgs_rank >= 1) return true;
  if (why != nullptr) {
    *why = "LbfgsOptions.lbfgs_rank = " + std::to_string(lbfgs_rank) + " must be >= 1";
  }
  return false;
}

StatusOr<MinimizerSummary> MinimizeLbfgs(const ceres::FirstOrderFunction& function,
                                         const LbfgsOptions& options, Eigen::VectorXd* x,
                                         const LbfgsObserver& observer) {
  CHECK(x != nullptr);
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("MinimizeLbfgs: " + why);
  if (x->size() != function.NumParameters()) {
    std::ostringstream s;
    s << "MinimizeLbfgs: x has " << x->size() << " entries, the function takes "
      << function.NumParameters();
    return Status::Error(s.str());
  }

  ceres::GradientProblemSolver::Options ceres_options;
  SetSharedCeresOptions(options, &ceres_options);
  ceres_options.line_search_direction_type = ceres::LBFGS;
  // Wolfe (curvature) steps keep the L-BFGS inverse-Hessian model positive definite.
  ceres_options.line_search_type = ceres::WOLFE;
  ceres_options.max_lbfgs_rank = options.lbfgs_rank;
  ObserverCallback callback(observer, *x);
  if (observer) {
    ceres_options.update_state_every_iteration = true;
    ceres_options.callbacks.push_back(&callback);
  }
  CHECK(ceres_options.IsValid(&why)) << "LbfgsOptions translate to invalid Ceres options: " << why;

  ceres::GradientProblem problem(new BorrowedFunction(function));
  ceres::GradientProblemSolver::Summary ceres_summary;
  ceres::Solve(ceres_options, problem, x->data(), &ceres_summary);

  MinimizerSummary summary = SummaryFromCeres(ceres_summary);
  // When the line search finds no acceptable step, Ceres 2.1 truncates the step to zero and
  // then reports "Parameter tolerance reached" although the gradient is not small: a stall.
  if (summary.status == MinimizerStatus::kParameterTolerance && !ceres_summary.iterations.empty()) {
    const ceres::IterationSummary& last = ceres_summary.iterations.back();
    if (last.step_size == 0.0 && last.gradient_max_norm > options.gradient_tolerance) {
      summary.status = MinimizerStatus::kLineSearchFailure;
    }
  }
  return summary;
}

}  // namespace deformplan
