#include "solvers/levenberg_marquardt.h"

#include <cmath>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

// Powell's singular function as four residuals; minimum 0 at x = 0 with a singular Jacobian
// there, so LM converges only linearly near the end (a hard case for the stopping rules).
struct PowellResiduals {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + 10.0 * x[1];
    r[1] = std::sqrt(5.0) * (x[2] - x[3]);
    r[2] = (x[1] - 2.0 * x[2]) * (x[1] - 2.0 * x[2]);
    r[3] = std::sqrt(10.0) * (x[0] - x[3]) * (x[0] - x[3]);
    return true;
  }
};

// Rosenbrock as least squares on one pair (x_a, x_b): r = (10 (x_b − x_a²), 1 − x_a).
struct RosenbrockResiduals {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = 10.0 * (b[0] - a[0] * a[0]);
    r[1] = 1.0 - a[0];
    return true;
  }
};

TEST(LevenbergMarquardt, ReachesThePowellOptimum) {
  double x[4] = {3.0, -1.0, 0.0, 1.0};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<PowellResiduals, 4, 4>(new PowellResiduals), nullptr, x);
  LevenbergMarquardtOptions options;
  options.max_iterations = 200;
  const StatusOr<MinimizerSummary> summary = SolveLevenbergMarquardt(options, &problem);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_TRUE(IsConverged(summary.value().status)) << summary.value().BriefReport();
  EXPECT_DOUBLE_EQ(summary.value().initial_cost, 0.5 * (49.0 + 5.0 + 1.0 + 160.0));
  EXPECT_LT(summary.value().final_cost, 1e-16);
  for (const double xi : x) EXPECT_LT(std::abs(xi), 1e-3);
}

// Extended Rosenbrock as least squares with n/2 independent pairs, one parameter block per
// coordinate: a sparse Jacobian, solved with the default SPARSE_NORMAL_CHOLESKY and DENSE_QR.
class LevenbergMarquardtRosenbrock : public ::testing::TestWithParam<ceres::LinearSolverType> {};

TEST_P(LevenbergMarquardtRosenbrock, ReachesTheOptimum) {
  constexpr int kN = 20;
  double x[kN];
  for (int i = 0; i < kN; i += 2) {
    x[i] = -1.2;
    x[i + 1] = 1.0;
  }
  ceres::Problem problem;
  for (int i = 0; i < kN; i += 2) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RosenbrockResiduals, 2, 1, 1>(new RosenbrockResiduals),
        nullptr, &x[i], &x[i + 1]);
  }
  LevenbergMarquardtOptions options;
  options.linear_solver_type = GetParam();
  const StatusOr<MinimizerSummary> summary = SolveLevenbergMarquardt(options, &problem);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_TRUE(IsConverged(summary.value().status)) << summary.value().BriefReport();
  for (const double xi : x) EXPECT_NEAR(xi, 1.0, 1e-8);
  EXPECT_LT(summary.value().final_cost, 1e-20);
}

INSTANTIATE_TEST_SUITE_P(LinearSolvers, LevenbergMarquardtRosenbrock,
                         ::testing::Values(ceres::SPARSE_NORMAL_CHOLESKY, ceres::DENSE_QR));

TEST(LevenbergMarquardt, StopsAtTheIterationLimit) {
  double x[2] = {-1.2, 1.0};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<RosenbrockResiduals, 2, 1, 1>(new RosenbrockResiduals),
      nullptr, &x[0], &x[1]);
  LevenbergMarquardtOptions options;
  options.max_iterations = 2;
  const StatusOr<MinimizerSummary> summary = SolveLevenbergMarquardt(options, &problem);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary.value().status, MinimizerStatus::kMaxIterations)
      << summary.value().BriefReport();
  EXPECT_EQ(summary.value().iterations, 2);
}

void ExpectRejected(const LevenbergMarquardtOptions& options, const std::string& field) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find(field), std::string::npos) << why;
  double x[2] = {-1.2, 1.0};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<RosenbrockResiduals, 2, 1, 1>(new RosenbrockResiduals),
      nullptr, &x[0], &x[1]);
  const StatusOr<MinimizerSummary> summary = SolveLevenbergMarquardt(options, &problem);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find(field), std::string::npos);
  EXPECT_EQ(x[0], -1.2);
  EXPECT_EQ(x[1], 1.0);
}

TEST(LevenbergMarquardtOptions, DefaultsAreValid) {
  EXPECT_TRUE(LevenbergMarquardtOptions().IsValid(nullptr));
}

TEST(LevenbergMarquardtOptions, RejectsZeroIterations) {
  LevenbergMarquardtOptions options;
  options.max_iterations = 0;
  ExpectRejected(options, "max_iterations");
}

TEST(LevenbergMarquardtOptions, RejectsNegativeFunctionTolerance) {
  LevenbergMarquardtOptions options;
  options.function_tolerance = -1.0;
  ExpectRejected(options, "function_tolerance");
}

TEST(LevenbergMarquardtOptions, RejectsNegativeGradientTolerance) {
  LevenbergMarquardtOptions options;
  options.gradient_tolerance = -1.0;
  ExpectRejected(options, "gradient_tolerance");
}

TEST(LevenbergMarquardtOptions, RejectsInfiniteParameterTolerance) {
  LevenbergMarquardtOptions options;
  options.parameter_tolerance = INFINITY;
  ExpectRejected(options, "parameter_tolerance");
}

TEST(LevenbergMarquardtOptions, RejectsZeroTrustRegionRadius) {
  LevenbergMarquardtOptions options;
  options.initial_trust_region_radius = 0.0;
  ExpectRejected(options, "initial_trust_region_radius");
}

TEST(LevenbergMarquardtOptions, RejectsZeroThreads) {
  LevenbergMarquardtOptions options;
  options.num_threads = 0;
  ExpectRejected(options, "num_threads");
}

TEST(LevenbergMarquardtOptions, RejectsSchurLinearSolvers) {
  LevenbergMarquardtOptions options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  ExpectRejected(options, "linear_solver_type");
}

}  // namespace
}  // namespace deformplan
