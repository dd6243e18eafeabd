#include "solvers/lbfgs_minimizer.h"

#include <string>
#include <vector>

#include <ceres/autodiff_first_order_function.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

// Extended Rosenbrock in n (even) dimensions:
// f(x) = Σ_{k < n/2} 100 (x_{2k+1} − x_{2k}²)² + (1 − x_{2k})², minimum 0 at x = (1, …, 1).
// Autodiff gives the gradient, so the test does not rely on a hand-written derivative.
template <int kN>
struct ExtendedRosenbrock {
  template <typename T>
  bool operator()(const T* x, T* cost) const {
    cost[0] = T(0.0);
    for (int k = 0; k < kN / 2; ++k) {
      const T a = x[2 * k + 1] - x[2 * k] * x[2 * k];
      const T b = 1.0 - x[2 * k];
      cost[0] += 100.0 * a * a + b * b;
    }
    return true;
  }
};

template <int kN>
using RosenbrockFunction = ceres::AutoDiffFirstOrderFunction<ExtendedRosenbrock<kN>, kN>;

// The classic start (−1.2, 1) repeated.
Eigen::VectorXd ClassicStart(int n) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; i += 2) x.segment(i, 2) << -1.2, 1.0;
  return x;
}

TEST(LbfgsMinimizer, ReachesTheRosenbrockOptimum) {
  const RosenbrockFunction<2> function(new ExtendedRosenbrock<2>);
  Eigen::VectorXd x = ClassicStart(2);
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, LbfgsOptions(), &x);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_TRUE(IsConverged(summary.value().status)) << summary.value().BriefReport();
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(summary.value().initial_cost, 24.2);  // 100 (1 − 1.44)² + 2.2²
  EXPECT_LT(summary.value().final_cost, 1e-12);
  EXPECT_GT(summary.value().iterations, 0);
}

TEST(LbfgsMinimizer, ReachesTheExtendedRosenbrockOptimumIn20Dimensions) {
  const RosenbrockFunction<20> function(new ExtendedRosenbrock<20>);
  Eigen::VectorXd x = ClassicStart(20);
  LbfgsOptions options;
  options.max_iterations = 500;
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, options, &x);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_TRUE(IsConverged(summary.value().status)) << summary.value().BriefReport();
  EXPECT_LT((x - Eigen::VectorXd::Ones(20)).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_LT(summary.value().final_cost, 1e-12);
}

TEST(LbfgsMinimizer, StopsAtTheIterationLimit) {
  const RosenbrockFunction<2> function(new ExtendedRosenbrock<2>);
  Eigen::VectorXd x = ClassicStart(2);
  LbfgsOptions options;
  options.max_iterations = 3;
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, options, &x);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary.value().status, MinimizerStatus::kMaxIterations);
  EXPECT_EQ(summary.value().iterations, 3);
  EXPECT_LT(summary.value().final_cost, summary.value().initial_cost);
  EXPECT_GT(summary.value().final_cost, 1e-3);
}

// The observer sees iteration 0 (the start) and then every iteration with its iterate, whose
// cost is the one reported.
TEST(LbfgsMinimizer, ObserverSeesEveryIterateWithItsCost) {
  const RosenbrockFunction<2> function(new ExtendedRosenbrock<2>);
  Eigen::VectorXd x = ClassicStart(2);
  LbfgsOptions options;
  options.max_iterations = 5;
  std::vector<int> seen;
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(
      function, options, &x, [&](const LbfgsIteration& step, const Eigen::VectorXd& at) {
        seen.push_back(step.iteration);
        double cost = 0;
        ASSERT_TRUE(function.Evaluate(at.data(), &cost, nullptr));
        EXPECT_DOUBLE_EQ(cost, step.cost) << "iteration " << step.iteration;
        if (step.iteration > 0) {
          EXPECT_GT(step.line_search_evaluations, 0);
        }
      });
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

// |x|², but undefined (Evaluate fails) everywhere except at x_0 = (1, −2): every trial step of
// the line search is invalid.
class UndefinedAwayFromStart final : public ceres::FirstOrderFunction {
 public:
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    if (x[0] != 1.0 || x[1] != -2.0) return false;
    cost[0] = x[0] * x[0] + x[1] * x[1];
    if (gradient != nullptr) {
      gradient[0] = 2.0 * x[0];
      gradient[1] = 2.0 * x[1];
    }
    return true;
  }
  int NumParameters() const override { return 2; }
};

TEST(LbfgsMinimizer, ReportsALineSearchFailureWhenNoTrialStepIsValid) {
  Eigen::VectorXd x(2);
  x << 1.0, -2.0;
  const StatusOr<MinimizerSummary> summary =
      MinimizeLbfgs(UndefinedAwayFromStart(), LbfgsOptions(), &x);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary.value().status, MinimizerStatus::kLineSearchFailure) << summary.value().message;
  EXPECT_FALSE(IsConverged(summary.value().status));
}

TEST(LbfgsMinimizer, RejectsAWrongSizedStartWithoutTouchingIt) {
  const RosenbrockFunction<2> function(new ExtendedRosenbrock<2>);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.5);
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, LbfgsOptions(), &x);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find("3 entries"), std::string::npos);
  EXPECT_EQ(x, Eigen::VectorXd::Constant(3, 0.5));
}

// One test per rejected setting: the message names the field, and the solver refuses to run.
void ExpectRejected(const LbfgsOptions& options, const std::string& field) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find(field), std::string::npos) << why;
  const RosenbrockFunction<2> function(new ExtendedRosenbrock<2>);
  Eigen::VectorXd x = ClassicStart(2);
  const StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, options, &x);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find(field), std::string::npos);
  EXPECT_EQ(x, ClassicStart(2));
}

TEST(LbfgsOptions, DefaultsAreValid) { EXPECT_TRUE(LbfgsOptions().IsValid(nullptr)); }

TEST(LbfgsOptions, RejectsZeroIterations) {
  LbfgsOptions options;
  options.max_iterations = 0;
  ExpectRejected(options, "max_iterations");
}

TEST(LbfgsOptions, RejectsNegativeFunctionTolerance) {
  LbfgsOptions options;
  options.function_tolerance = -1e-6;
  ExpectRejected(options, "function_tolerance");
}

TEST(LbfgsOptions, RejectsNegativeGradientTolerance) {
  LbfgsOptions options;
  options.gradient_tolerance = -1e-6;
  ExpectRejected(options, "gradient_tolerance");
}

TEST(LbfgsOptions, RejectsNaNParameterTolerance) {
  LbfgsOptions options;
  options.parameter_tolerance = std::nan("");
  ExpectRejected(options, "parameter_tolerance");
}

TEST(LbfgsOptions, RejectsZeroRank) {
  LbfgsOptions options;
  options.lbfgs_rank = 0;
  ExpectRejected(options, "lbfgs_rank");
}

}  // namespace
}  // namespace deformplan
