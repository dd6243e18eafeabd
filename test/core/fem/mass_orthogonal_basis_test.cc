#include "core/fem/mass_orthogonal_basis.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"
#include "test/testing/seeded_random.h"

namespace deformplan {
namespace {

FemModel TestModel() {
  return BuildFemModel(MakeBoxTetMesh({3, 2, 2}, {0.9, 0.4, 0.5}, {1, 2, 3}), Material()).value();
}

TEST(RigidModes, AreMassOrthonormalAndInTheStiffnessNullSpace) {
  const FemModel model = TestModel();
  const Eigen::MatrixXd rigid = RigidModes(model);
  ASSERT_EQ(rigid.cols(), 6);
  EXPECT_LT((rigid.transpose() * model.mass * rigid - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
  const double k_norm = Eigen::MatrixXd(model.stiffness).norm();
  EXPECT_LT((model.stiffness * rigid).norm(), 1e-12 * k_norm * rigid.norm());
  // Rank 6 of K's null space: adding them to any M-orthonormal set of rigid fields is dependent.
  Eigen::MatrixXd translation_x = Eigen::MatrixXd::Zero(rigid.rows(), 1);
  for (int v = 0; v < model.num_vertices(); ++v) translation_x(3 * v) = 1;
  Eigen::MatrixXd extended(rigid.rows(), 7);
  extended << rigid, translation_x;
  EXPECT_EQ(MassGramSchmidt(model.mass, extended, 1e-8).cols(), 6);
}

TEST(MassGramSchmidt, OrthonormalizesDropsDependentColumnsAndKeepsLeadingOnes) {
  const FemModel model = TestModel();
  std::mt19937 rng(11);
  Eigen::MatrixXd vectors =
      testing_util::RandomUniformMatrix(3 * model.num_vertices(), 5, 1.0, &rng);
  vectors.col(3) = 2.0 * vectors.col(0) - vectors.col(2);  // dependent
  const Eigen::MatrixXd basis = MassGramSchmidt(model.mass, vectors, 1e-8);
  ASSERT_EQ(basis.cols(), 4);
  EXPECT_LT((basis.transpose() * model.mass * basis - Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-12);
  // The span of the kept columns contains every input column.
  const Eigen::MatrixXd coefficients = basis.transpose() * model.mass * vectors;
  EXPECT_LT((basis * coefficients - vectors).norm(), 1e-10 * vectors.norm());
  // Already orthonormal columns come back unchanged.
  EXPECT_LT((MassGramSchmidt(model.mass, basis, 1e-8) - basis).norm(), 1e-12 * basis.norm());
}

TEST(ProjectOutRigidModes, LeavesNoRigidComponent) {
  const FemModel model = TestModel();
  const Eigen::MatrixXd rigid = RigidModes(model);
  std::mt19937 rng(12);
  Eigen::MatrixXd vectors =
      testing_util::RandomUniformMatrix(3 * model.num_vertices(), 3, 1.0, &rng);
  const Eigen::MatrixXd original = vectors;
  ProjectOutRigidModes(model.mass, rigid, &vectors);
  EXPECT_LT((rigid.transpose() * model.mass * vectors).norm(), 1e-12 * vectors.norm());
  // Only a rigid field was removed: K sees no difference.
  EXPECT_LT((model.stiffness * (vectors - original)).norm(), 1e-10 * (model.stiffness * original).norm());
}

}  // namespace
}  // namespace deformplan
