#include "solvers/cone_force_parameterization.h"

#include <gtest/gtest.h>

#include <random>

namespace deformplan {
namespace {

std::vector<Eigen::Vector3d> Normals() {
  return {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
          Eigen::Vector3d(0.3, -0.5, 0.8).normalized()};
}

TEST(MakeContactFrame, TangentsAreAnOrthonormalBasisOfTheTangentPlane) {
  for (const Eigen::Vector3d& n : Normals()) {
    const ContactFrame frame = MakeContactFrame(n, 0.5);
    EXPECT_NEAR((frame.tangents.transpose() * frame.tangents - Eigen::Matrix2d::Identity()).norm(),
                0.0, 1e-12);
    EXPECT_NEAR((frame.tangents.transpose() * n).norm(), 0.0, 1e-12);
  }
}

TEST(ConeForce, EveryParameterGivesAForceStrictlyInsideTheCone) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-50, 50);
  for (const Eigen::Vector3d& n : Normals()) {
    const ContactFrame frame = MakeContactFrame(n, 0.7);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d theta(uniform(rng), uniform(rng), uniform(rng));
      const Eigen::Vector3d f = ConeForce(frame, theta);
      const double normal = n.dot(f);
      EXPECT_NEAR(normal, theta[0] * theta[0], 1e-9 * normal);
      EXPECT_LT((f - normal * n).norm(), 0.7 * normal);
    }
  }
}

TEST(ConeForce, NormalParametersGiveAPurelyNormalForce) {
  const ContactFrame frame = MakeContactFrame(Normals()[3], 0.7);
  EXPECT_NEAR((ConeForce(frame, NormalForceParameters(4.0)) - 4.0 * frame.normal).norm(), 0.0,
              1e-12);
}

// φ(f) = cᵀf + ½|f|² through the map, against central differences of φ(ConeForce(θ)).
TEST(ConeForceGradient, MatchesCentralDifferences) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(-2, 2);
  const Eigen::Vector3d c(0.4, -1.1, 0.7);
  const auto phi = [&](const ContactFrame& frame, const Eigen::Vector3d& theta) {
    const Eigen::Vector3d f = ConeForce(frame, theta);
    return c.dot(f) + 0.5 * f.squaredNorm();
  };
  for (const Eigen::Vector3d& n : Normals()) {
    const ContactFrame frame = MakeContactFrame(n, 0.6);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d theta(uniform(rng), uniform(rng), uniform(rng));
      const Eigen::Vector3d analytic = ConeForceGradient(frame, theta, c + ConeForce(frame, theta));
      const double step = 1e-6;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d plus = theta, minus = theta;
        plus[k] += step;
        minus[k] -= step;
        const double numeric = (phi(frame, plus) - phi(frame, minus)) / (2 * step);
        EXPECT_NEAR(analytic[k], numeric, 1e-6 * (1 + std::abs(numeric))) << "entry " << k;
      }
    }
  }
}

}  // namespace
}  // namespace deformplan
