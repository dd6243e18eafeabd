#include "solvers/qcqp_cones.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace deformplan {
namespace {

// A random point strictly inside the product cone (2 second-order cones, 2 rows).
Eigen::VectorXd RandomInterior(std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::VectorXd u(8);
  for (int i = 0; i < 8; ++i) u[i] = uniform(*rng);
  for (int j = 0; j < 2; ++j) u[3 * j] = u.segment<2>(3 * j + 1).norm() + 0.1 + std::abs(u[3 * j]);
  u.tail(2) = u.tail(2).cwiseAbs().array() + 0.1;
  return u;
}

TEST(NesterovToddScaling, MapsZAndSToTheSamePoint) {
  std::mt19937 rng(1);
  const ProductCone cone(2, 2);
  NesterovToddScaling scaling(cone);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd s = RandomInterior(&rng), z = RandomInterior(&rng);
    scaling.Update(s, z);
    // The defining property W z = W⁻¹ s = λ, and W W⁻¹ = I.
    EXPECT_LE((scaling.ApplyW(z) - scaling.ApplyWInverse(s)).norm(), 1e-12 * s.norm());
    EXPECT_LE((scaling.lambda() - scaling.ApplyW(z)).norm(), 1e-12 * s.norm());
    const Eigen::VectorXd v = RandomInterior(&rng);
    EXPECT_LE((scaling.ApplyW(scaling.ApplyWInverse(v)) - v).norm(), 1e-12 * v.norm());
    // λ ∘ λ has the complementarity of (s, z): first entries of each block equal s_jᵀz_j.
    const Eigen::VectorXd ll = cone.Product(scaling.lambda(), scaling.lambda());
    EXPECT_NEAR(ll[0], s.head<3>().dot(z.head<3>()), 1e-12 * s.norm() * z.norm());
  }
}

TEST(ProductCone, SolveProductInvertsTheJordanProduct) {
  std::mt19937 rng(2);
  const ProductCone cone(2, 2);
  const Eigen::VectorXd lambda = RandomInterior(&rng), v = RandomInterior(&rng) - lambda;
  const Eigen::VectorXd x = cone.SolveProduct(lambda, v);
  EXPECT_LE((cone.Product(lambda, x) - v).norm(), 1e-12 * v.norm());
}

TEST(ProductCone, MaxStepReachesTheBoundaryExactly) {
  std::mt19937 rng(3);
  const ProductCone cone(2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd u = RandomInterior(&rng);
    const Eigen::VectorXd du = RandomInterior(&rng) - 3 * RandomInterior(&rng);
    const double step = cone.MaxStep(u, du);
    ASSERT_TRUE(std::isfinite(step));
    EXPECT_NEAR(cone.BoundaryShift(u + step * du), 0, 1e-12);
    EXPECT_LT(cone.BoundaryShift(u + 0.999 * step * du), 0);
  }
}

TEST(ProductCone, MaxStepIsInfiniteAlongAnInteriorDirection) {
  std::mt19937 rng(4);
  const ProductCone cone(2, 2);
  EXPECT_TRUE(std::isinf(cone.MaxStep(RandomInterior(&rng), RandomInterior(&rng))));
}

}  // namespace
}  // namespace deformplan
