#include "solvers/minimizer_summary.h"

#include <cstdio>

#include <glog/logging.h>

namespace deformplan {
namespace {

bool StartsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

const char* ToString(MinimizerStatus status) {
  switch (status) {
    case MinimizerStatus::kGradientTolerance:
      return "GradientTolerance";
    case MinimizerStatus::kFunctionTolerance:
      return "FunctionTolerance";
    case MinimizerStatus::kParameterTolerance:
      return "ParameterTolerance";
    case MinimizerStatus::kMinTrustRegionRadius:
      return "MinTrustRegionRadius";
    case MinimizerStatus::kMaxIterations:
      return "MaxIterations";
    case MinimizerStatus::kLineSearchFailure:
      return "LineSearchFailure";
    case MinimizerStatus::kFailure:
      return "Failure";
  }
  LOG(FATAL) << "unknown MinimizerStatus " << static_cast<int>(status);
  return "";
}

bool IsConverged(MinimizerStatus status) {
  switch (status) {
    case MinimizerStatus::kGradientTolerance:
    case MinimizerStatus::kFunctionTolerance:
    case MinimizerStatus::kParameterTolerance:
    case MinimizerStatus::kMinTrustRegionRadius:
      return true;
    case MinimizerStatus::kMaxIterations:
    case MinimizerStatus::kLineSearchFailure:
    case MinimizerStatus::kFailure:
      return false;
  }
  LOG(FATAL) << "unknown MinimizerStatus " << static_cast<int>(status);
  return false;
}

MinimizerStatus StatusFromCeres(ceres::TerminationType type, const std::string& message) {
  switch (type) {
    case ceres::CONVERGENCE:
      if (StartsWith(message, "Gradient tolerance")) return MinimizerStatus::kGradientTolerance;
      if (StartsWith(message, "Function tolerance")) return MinimizerStatus::kFunctionTolerance;
      if (StartsWith(message, "Parameter tolerance")) return MinimizerStatus::kParameterTolerance;
      if (StartsWith(message, "Minimum trust region")) {
        return MinimizerStatus::kMinTrustRegionRadius;
      }
      LOG(FATAL) << "unrecognized Ceres convergence message (Ceres version?): " << message;
      return MinimizerStatus::kFailure;
    case ceres::NO_CONVERGENCE:
      // The wrappers set no time limit, so the iteration limit is the only way to get here.
      return MinimizerStatus::kMaxIterations;
    case ceres::FAILURE:
      if (StartsWith(message, "Line search")) return MinimizerStatus::kLineSearchFailure;
      return MinimizerStatus::kFailure;
    case ceres::USER_SUCCESS:
    case ceres::USER_FAILURE:
      LOG(FATAL) << "the wrappers install no callback that could stop Ceres: " << message;
      return MinimizerStatus::kFailure;
  }
  LOG(FATAL) << "unknown ceres::TerminationType " << static_cast<int>(type);
  return MinimizerStatus::kFailure;
}

std::string MinimizerSummary::BriefReport() const {
  char line[256];
  std::snprintf(line, sizeof(line), "%s after %d iterations: cost %.6e -> %.6e (%.3f s)",
                ToString(status), iterations, initial_cost, final_cost, time_seconds);
  return line;
}

}  // namespace deformplan
