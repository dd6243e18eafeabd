#include "core/math/sparse_spd_solver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/fem.h"
#include "test/testing/seeded_random.h"

namespace deformplan {
namespace {

// K + M of a small box: sparse, SPD, FEM-like conditioning.
Eigen::SparseMatrix<double> TestMatrix() {
  const FemModel model = BuildFemModel(MakeBoxTetMesh({3, 2, 2}, {1, 0.5, 0.5}), Material()).value();
  return model.stiffness + 10.0 * model.mass;
}

void ExpectSolvesLikeDenseLu(SparseSpdSolver::Backend backend) {
  const Eigen::SparseMatrix<double> a = TestMatrix();
  SparseSpdSolver solver(backend);
  ASSERT_TRUE(solver.Factor(a).ok());
  std::mt19937 rng(3);
  const Eigen::MatrixXd b = testing_util::RandomUniformMatrix(a.rows(), 4, 1.0, &rng);
  const Eigen::MatrixXd expected = Eigen::MatrixXd(a).partialPivLu().solve(b);
  EXPECT_LT((solver.Solve(b) - expected).norm(), 1e-10 * expected.norm());
}

TEST(SparseSpdSolver, SimplicialLdltMatchesDenseLu) {
  ExpectSolvesLikeDenseLu(SparseSpdSolver::Backend::kSimplicialLdlt);
}

TEST(SparseSpdSolver, CholmodMatchesDenseLu) {
  if (!SparseSpdSolver::HasCholmod()) GTEST_SKIP() << "built without CHOLMOD";
  SparseSpdSolver solver(SparseSpdSolver::Backend::kCholmod);
  ASSERT_TRUE(solver.Factor(TestMatrix()).ok());
  EXPECT_TRUE(solver.uses_cholmod());
  ExpectSolvesLikeDenseLu(SparseSpdSolver::Backend::kCholmod);
}

TEST(SparseSpdSolver, RejectsIndefiniteAndNonSquareMatrices) {
  for (auto backend : {SparseSpdSolver::Backend::kSimplicialLdlt, SparseSpdSolver::Backend::kCholmod}) {
    SparseSpdSolver solver(backend);
    const Eigen::SparseMatrix<double> a = TestMatrix();
    Eigen::SparseMatrix<double> shifted = a;
    // Shift by more than the smallest eigenvalue of a: indefinite.
    for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= 2.0 * Eigen::MatrixXd(a).diagonal().minCoeff();
    EXPECT_THAT(solver.Factor(shifted).message(), ::testing::HasSubstr("not numerically positive definite"));
    EXPECT_THAT(solver.Factor(Eigen::SparseMatrix<double>(3, 4)).message(), ::testing::HasSubstr("3 × 4"));
  }
}

}  // namespace
}  // namespace deformplan
