#include "core/fem/fem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

Material TestMaterial() {
  Material material;
  material.youngs_modulus = 2e5;
  material.poisson_ratio = 0.3;
  material.density = 800;
  return material;
}

// x = A X + b at every vertex, flattened xyz-interleaved (3V).
Eigen::VectorXd AffineField(const TetMesh& mesh, const Eigen::Matrix3d& a, const Eigen::Vector3d& b) {
  Eigen::Matrix3Xd x = (a * mesh.rest).colwise() + b;
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

TEST(Material, IsValidNamesTheBadField) {
  std::string why;
  EXPECT_TRUE(Material().IsValid(&why));
  Material m;
  m.youngs_modulus = -1;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("youngs_modulus = -1"));
  m = Material();
  m.poisson_ratio = 0.5;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("poisson_ratio = 0.5"));
  m = Material();
  m.density = 0;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("density = 0"));
  EXPECT_FALSE(m.IsValid(nullptr));
}

TEST(BuildFemModel, BoxVolumeAndMassMatchClosedForm) {
  const Eigen::Vector3d size(0.6, 0.3, 0.9);
  const FemModel model =
      BuildFemModel(MakeBoxTetMesh({3, 2, 4}, size, {0.1, 0.2, -0.3}), TestMaterial()).value();
  const double volume = size.prod();
  EXPECT_NEAR(model.total_volume(), volume, 1e-14);
  EXPECT_NEAR(model.total_mass(), 800 * volume, 1e-11);
  EXPECT_TRUE((model.element_volumes.array() > 0).all());
  // The Freudenthal split cuts every cell into six tets of equal volume.
  EXPECT_NEAR(model.element_volumes.maxCoeff(), model.element_volumes.minCoeff(), 1e-16);
  EXPECT_NEAR(model.element_volumes(0), volume / (6 * 24), 1e-16);
  ASSERT_EQ(model.mass.rows(), 3 * model.num_vertices());
  EXPECT_EQ(model.mass.nonZeros(), 3 * model.num_vertices());
  for (int v = 0; v < model.num_vertices(); ++v)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(model.mass.coeff(3 * v + i, 3 * v + i), model.vertex_masses(v));
}

TEST(BuildFemModel, GradientOperatorReproducesAffineDeformationGradient) {
  const TetMesh mesh = MakeBoxTetMesh({2, 2, 2}, {1.0, 0.7, 0.4});
  const FemModel model = BuildFemModel(mesh, TestMaterial()).value();
  Eigen::Matrix3d a;
  a << 1.2, 0.1, -0.3, 0.05, 0.9, 0.2, -0.4, 0.3, 1.1;
  const Eigen::Vector3d b(0.3, -0.2, 0.5);
  const Eigen::VectorXd x = AffineField(mesh, a, b);
  for (int t = 0; t < model.num_tets(); ++t) {
    const Eigen::Matrix<double, 9, 1> vec_f = model.gradient_operators[t] * GatherElement(mesh, t, x);
    EXPECT_TRUE(Eigen::Map<const Eigen::Matrix3d>(vec_f.data()).isApprox(a, 1e-12)) << "tet " << t;
  }
}

TEST(BuildFemModel, StiffnessAnnihilatesRigidMotions) {
  const TetMesh mesh = MakeBoxTetMesh({3, 2, 2}, {0.9, 0.5, 0.4}, {0.2, 0.1, -0.1});
  const FemModel model = BuildFemModel(mesh, TestMaterial()).value();
  const double scale = model.stiffness.cwiseAbs().sum() / model.stiffness.nonZeros();
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(axis) = 1;
    // Translation and the infinitesimal rotation X ↦ d × X.
    const Eigen::VectorXd translation = AffineField(mesh, Eigen::Matrix3d::Zero(), d);
    Eigen::Matrix3d cross;
    cross << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
    const Eigen::VectorXd rotation = AffineField(mesh, cross, Eigen::Vector3d::Zero());
    EXPECT_LT((model.stiffness * translation).norm(), 1e-12 * scale * translation.norm());
    EXPECT_LT((model.stiffness * rotation).norm(), 1e-12 * scale * rotation.norm());
  }
}

TEST(BuildFemModel, StiffnessIsSymmetricPositiveSemidefiniteWithSixZeroModes) {
  const FemModel model = BuildFemModel(MakeBoxTetMesh({2, 2, 1}, {1, 1, 0.5}), TestMaterial()).value();
  const Eigen::MatrixXd k(model.stiffness);
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
  const double tolerance = 1e-10 * eigenvalues.maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(eigenvalues(i)), tolerance) << i;
  EXPECT_GT(eigenvalues(6), 1e3 * tolerance);
}

TEST(BuildFemModel, StrainEnergyOfAffineDisplacementMatchesClosedForm) {
  const Eigen::Vector3d size(0.8, 0.6, 0.5);
  const TetMesh mesh = MakeBoxTetMesh({2, 3, 2}, size);
  const Material material = TestMaterial();
  const FemModel model = BuildFemModel(mesh, material).value();
  Eigen::Matrix3d h;
  h << 0.01, 0.003, -0.002, 0.001, -0.02, 0.004, 0.005, -0.001, 0.015;
  const Eigen::VectorXd u = AffineField(mesh, h, Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::Matrix3d strain = 0.5 * (h + h.transpose());
  const double density = material.mu() * strain.squaredNorm() +
                         0.5 * material.lambda() * strain.trace() * strain.trace();
  EXPECT_NEAR(0.5 * u.dot(model.stiffness * u), size.prod() * density, 1e-12 * size.prod() * density);
}

TEST(BuildFemModel, RejectsInvertedElementNamingItsIndexAndVolume) {
  TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {2, 1, 1});
  std::swap(mesh.tets(1, 7), mesh.tets(2, 7));
  const StatusOr<FemModel> model = BuildFemModel(mesh, Material());
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("tet 7 is inverted"));
  EXPECT_THAT(model.status().message(), HasSubstr("volume -0.166667"));
}

TEST(BuildFemModel, RejectsDegenerateElement) {
  TetMesh mesh = MakeBoxTetMesh({1, 1, 1}, {1, 1, 1});
  mesh.tets(3, 2) = mesh.tets(0, 2);  // two coincident corners: zero volume
  const StatusOr<FemModel> model = BuildFemModel(mesh, Material());
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("tet 2 is degenerate"));
}

TEST(BuildFemModel, RejectsBadIndexAndBadMaterial) {
  TetMesh mesh = MakeBoxTetMesh({1, 1, 1}, {1, 1, 1});
  Material material;
  material.density = -5;
  EXPECT_THAT(BuildFemModel(mesh, material).status().message(), HasSubstr("density = -5"));
  mesh.tets(1, 4) = 99;
  EXPECT_THAT(BuildFemModel(mesh, Material()).status().message(), HasSubstr("mesh.tets(1, 4) = 99"));
}

}  // namespace
}  // namespace deformplan
