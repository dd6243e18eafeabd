// The shared Jacobian checker must catch a wrong Jacobian, or every residual test is vacuous.
#include "test/testing/cost_function_checker.h"

#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>

#include <ceres/sized_cost_function.h>

namespace deformplan {
namespace {

// r = x0², with a Jacobian that is right or off by a factor.
class Square final : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit Square(double jacobian_factor) : factor_(jacobian_factor) {}
  bool Evaluate(double const* const* x, double* r, double** j) const override {
    r[0] = x[0][0] * x[0][0];
    if (j && j[0]) j[0][0] = factor_ * 2.0 * x[0][0];
    return true;
  }

 private:
  double factor_;
};

// The messages of the gtest failures that `check` reports, intercepted.
template <typename Check>
std::string InterceptedFailures(Check check) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    check();
  }
  std::string messages;
  for (int k = 0; k < results.size(); ++k) messages += results.GetTestPartResult(k).message();
  return messages;
}

TEST(CostFunctionChecker, AcceptsRightAndRejectsWrongJacobians) {
  const std::vector<Eigen::VectorXd> x = {Eigen::VectorXd::Constant(1, 0.7)};
  testing_util::ExpectJacobiansMatchFiniteDifferences(Square(1.0), x);
  EXPECT_THAT(InterceptedFailures([&] {
                testing_util::ExpectJacobiansMatchFiniteDifferences(Square(1.01), x);
              }),
              ::testing::HasSubstr("relative error"));
  EXPECT_THAT(InterceptedFailures([&] {
                testing_util::ExpectJacobiansMatchFiniteDifferences(Square(0.0), x);
              }),
              ::testing::HasSubstr("all zero"));
}

}  // namespace
}  // namespace deformplan
