#include "core/model/rs_coordinates.h"

#include <random>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/math/rotation.h"
#include "test/testing/dense_modes.h"
#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

FemModel SmallBeam() {
  Material material;
  material.youngs_modulus = 2e5;
  material.poisson_ratio = 0.35;
  auto fem = BuildFemModel(MakeBoxTetMesh({4, 1, 1}, {2.0, 0.5, 0.5}), material);
  CHECK(fem.ok()) << fem.status().message();
  return std::move(fem).value();
}

Eigen::MatrixXd RandomBasis(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return unit(rng); });
}

TEST(RsCoordinates, ElementMapSplitsTheGradientIntoRotationAndStretch) {
  const FemModel fem = SmallBeam();
  const Eigen::MatrixXd basis = RandomBasis(3 * fem.num_vertices(), 3, 5);
  const int e = 7;
  const RsElementMap map =
      MakeRsElementMap(fem.gradient_operators[e], ElementBasis(fem.mesh, e, basis));
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix<double, 9, 1> d = fem.gradient_operators[e] * ElementBasis(fem.mesh, e, basis).col(k);
    const Eigen::Matrix3d gradient = Eigen::Map<const Eigen::Matrix3d>(d.data());
    const Eigen::Matrix3d rebuilt =
        Skew(map.col(k).head<3>()) + StretchMatrix(map.col(k).tail<6>());
    EXPECT_LT((rebuilt - gradient).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RsCoordinates, DeformationGradientDerivativesMatchCentralDifferences) {
  const FemModel fem = SmallBeam();
  const Eigen::MatrixXd basis = RandomBasis(3 * fem.num_vertices(), 4, 9);
  const RsElementMap map =
      MakeRsElementMap(fem.gradient_operators[3], ElementBasis(fem.mesh, 3, basis));
  const Eigen::VectorXd u = 0.4 * RandomBasis(4, 1, 2);
  RsElementJet jet;
  EvaluateRsElement(map, u, Derivatives::kFirstAndSecond, &jet);
  ASSERT_GT((map * u).head<3>().norm(), 0.5);  // a large rotation, not the linear regime
  const auto deformation = [&](const Eigen::VectorXd& x) {
    RsElementJet j;
    EvaluateRsElement(map, x, Derivatives::kNone, &j);
    return Eigen::VectorXd(j.deformation);
  };
  EXPECT_TRUE(testing::CheckJacobian(deformation, jet.first, u, {}, "∂F̃/∂u"));
  // Row c of jet.second is the packed ∂²F̃_c/∂u²; entry (k, l) is ∂/∂u_l of jet.first(c, k),
  // so the stacked check is over (c, k) pairs.
  const int r = 4;
  Eigen::MatrixXd second(9 * r, r);
  for (int c = 0; c < 9; ++c)
    for (int k = 0; k < r; ++k)
      for (int l = 0; l < r; ++l) second(c * r + k, l) = jet.second(c, PackedSymmetricIndex(k, l));
  const auto first = [&](const Eigen::VectorXd& x) {
    RsElementJet j;
    EvaluateRsElement(map, x, Derivatives::kFirst, &j);
    Eigen::VectorXd out(9 * r);
    for (int c = 0; c < 9; ++c) out.segment(c * r, r) = j.first.row(c).transpose();
    return out;
  };
  EXPECT_TRUE(testing::CheckJacobian(first, second, u, {}, "∂²F̃/∂u²"));
}

TEST(RsCoordinates, DeformationGradientIsRotationTimesSymmetricStretch) {
  const FemModel fem = SmallBeam();
  const Eigen::MatrixXd basis = RandomBasis(3 * fem.num_vertices(), 2, 4);
  const RsElementMap map =
      MakeRsElementMap(fem.gradient_operators[0], ElementBasis(fem.mesh, 0, basis));
  const Eigen::Vector2d u(0.7, -0.3);
  RsElementJet jet;
  EvaluateRsElement(map, u, Derivatives::kNone, &jet);
  const Eigen::Matrix3d f = Eigen::Map<const Eigen::Matrix3d>(jet.deformation.data());
  const Eigen::Matrix<double, 9, 1> y = map * u;
  const Eigen::Matrix3d expected =
      RotationFromVector(y.head<3>()) * (Eigen::Matrix3d::Identity() + StretchMatrix(y.tail<6>()));
  EXPECT_LT((f - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(RsCoordinates, StiffnessEqualsTheProjectedLinearStiffness) {
  // Σ V_e (μ|S|² + λ/2 tr S²) with S = sym(G_e Φ u) is the small-strain energy ½ uᵀ Φᵀ K Φ u.
  const FemModel fem = SmallBeam();
  const testing::DenseModes modes = testing::ComputeDenseModes(fem, 5);
  const Eigen::MatrixXd rs = RsStiffness(fem, modes.basis);
  const Eigen::MatrixXd projected = modes.basis.transpose() * fem.stiffness * modes.basis;
  EXPECT_LT((rs - projected).cwiseAbs().maxCoeff(), 1e-9 * projected.cwiseAbs().maxCoeff());
  // With M-orthonormal modes that is diag(λ).
  EXPECT_LT((rs.diagonal() - modes.eigenvalues).cwiseAbs().maxCoeff(),
            1e-8 * modes.eigenvalues.maxCoeff());
}

}  // namespace
}  // namespace deformplan
