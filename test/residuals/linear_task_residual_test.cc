#include "residuals/linear_task_residual.h"

#include <gtest/gtest.h>

#include "test/testing/cost_function_checker.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;
using testing_util::RandomVector;

constexpr FrameLayout kLayout{4};  // r = 4, n = 10.

TEST(LinearTaskResidual, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(7);
  const Eigen::Vector3d v(0.3, -1.0, 2.0);
  const auto com = MakeComTargetResidual(kLayout, v, 2.0);
  const auto velocity = MakeComVelocityResidual(kLayout, v, 0.05, 3.0);
  const auto height = MakeHeightResidual(kLayout, Eigen::Vector3d::UnitZ(), 0.7, 1.5);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd a = RandomVector(10, 2.0, &rng), b = RandomVector(10, 2.0, &rng);
    ExpectJacobiansMatchFiniteDifferences(*com, {a});
    ExpectJacobiansMatchFiniteDifferences(*velocity, {a, b});
    ExpectJacobiansMatchFiniteDifferences(*height, {a});
  }
}

TEST(LinearTaskResidual, ValuesOnHandComputedFrames) {
  Eigen::VectorXd p0 = Eigen::VectorXd::Zero(10), p1 = Eigen::VectorXd::Zero(10);
  p1.segment(kLayout.c(), 3) = Eigen::Vector3d(1.0, 2.0, 3.0);
  double r[3];
  const double* next_then_current[] = {p1.data(), p0.data()};

  // sqrt(4) · (c − target) = 2 · (1 − 0, 2 − 2, 3 − 1).
  MakeComTargetResidual(kLayout, {0, 2, 1}, 4.0)->Evaluate(next_then_current, r, nullptr);
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_DOUBLE_EQ(r[1], 0.0);
  EXPECT_DOUBLE_EQ(r[2], 4.0);
  // Velocity over h = 0.5 s: (2, 4, 6) − (2, 4, 6) = 0.
  MakeComVelocityResidual(kLayout, {2, 4, 6}, 0.5, 1.0)->Evaluate(next_then_current, r, nullptr);
  EXPECT_NEAR(Eigen::Vector3d(r[0], r[1], r[2]).norm(), 0.0, 1e-15);
  // Height along z: 3 − 1.25.
  MakeHeightResidual(kLayout, Eigen::Vector3d::UnitZ(), 1.25, 1.0)->Evaluate(next_then_current, r, nullptr);
  EXPECT_DOUBLE_EQ(r[0], 1.75);
}

}  // namespace
}  // namespace deformplan
