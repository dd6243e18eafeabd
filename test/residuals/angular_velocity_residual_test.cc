#include "residuals/angular_velocity_residual.h"

#include <glog/logging.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/rotation.h"
#include "test/testing/cost_function_checker.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;
using testing_util::RandomVector;

constexpr FrameLayout kLayout{4};  // r = 4, n = 10.

// Frame configurations with the given rotation vectors (and arbitrary u, c).
Eigen::VectorXd Frame(const Eigen::Vector3d& w) {
  Eigen::VectorXd p = Eigen::VectorXd::Constant(kLayout.dof(), 0.3);
  p.segment<3>(kLayout.w()) = w;
  return p;
}

Eigen::Vector3d Evaluate(const AngularVelocityResidual& residual, const Eigen::Vector3d& w_i,
                         const Eigen::Vector3d& w_previous) {
  const Eigen::VectorXd a = Frame(w_i), b = Frame(w_previous);
  const double* blocks[] = {a.data(), b.data()};
  Eigen::Vector3d r;
  CHECK(residual.Evaluate(blocks, r.data(), nullptr));
  return r;
}

TEST(AngularVelocityResidual, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(5);
  const AngularVelocityResidual residual(kLayout, Eigen::Vector3d(1.0, -2.0, 0.5), 0.05, 2.0);
  // Step rotations from tiny (series branch of J_l⁻¹) to large (2.5 rad), from anywhere.
  for (double step : {1e-4, 0.1, 2.5}) {
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd previous = RandomVector(kLayout.dof(), 2.0, &rng);
      const Eigen::Vector3d w_previous = previous.segment<3>(kLayout.w());
      const Eigen::Vector3d delta = step * RandomVector(3, 1.0, &rng).normalized();
      Eigen::VectorXd current = RandomVector(kLayout.dof(), 2.0, &rng);
      current.segment<3>(kLayout.w()) =
          RotationVectorFromMatrix(RotationFromVector(delta) * RotationFromVector(w_previous));
      ExpectJacobiansMatchFiniteDifferences(residual, {current, previous});
    }
  }
}

TEST(AngularVelocityResidual, SteadySpinAboutZIsExact) {
  // w(t) = ω t ẑ at ω = 3 rad/s, h = 0.1 s, through more than one turn: zero residual.
  const double omega = 3.0, h = 0.1;
  const AngularVelocityResidual residual(kLayout, Eigen::Vector3d(0, 0, omega), h, 1.0);
  for (int i = 1; i <= 30; ++i) {
    const Eigen::Vector3d r = Evaluate(residual, Eigen::Vector3d(0, 0, omega * i * h),
                                       Eigen::Vector3d(0, 0, omega * (i - 1) * h));
    EXPECT_LT(r.norm(), 1e-12) << "frame " << i;
  }
}

TEST(AngularVelocityResidual, IsTheWorldFrameRate) {
  // A tilted body R_0 spinning about world axis a: R_1 = exp(h ω [a]×) R_0 gives zero
  // residual; the same spin about the body axis, R_1 = R_0 exp(h ω [a]×), is the world-frame
  // rate R_0 a ω, so the residual is sqrt(weight) ω (R_0 a − a).
  const double omega = 2.0, h = 0.05, weight = 4.0;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2) / 3.0, w_0(0.4, -0.9, 0.3);
  const AngularVelocityResidual residual(kLayout, omega * axis, h, weight);
  const Eigen::Matrix3d r_0 = RotationFromVector(w_0), spin = RotationFromVector(h * omega * axis);
  const Eigen::Vector3d world = Evaluate(residual, RotationVectorFromMatrix(spin * r_0), w_0);
  EXPECT_LT(world.norm(), 1e-12);
  const Eigen::Vector3d body = Evaluate(residual, RotationVectorFromMatrix(r_0 * spin), w_0);
  EXPECT_LT((body - std::sqrt(weight) * omega * (r_0 * axis - axis)).norm(), 1e-12);
}

TEST(AngularVelocityResidual, RefusesAHalfTurnStep) {
  const AngularVelocityResidual residual(kLayout, Eigen::Vector3d::Zero(), 0.1, 1.0);
  const Eigen::VectorXd a = Frame(Eigen::Vector3d(0, 0, M_PI)), b = Frame(Eigen::Vector3d::Zero());
  const double* blocks[] = {a.data(), b.data()};
  Eigen::Vector3d r;
  EXPECT_FALSE(residual.Evaluate(blocks, r.data(), nullptr));
}

}  // namespace
}  // namespace deformplan
