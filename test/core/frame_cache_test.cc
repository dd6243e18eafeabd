#include "core/frame_cache.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/box_tet_mesh.h"
#include "core/rs_model.h"
#include "test/testing/dense_modes.h"
#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

class FrameCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto fem = BuildFemModel(MakeBoxTetMesh({3, 1, 1}, {1.5, 0.5, 0.5}), Material());
    ASSERT_TRUE(fem.ok());
    const testing::DenseModes modes = testing::ComputeDenseModes(fem.value(), 3);
    auto model = RsModel::CreateExact(fem.value(), 20.0 * modes.basis, RsModelOptions());
    ASSERT_TRUE(model.ok());
    model_ = std::move(model).value();
    trajectory_.resize(model_->dof(), 12);
    for (int i = 0; i < trajectory_.cols(); ++i)
      trajectory_.col(i) = testing::RandomConfiguration(*model_, 100 + i, 0.5, 2.0, 6.0);
  }

  std::unique_ptr<RsModel> model_;
  Eigen::MatrixXd trajectory_;  // n × F
};

TEST_F(FrameCacheTest, EveryFrameMatchesADirectEvaluation) {
  FrameCache cache(*model_, FrameCacheOptions());
  const std::vector<int> vertices = {14, 3, 0, 9};
  cache.SetVertices(vertices);
  cache.Update(trajectory_);
  ASSERT_EQ(cache.num_frames(), trajectory_.cols());
  EXPECT_EQ(cache.Slot(3), 1);
  EXPECT_EQ(cache.Slot(5), -1);
  for (int i = 0; i < cache.num_frames(); ++i) {
    const Eigen::VectorXd p = trajectory_.col(i);
    VertexEvaluation direct;
    model_->EvaluateVertices(p, vertices, Derivatives::kFirstAndSecond, &direct);
    const FrameEvaluation& frame = cache.frame(i);
    EXPECT_EQ(frame.vertices.positions, direct.positions) << "frame " << i;
    for (size_t k = 0; k < vertices.size(); ++k) {
      EXPECT_EQ(frame.vertices.jacobians[k], direct.jacobians[k]);
      EXPECT_EQ(frame.vertices.hessians[k], direct.hessians[k]);
    }
    Eigen::VectorXd gradient;
    Eigen::MatrixXd hessian;
    EXPECT_EQ(frame.potential, model_->Potential(p, &gradient, &hessian));
    EXPECT_EQ(frame.potential_gradient, gradient);
    EXPECT_EQ(frame.potential_hessian, hessian);
  }
}

TEST_F(FrameCacheTest, VertexSetAndDerivativeLevelFollowTheOptions) {
  FrameCacheOptions options;
  options.derivatives = Derivatives::kFirst;
  options.cache_potential = false;
  FrameCache cache(*model_, options);
  cache.SetVertices({2, 5});
  cache.Update(trajectory_);
  EXPECT_EQ(cache.frame(0).vertices.jacobians.size(), 2u);
  EXPECT_TRUE(cache.frame(0).vertices.hessians.empty());
  EXPECT_EQ(cache.frame(0).potential_gradient.size(), 0);
  // A new contact set: old slots are released, the next update evaluates the new set.
  cache.SetVertices({5, 7, 1});
  EXPECT_EQ(cache.Slot(2), -1);
  EXPECT_EQ(cache.Slot(5), 0);
  std::vector<const double*> frames = {trajectory_.col(4).data(), trajectory_.col(1).data()};
  cache.Update(frames);
  ASSERT_EQ(cache.num_frames(), 2);
  VertexEvaluation direct;
  model_->EvaluateVertices(trajectory_.col(1), {5, 7, 1}, Derivatives::kNone, &direct);
  EXPECT_EQ(cache.frame(1).vertices.positions, direct.positions);
}

}  // namespace
}  // namespace deformplan
