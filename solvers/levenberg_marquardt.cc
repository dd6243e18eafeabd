#include "solvers/levenberg_marquardt.h"

#include <cmath>
#include <sstream>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <glog/logging.h>

namespace deformplan {
namespace {

ceres::Solver::Options ToCeres(const LevenbergMarquardtOptions& options) {
  ceres::Solver::Options ceres_options;
  SetSharedCeresOptions(options, &ceres_options);
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres_options.linear_solver_type = options.linear_solver_type;
  ceres_options.initial_trust_region_radius = options.initial_trust_region_radius;
  ceres_options.num_threads = options.num_threads;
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
  if (!SharedFieldsValid("LevenbergMarquardtOptions", why)) return false;
  std::ostringstream s;
  if (!(initial_trust_region_radius > 0.0) || !std::isfinite(initial_trust_region_radius)) {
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
  VLOG(2) << ceres_summary.FullReport();

  return SummaryFromCeres(ceres_summary);
}

}  // namespace deformplan
