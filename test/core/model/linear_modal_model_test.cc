#include "core/model/linear_modal_model.h"

#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/math/centre_of_mass.h"
#include "core/math/rotation.h"
#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

// A 3 × 2 × 2-cell box with uneven masses and a random basis: the model's claims must hold for
// any basis, not just M-orthogonal modes.
struct Fixture {
  TetMesh mesh = MakeBoxTetMesh({3, 2, 2}, {1.5, 1.0, 0.8}, {0.4, -0.2, 1.0});
  Eigen::VectorXd masses;
  Eigen::MatrixXd basis;
  Eigen::VectorXd stiffness;

  explicit Fixture(int r) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const int v = mesh.num_vertices();
    masses = Eigen::VectorXd::NullaryExpr(v, [&] { return 1.5 + unit(rng); });
    basis = Eigen::MatrixXd::NullaryExpr(3 * v, r, [&] { return 0.1 * unit(rng); });
    stiffness = Eigen::VectorXd::NullaryExpr(r, [&] { return 50.0 + 40.0 * unit(rng); });
  }
  std::unique_ptr<LinearModalModel> Build(const Eigen::Vector3d& gravity) const {
    LinearModalModelOptions options;
    options.gravity = gravity;
    auto model = LinearModalModel::Create(mesh.rest, masses, basis, stiffness, options);
    CHECK(model.ok()) << model.status().message();
    return std::move(model).value();
  }
};

std::vector<int> AllVertices(const ReducedModel& model) {
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

TEST(LinearModalModel, AtZeroDeformationIsTheRestShapeMovedRigidly) {
  const Fixture f(4);
  const auto model = f.Build(Eigen::Vector3d::Zero());
  const FrameLayout layout = model->layout();
  Eigen::VectorXd p = Eigen::VectorXd::Zero(layout.dof());
  const Eigen::Vector3d c(1.0, -2.0, 0.5), w(0.4, 1.1, -0.7);
  p.segment<3>(layout.c()) = c;
  p.segment<3>(layout.w()) = w;
  VertexEvaluation e;
  model->EvaluateVertices(p, AllVertices(*model), Derivatives::kNone, &e);
  const Eigen::Vector3d com = CentreOfMass(f.mesh.rest, f.masses);
  const Eigen::Matrix3Xd expected =
      (RotationFromVector(w) * (f.mesh.rest.colwise() - com)).colwise() + c;
  EXPECT_LT((e.positions - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(LinearModalModel, CentreOfMassIsTheTranslationForAnyDeformation) {
  const Fixture f(4);
  const auto model = f.Build(Eigen::Vector3d::Zero());
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 3.0);
    VertexEvaluation e;
    model->EvaluateVertices(p, AllVertices(*model), Derivatives::kNone, &e);
    const Eigen::Vector3d c = p.segment<3>(model->layout().c());
    EXPECT_LT((CentreOfMass(e.positions, f.masses) - c).norm(), 1e-13) << "seed " << seed;
  }
}

TEST(LinearModalModel, PotentialIsZeroAtRestAndInvariantUnderRigidMotion) {
  const Fixture f(4);
  const auto model = f.Build(Eigen::Vector3d::Zero());
  const FrameLayout layout = model->layout();
  EXPECT_EQ(model->Potential(Eigen::VectorXd::Zero(layout.dof()), nullptr, nullptr), 0.0);
  Eigen::VectorXd p = testing::RandomConfiguration(*model, 3, 1.0);
  const double reference = model->Potential(p, nullptr, nullptr);
  EXPECT_GT(reference, 0.0);
  p.segment<3>(layout.c()) += Eigen::Vector3d(5, -3, 2);
  p.segment<3>(layout.w()) = Eigen::Vector3d(-2.0, 0.3, 1.0);
  EXPECT_NEAR(model->Potential(p, nullptr, nullptr), reference, 1e-12 * reference);
}

TEST(LinearModalModel, GravityPotentialIsMinusMassTimesGravityDotTranslation) {
  const Fixture f(2);
  const Eigen::Vector3d g(0.5, -1.0, -9.0);
  const auto model = f.Build(g);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(model->dof());
  const Eigen::Vector3d c(0.3, 2.0, -1.0);
  p.segment<3>(model->layout().c()) = c;
  EXPECT_NEAR(model->Potential(p, nullptr, nullptr), -f.masses.sum() * g.dot(c), 1e-12);
}

TEST(LinearModalModel, DerivativesMatchCentralDifferences) {
  const Fixture f(5);
  const auto model = f.Build(Eigen::Vector3d(0.0, 0.0, -9.81));
  const std::vector<int> vertices = {0, 5, 17, model->num_vertices() - 1};
  for (unsigned seed = 10; seed < 14; ++seed) {
    const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 2.0);
    EXPECT_TRUE(testing::CheckReducedModelDerivatives(*model, p, vertices)) << "seed " << seed;
  }
}

TEST(LinearModalModel, RejectsMismatchedInput) {
  const Fixture f(3);
  const LinearModalModelOptions options;
  EXPECT_FALSE(LinearModalModel::Create(f.mesh.rest, f.masses.head(3), f.basis, f.stiffness,
                                        options).ok());
  EXPECT_FALSE(LinearModalModel::Create(f.mesh.rest, f.masses, f.basis, f.stiffness.head(2),
                                        options).ok());
  EXPECT_FALSE(LinearModalModel::Create(f.mesh.rest, -f.masses, f.basis, f.stiffness,
                                        options).ok());
  LinearModalModelOptions bad;
  bad.gravity.x() = std::nan("");
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("gravity"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
