#include "solvers/minimizer_summary.h"

#include <string>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(StatusFromCeres, NamesTheStoppingRuleFromCeresMessages) {
  EXPECT_EQ(StatusFromCeres(ceres::CONVERGENCE,
                            "Gradient tolerance reached. Gradient max norm: 1e-11 <= 1e-10"),
            MinimizerStatus::kGradientTolerance);
  EXPECT_EQ(StatusFromCeres(ceres::CONVERGENCE,
                            "Function tolerance reached. |cost_change|/cost: 1e-13 <= 1e-12"),
            MinimizerStatus::kFunctionTolerance);
  EXPECT_EQ(StatusFromCeres(ceres::CONVERGENCE,
                            "Parameter tolerance reached. Relative step_norm: 0 <= 1e-8."),
            MinimizerStatus::kParameterTolerance);
  EXPECT_EQ(
      StatusFromCeres(ceres::CONVERGENCE,
                      "Minimum trust region radius reached. Trust region radius: 1e-33 <= 1e-32"),
      MinimizerStatus::kMinTrustRegionRadius);
  EXPECT_EQ(StatusFromCeres(ceres::NO_CONVERGENCE,
                            "Maximum number of iterations reached. Number of iterations: 3."),
            MinimizerStatus::kMaxIterations);
  EXPECT_EQ(StatusFromCeres(ceres::FAILURE, "Line search failed: step_size too small: 1e-10"),
            MinimizerStatus::kLineSearchFailure);
  EXPECT_EQ(StatusFromCeres(ceres::FAILURE, "Residual and Jacobian evaluation failed."),
            MinimizerStatus::kFailure);
}

TEST(MinimizerStatus, OnlyToleranceStopsCountAsConverged) {
  EXPECT_TRUE(IsConverged(MinimizerStatus::kGradientTolerance));
  EXPECT_TRUE(IsConverged(MinimizerStatus::kFunctionTolerance));
  EXPECT_TRUE(IsConverged(MinimizerStatus::kParameterTolerance));
  EXPECT_TRUE(IsConverged(MinimizerStatus::kMinTrustRegionRadius));
  EXPECT_FALSE(IsConverged(MinimizerStatus::kMaxIterations));
  EXPECT_FALSE(IsConverged(MinimizerStatus::kLineSearchFailure));
  EXPECT_FALSE(IsConverged(MinimizerStatus::kFailure));
}

TEST(MinimizerSummary, BriefReportNamesStatusIterationsAndCosts) {
  MinimizerSummary summary;
  summary.status = MinimizerStatus::kFunctionTolerance;
  summary.iterations = 12;
  summary.initial_cost = 24.2;
  summary.final_cost = 1.5e-9;
  const std::string report = summary.BriefReport();
  EXPECT_NE(report.find("FunctionTolerance"), std::string::npos) << report;
  EXPECT_NE(report.find("12 iterations"), std::string::npos) << report;
  EXPECT_NE(report.find("2.420000e+01"), std::string::npos) << report;
  EXPECT_NE(report.find("1.500000e-09"), std::string::npos) << report;
}

}  // namespace
}  // namespace deformplan
