// The stop rules and logging that the L-BFGS and Levenberg–Marquardt wrappers share, their
// validation, and their one translation into Ceres' options.
#ifndef DEFORMPLAN_SOLVERS_MINIMIZER_OPTIONS_H_
#define DEFORMPLAN_SOLVERS_MINIMIZER_OPTIONS_H_

#include <string>

#include <ceres/types.h>

namespace deformplan {

// A base of LbfgsOptions and LevenbergMarquardtOptions; each sets its own defaults through the
// protected constructor.
struct MinimizerOptions {
  int max_iterations;          // ≥ 1; stop with kMaxIterations after this many.
  double function_tolerance;   // ≥ 0; kFunctionTolerance when |Δf|/f ≤ this.
  double gradient_tolerance;   // ≥ 0; kGradientTolerance when max |∂f/∂x_i| ≤ this.
  double parameter_tolerance;  // ≥ 0; kParameterTolerance when |Δx| ≤ this (|x| + this).
  bool log_progress = false;   // Print one line per iteration to stdout (Ceres' table).

  // False, with "<owner>.<field> = <value> must …" in *why (owner: the derived struct's name),
  // if a field above is out of range. The derived structs' IsValid start with this.
  bool SharedFieldsValid(const std::string& owner, std::string* why) const;

 protected:
  MinimizerOptions(int max_iterations, double function_tolerance, double gradient_tolerance,
                   double parameter_tolerance)
      : max_iterations(max_iterations),
        function_tolerance(function_tolerance),
        gradient_tolerance(gradient_tolerance),
        parameter_tolerance(parameter_tolerance) {}
};

// Sets the fields above on a ceres::Solver::Options or a ceres::GradientProblemSolver::Options
// (the two share these field names).
template <typename CeresOptions>
void SetSharedCeresOptions(const MinimizerOptions& options, CeresOptions* ceres_options) {
  ceres_options->max_num_iterations = options.max_iterations;
  ceres_options->function_tolerance = options.function_tolerance;
  ceres_options->gradient_tolerance = options.gradient_tolerance;
  ceres_options->parameter_tolerance = options.parameter_tolerance;
  ceres_options->minimizer_progress_to_stdout = options.log_progress;
  ceres_options->logging_type =
      options.log_progress ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
}

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_MINIMIZER_OPTIONS_H_
