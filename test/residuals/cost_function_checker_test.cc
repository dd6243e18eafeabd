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

// Meant to be r = (x0², x1), but the residual forgets x1 and so does its Jacobian: the second
// block's analytic and numeric Jacobians are both zero although the true derivative is 1.
class ForgetsSecondBlock final : public ceres::SizedCostFunction<2, 1, 1> {
 public:
  bool Evaluate(double const* const* x, double* r, double** j) const override {
    r[0] = x[0][0] * x[0][0];
    r[1] = 0.0;  // Bug: should be x[1][0].
    if (j && j[0]) {
      j[0][0] = 2.0 * x[0][0];
      j[0][1] = 0.0;
    }
    if (j && j[1]) {
      j[1][0] = 0.0;
      j[1][1] = 0.0;  // Consistent with the bug, so analytic = numeric.
    }
    return true;
  }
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

// The case the comparison alone passes: analytic = numeric = 0 on a block that should be live.
TEST(CostFunctionChecker, RejectsABlockWhoseJacobiansAreBothZero) {
  const std::vector<Eigen::VectorXd> x = {Eigen::VectorXd::Constant(1, 0.7),
                                          Eigen::VectorXd::Constant(1, -0.4)};
  EXPECT_THAT(InterceptedFailures([&] {
                testing_util::ExpectJacobiansMatchFiniteDifferences(ForgetsSecondBlock(), x);
              }),
              ::testing::HasSubstr("block 1: the numeric Jacobian is zero"));
  // Declared, the same block passes: the comparison itself has nothing to object to, which is
  // exactly why the old checker (comparison only) let the bug through.
  testing_util::JacobianCheckOptions declared;
  declared.zero_blocks = {1};
  EXPECT_EQ(InterceptedFailures([&] {
              testing_util::ExpectJacobiansMatchFiniteDifferences(ForgetsSecondBlock(), x,
                                                                  declared);
            }),
            "");
}

// A right Jacobian that is zero at the checked point by accident (d(x²)/dx at 0) fails unless
// the caller declares it; a declared block that turns out live fails too.
TEST(CostFunctionChecker, ZeroBlocksMustBeDeclaredAndDeclarationsMustHold) {
  const std::vector<Eigen::VectorXd> at_zero = {Eigen::VectorXd::Zero(1)};
  EXPECT_THAT(InterceptedFailures([&] {
                testing_util::ExpectJacobiansMatchFiniteDifferences(Square(1.0), at_zero);
              }),
              ::testing::HasSubstr("block 0: the numeric Jacobian is zero"));
  testing_util::JacobianCheckOptions declared;
  declared.zero_blocks = {0};
  EXPECT_EQ(InterceptedFailures([&] {
              testing_util::ExpectJacobiansMatchFiniteDifferences(Square(1.0), at_zero, declared);
            }),
            "");
  const std::vector<Eigen::VectorXd> live = {Eigen::VectorXd::Constant(1, 0.7)};
  EXPECT_THAT(InterceptedFailures([&] {
                testing_util::ExpectJacobiansMatchFiniteDifferences(Square(1.0), live, declared);
              }),
              ::testing::HasSubstr("block 0 is declared zero"));
}

}  // namespace
}  // namespace deformplan
