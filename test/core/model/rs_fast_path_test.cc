#include "core/model/rs_fast_path.h"

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <numeric>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/cubature/cubature.h"
#include "core/cubature/rs_cubature.h"
#include "test/testing/dense_modes.h"

namespace deformplan {
namespace {

std::unique_ptr<RsFastPath> MakePath(const FemModel& fem, const Eigen::MatrixXd& rs_basis,
                                     const Eigen::MatrixXd& subspace,
                                     const std::vector<int>& elements,
                                     const Eigen::VectorXd& weights) {
  auto path = RsFastPath::Create(fem, rs_basis, subspace, elements, weights);
  CHECK(path.ok()) << path.status().message();
  return std::move(path).value();
}

TEST(RsFastPath, ElementContributionsSumToTheSubspaceRightHandSide) {
  // With every element at weight 1 the fast path's z solves (UᵀLU) z = Σ_e g_e; a path that
  // keeps each element twice as heavy must give exactly twice z (the sum is linear in w).
  auto fem = BuildFemModel(MakeBoxTetMesh({3, 1, 1}, {1.5, 0.5, 0.5}), Material());
  ASSERT_TRUE(fem.ok());
  const testing::DenseModes modes = testing::ComputeDenseModes(fem.value(), 8);
  const Eigen::MatrixXd rs_basis = 10.0 * modes.basis.leftCols(3);
  const auto full = MakePath(fem.value(), rs_basis, modes.basis, {}, {});
  std::vector<int> all(fem.value().num_tets());
  std::iota(all.begin(), all.end(), 0);
  const auto doubled =
      MakePath(fem.value(), rs_basis, modes.basis, all, Eigen::VectorXd::Constant(all.size(), 2.0));
  const Eigen::Vector3d u(0.4, -0.3, 0.2);
  SubspaceJet a, b;
  full->EvaluateSubspaceCoordinates(u, Derivatives::kNone, &a);
  doubled->EvaluateSubspaceCoordinates(u, Derivatives::kNone, &b);
  EXPECT_LT((b.z - 2.0 * a.z).cwiseAbs().maxCoeff(), 1e-12 * a.z.cwiseAbs().maxCoeff());
  Eigen::MatrixXd contributions;
  full->ElementContributions(u, &contributions);
  EXPECT_EQ(contributions.rows(), 8);
  EXPECT_EQ(contributions.cols(), fem.value().num_tets());
  EXPECT_GT(contributions.cwiseAbs().maxCoeff(), 0.0);
}

TEST(RsFastPath, TrainedElementCubatureReproducesTheFullSumOnHeldOutPoses) {
  auto fem_or = BuildFemModel(MakeBoxTetMesh({8, 2, 2}, {4.0, 0.5, 0.5}), Material());
  ASSERT_TRUE(fem_or.ok());
  const FemModel& fem = fem_or.value();
  constexpr int kModes = 5, kSubspace = 20;
  const testing::DenseModes modes = testing::ComputeDenseModes(fem, kSubspace);
  const Eigen::MatrixXd rs_basis = modes.basis.leftCols(kModes);
  const auto full = MakePath(fem, rs_basis, modes.basis, {}, {});

  // Poses whose softest mode displaces the 4 m beam by up to about 0.5 m (one σ).
  const Eigen::VectorXd frequencies = modes.eigenvalues.head(kModes).cwiseSqrt();
  const double scale = 0.5 / rs_basis.col(0).cwiseAbs().maxCoeff();
  auto train_poses = SampleModalCoordinates(frequencies, scale, 40, 3);
  auto test_poses = SampleModalCoordinates(frequencies, scale, 10, 4);
  ASSERT_TRUE(train_poses.ok() && test_poses.ok());
  const ReconstructionCubatureSamples training(*full, train_poses.value());
  const ReconstructionCubatureSamples heldout(*full, test_poses.value());
  CubatureOptions options;
  options.tolerance = 1e-2;
  auto cubature = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(cubature.ok()) << cubature.status().message();
  const CubatureResult& result = cubature.value();
  ASSERT_TRUE(result.reached_tolerance);

  const auto reduced = MakePath(fem, rs_basis, modes.basis, result.indices, result.weights);
  std::vector<int> vertices(fem.num_vertices());
  std::iota(vertices.begin(), vertices.end(), 0);
  double worst = 0.0;
  for (int s = 0; s < test_poses.value().cols(); ++s) {
    const Eigen::VectorXd u = test_poses.value().col(s);
    BodyShape exact, approximate, rest;
    full->EvaluateShape(u, vertices, Derivatives::kNone, &exact);
    full->EvaluateShape(Eigen::VectorXd::Zero(kModes), vertices, Derivatives::kNone, &rest);
    reduced->EvaluateShape(u, vertices, Derivatives::kNone, &approximate);
    const double deformation = (exact.positions - rest.positions).colwise().norm().maxCoeff();
    worst = std::max(
        worst, (approximate.positions - exact.positions).colwise().norm().maxCoeff() / deformation);
  }
  std::cout << "RS reconstruction cubature: " << result.indices.size() << " of " << fem.num_tets()
            << " elements (" << 100.0 * result.fraction << " %), held-out sum error "
            << result.heldout_error << ", worst held-out vertex error " << 100.0 * worst
            << " % of the largest displacement\n";
  ::testing::Test::RecordProperty("cubature_elements", static_cast<int>(result.indices.size()));
  ::testing::Test::RecordProperty("cubature_vertex_error", std::to_string(worst));
  EXPECT_LT(result.fraction, 0.5);
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace deformplan
