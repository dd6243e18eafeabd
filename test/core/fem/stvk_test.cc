#include "core/fem/stvk.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"
#include "test/testing/seeded_random.h"

namespace deformplan {
namespace {

Material TestMaterial() {
  Material material;
  material.youngs_modulus = 3e5;
  material.poisson_ratio = 0.35;
  material.density = 1100;
  return material;
}

FemModel TestModel() {
  return BuildFemModel(MakeBoxTetMesh({3, 2, 2}, {0.6, 0.4, 0.3}, {0.1, -0.2, 0.05}), TestMaterial()).value();
}

// A seeded random displacement of magnitude ~scale, large enough to be clearly nonlinear.
Eigen::VectorXd RandomDisplacement(const FemModel& model, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  return testing_util::RandomVector(3 * model.num_vertices(), scale, &rng);
}

Eigen::Matrix3d RandomMatrix(unsigned seed) {
  std::mt19937 rng(seed);
  return testing_util::RandomUniformMatrix(3, 3, 1.0, &rng);
}

constexpr double kStep = 1e-6;

TEST(Stvk, StressDifferentialMatchesCentralDifferences) {
  const Material material = TestMaterial();
  const Eigen::Matrix3d f = Eigen::Matrix3d::Identity() + 0.3 * RandomMatrix(1);
  const Eigen::Matrix3d df = RandomMatrix(2);
  const Eigen::Matrix3d numeric =
      (StvkStress(material, f + kStep * df) - StvkStress(material, f - kStep * df)) / (2 * kStep);
  const Eigen::Matrix3d analytic = StvkStressDifferential(material, f, df);
  EXPECT_LT((analytic - numeric).norm(), 1e-7 * analytic.norm());
}

TEST(Stvk, RestStressSecondDifferentialMatchesCentralDifferences) {
  const Material material = TestMaterial();
  const Eigen::Matrix3d a = RandomMatrix(3), b = RandomMatrix(4);
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d numeric = (StvkStressDifferential(material, identity + kStep * a, b) -
                                   StvkStressDifferential(material, identity - kStep * a, b)) /
                                  (2 * kStep);
  const Eigen::Matrix3d analytic = StvkRestStressSecondDifferential(material, a, b);
  EXPECT_LT((analytic - numeric).norm(), 1e-7 * analytic.norm());
  EXPECT_LT((analytic - StvkRestStressSecondDifferential(material, b, a)).norm(), 1e-12 * analytic.norm());
}

TEST(Stvk, InternalForceIsTheEnergyGradient) {
  const FemModel model = TestModel();
  const Eigen::VectorXd u = RandomDisplacement(model, 0.05, 5);
  const Eigen::VectorXd force = StvkInternalForce(model, u);
  Eigen::VectorXd numeric(force.size());
  for (int k = 0; k < u.size(); ++k) {
    Eigen::VectorXd plus = u, minus = u;
    plus(k) += kStep;
    minus(k) -= kStep;
    numeric(k) = (StvkEnergy(model, plus) - StvkEnergy(model, minus)) / (2 * kStep);
  }
  EXPECT_LT((force - numeric).norm(), 1e-6 * force.norm());
}

TEST(Stvk, TangentStiffnessIsTheForceJacobian) {
  const FemModel model = TestModel();
  const Eigen::VectorXd u = RandomDisplacement(model, 0.05, 6);
  const Eigen::MatrixXd tangent(StvkTangentStiffness(model, u));
  Eigen::MatrixXd numeric(tangent.rows(), tangent.cols());
  for (int k = 0; k < u.size(); ++k) {
    Eigen::VectorXd plus = u, minus = u;
    plus(k) += kStep;
    minus(k) -= kStep;
    numeric.col(k) = (StvkInternalForce(model, plus) - StvkInternalForce(model, minus)) / (2 * kStep);
  }
  EXPECT_LT((tangent - numeric).norm(), 1e-7 * tangent.norm());
  EXPECT_LT((tangent - tangent.transpose()).norm(), 1e-12 * tangent.norm());
}

TEST(Stvk, TangentAtRestIsTheLinearStiffness) {
  const FemModel model = TestModel();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3 * model.num_vertices());
  const Eigen::MatrixXd tangent(StvkTangentStiffness(model, zero));
  const Eigen::MatrixXd linear(model.stiffness);
  EXPECT_LT((tangent - linear).norm(), 1e-12 * linear.norm());
  EXPECT_EQ(StvkInternalForce(model, zero).norm(), 0.0);
}

TEST(Stvk, RestHessianContractionIsTheTangentDerivative) {
  const FemModel model = TestModel();
  const Eigen::VectorXd a = RandomDisplacement(model, 1.0, 7), b = RandomDisplacement(model, 1.0, 8);
  const Eigen::VectorXd numeric =
      (StvkTangentStiffness(model, kStep * a) * b - StvkTangentStiffness(model, -kStep * a) * b) / (2 * kStep);
  const Eigen::VectorXd analytic = StvkRestHessianContraction(model, a, b);
  EXPECT_LT((analytic - numeric).norm(), 1e-7 * analytic.norm());
  EXPECT_LT((analytic - StvkRestHessianContraction(model, b, a)).norm(), 1e-12 * analytic.norm());
}

TEST(Stvk, LargeRigidRotationIsStressFree) {
  const FemModel model = TestModel();
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  Eigen::Matrix3Xd moved = (rotation * model.mesh.rest).colwise() + Eigen::Vector3d(0.4, 0.1, -0.3);
  moved -= model.mesh.rest;
  const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(moved.data(), moved.size());
  EXPECT_LT(StvkEnergy(model, u), 1e-20);
  EXPECT_LT(StvkInternalForce(model, u).norm(), 1e-9);
}

TEST(Stvk, UniaxialStretchEnergyMatchesClosedForm) {
  const FemModel model = TestModel();
  const double stretch = 1.3;  // x ↦ 1.3 x: E = diag((1.3² − 1)/2, 0, 0).
  Eigen::Matrix3Xd moved = model.mesh.rest;
  moved.row(0) *= stretch;
  moved -= model.mesh.rest;
  const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(moved.data(), moved.size());
  const double e = 0.5 * (stretch * stretch - 1);
  const Material& material = model.material;
  const double density = material.mu() * e * e + 0.5 * material.lambda() * e * e;
  EXPECT_NEAR(StvkEnergy(model, u), model.total_volume() * density, 1e-12 * model.total_volume() * density);
}

}  // namespace
}  // namespace deformplan
