#include "residuals/orientation_residual.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math/rotation.h"
#include "test/testing/cost_function_checker.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;
using testing_util::RandomVector;

constexpr FrameLayout kLayout{4};  // r = 4, n = 10.

TEST(OrientationResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  const OrientationResidual residual(kLayout, Eigen::Vector3d(0.2, -0.4, 1.1), 3.0);
  // Rotation vectors from near the identity (series branch) to beyond one turn.
  for (double scale : {1e-3, 1.0, 4.0}) {
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd p = RandomVector(kLayout.dof(), 1.0, &rng);
      p.segment<3>(kLayout.w()) = RandomVector(3, scale, &rng);
      ExpectJacobiansMatchFiniteDifferences(residual, {p});
    }
  }
}

TEST(OrientationResidual, QuarterTurnFromUpright) {
  // R(π/2 ẑ) − I = [[−1, −1, 0], [1, −1, 0], [0, 0, 0]]; |·|²_F = 4, times weight 2.25 = 9.
  const OrientationResidual residual(kLayout, Eigen::Vector3d::Zero(), 2.25);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(kLayout.dof());
  p.segment<3>(kLayout.w()) = Eigen::Vector3d(0, 0, M_PI / 2);
  p.head(kLayout.r).setConstant(0.7);  // u and c do not matter.
  Eigen::Matrix<double, 9, 1> r;
  const double* blocks[] = {p.data()};
  ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
  Eigen::Matrix3d expected;
  expected << -1, -1, 0, 1, -1, 0, 0, 0, 0;
  EXPECT_LT((Eigen::Map<const Eigen::Matrix3d>(r.data()) - 1.5 * expected).norm(), 1e-14);
  EXPECT_NEAR(r.squaredNorm(), 9.0, 1e-13);
}

TEST(OrientationResidual, IsZeroAtTheTargetAfterAFullTurn) {
  const Eigen::Vector3d target(0.3, 0.1, -0.5);
  const OrientationResidual residual(kLayout, target, 1.0);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(kLayout.dof());
  p.segment<3>(kLayout.w()) = target * (1.0 + 2.0 * M_PI / target.norm());
  Eigen::Matrix<double, 9, 1> r;
  const double* blocks[] = {p.data()};
  ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
  EXPECT_LT(r.norm(), 1e-14);
}

}  // namespace
}  // namespace deformplan
