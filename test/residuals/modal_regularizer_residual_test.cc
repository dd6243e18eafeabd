// The two modal regularizers: Jacobians against central differences and hand-computed values.
#include <gtest/gtest.h>

#include "residuals/modal_amplitude_residual.h"
#include "residuals/modal_velocity_residual.h"
#include "test/testing/cost_function_checker.h"

namespace deformplan {
namespace {

using testing_util::EvaluateCost;
using testing_util::ExpectJacobiansMatchFiniteDifferences;
using testing_util::RandomVector;

constexpr FrameLayout kLayout{3};  // r = 3, n = 9.

TEST(ModalRegularizers, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(11);
  const auto amplitude = MakeModalAmplitudeResidual(kLayout, 1.3, 0.7);
  const auto velocity = MakeModalVelocityResidual(kLayout, 0.04, 0.6, 2.5);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd a = RandomVector(9, 1.5, &rng), b = RandomVector(9, 1.5, &rng);
    ExpectJacobiansMatchFiniteDifferences(*amplitude, {a});
    ExpectJacobiansMatchFiniteDifferences(*velocity, {a, b});
  }
}

TEST(ModalRegularizers, ScaleIsRootMassTimesSize) {
  // 4 kg, 0.5 m: a mass-weighted rms displacement of 0.5 m (|u|² = 4 · 0.25) is 1 in units of
  // the body size.
  EXPECT_DOUBLE_EQ(ModalScale(4.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(ModalScale(9.0, 2.0), 6.0);
}

TEST(ModalRegularizers, ValuesSeeOnlyTheDeformationBlock) {
  // p = [u; c; w] with large rigid parts that the regularizers must ignore.
  Eigen::VectorXd now(9), before(9);
  now << 1.0, -2.0, 0.5, 10, 20, 30, 1, 2, 3;
  before << 0.5, -2.0, 1.5, -7, 4, 9, -1, 0, 2;
  Eigen::VectorXd r;
  // sqrt(4) · u / 0.5 = (4, −8, 2): cost 16 + 64 + 4 = 84.
  ASSERT_TRUE(EvaluateCost(*MakeModalAmplitudeResidual(kLayout, 0.5, 4.0), {now}, &r, nullptr));
  EXPECT_DOUBLE_EQ(r.squaredNorm(), 84.0);
  EXPECT_DOUBLE_EQ(r[1], -8.0);
  // sqrt(0.01) · (u_i − u_{i−1}) / (0.1 · 2) = (0.25, 0, −0.5).
  ASSERT_TRUE(EvaluateCost(*MakeModalVelocityResidual(kLayout, 0.1, 2.0, 0.01), {now, before},
                           &r, nullptr));
  EXPECT_NEAR(r[0], 0.25, 1e-15);
  EXPECT_NEAR(r[1], 0.0, 1e-15);
  EXPECT_NEAR(r[2], -0.5, 1e-15);
}

}  // namespace
}  // namespace deformplan
