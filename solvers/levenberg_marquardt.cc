#include "solvers/levenberg_marquardt.h"

#include <cmath>
#include <sstream>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <glog/logging.h>

namespace deformplan {
namespace {

bool IsNonNegative(double value) { return value >= 0.0 && std::isfinite(value); }

ceres::Solver::Options ToCeres(const LevenbergMarquardtOptions& options) {
  ceres::Solver::Options ceres_options;
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres_options.linear_solver_type = options.linear_solver_type;
  ceres_options.max_num_iterations = options.max_iterations;
  ceres_options.function_tolerance = options.function_tolerance;
  ceres_options.gradient_tolerance = options.gradient_tolerance;
  ceres_options.parameter_tolerance = options.parameter_tolerance;
  ceres_options.initial_trust_region_radius = options.initial_trust_region_radius;
  ceres_options.num_threads = options.num_threads;
  ceres_options.minimizer_progress_to_stdout = options.log_progress;
  ceres_options.logging_type =
      options.log_progress ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  return ceres_options;
}

// The solvers for a general sparse Jacobian. The Schur solvers assume a bundle-adjustment
// split into eliminable and reduced blocks, which the spacetime problem does not have.
bool IsSupported(ceres::LinearSolverType type) {
  return type == ceres::DENSE_QR || type == ceres::DENSE_NORMAL_CHOLESKY ||
         type == ceres::SPARSE_NORMAL_CHOLESKY || type == ceres::CGNR;
}

}  // namespace

bool LevenbergMarquardtOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  if (max_iterations < 1) {
    s << "LevenbergMarquardtOptions.max_iterations = " << max_iterations << " must be >= 1";
  } else if (!IsNonNegative(function_tolerance)) {
    s << "LevenbergMarquardtOptions.function_tolerance = " << function_tolerance
      << " must be finite, >= 0";
  } else if (!IsNonNegative(gradient_tolerance)) {
    s << "LevenbergMarquardtOptions.gradient_tolerance = " << gradient_tolerance
      << " must be finite, >= 0";
  } else if (!IsNonNegative(parameter_tolerance)) {
    s << "LevenbergMarquardtOptions.parameter_tolerance = " << parameter_tolerance
      << " must be finite, >= 0";
  } else if (!(initial_trust_region_radius > 0.0) || !std::isfinite(initial_trust_region_radius)) {
    s << "LevenbergMarquardtOptions.initial_trust_region_radius = " << initial_trust_region_radius
      << " must be finite, > 0";
  } else if (num_threads < 1) {
    s << "LevenbergMarquardtOptions.num_threads = " << num_threads << " must be >= 1";
  } else if (!IsSupported(linear_solver_type)) {
    s << "LevenbergMarquardtOptions.linear_solver_type = "
      << ceres::LinearSolverTypeToString(linear_solver_type)
      << " is not supported (DENSE_QR, DENSE_NORMAL_CHOLESKY, SPARSE_NORMAL_CHOLESKY, CGNR)";
  } else {
    return true;
  }
  if (why != nullptr) *why = s.str();
  return false;
}

StatusOr<MinimizerSummary> SolveLevenbergMarquardt(const LevenbergMarquardtOptions& options,
                                                   ceres::Problem* problem) {
  CHECK(problem != nullptr);
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("SolveLevenbergMarquardt: " + why);
  const ceres::Solver::Options ceres_options = ToCeres(options);
  CHECK(ceres_options.IsValid(&why))
      << "LevenbergMarquardtOptions translate to invalid Ceres options: " << why;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(ceres_options, problem, &ceres_summary);

  return SummaryFromCeres(ceres_summary);
}

}  // namespace deformplan
