#include "core/model/frame_cache.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/cached_reduced_model.h"
#include "core/model/rs_model.h"
#include "test/testing/dense_modes.h"
#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

class FrameCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto fem = BuildFemModel(MakeBoxTetMesh({3, 1, 1}, {1.5, 0.5, 0.5}), Material());
    ASSERT_TRUE(fem.ok());
    const testing::DenseModes modes = testing::ComputeDenseModes(fem.value(), 8);
    const Eigen::MatrixXd basis = 20.0 * modes.basis.leftCols(3);
    auto model = RsModel::CreateExact(fem.value(), basis, RsModelOptions());
    ASSERT_TRUE(model.ok());
    model_ = std::move(model).value();
    // The fast path memoizes its subspace jet per thread: the cache must still match it.
    std::vector<int> elements;
    for (int e = 0; e < fem.value().num_tets(); e += 2) elements.push_back(e);
    auto fast = RsModel::CreateFast(fem.value(), basis, modes.basis, elements,
                                    Eigen::VectorXd::Constant(elements.size(), 2.0),
                                    RsModelOptions());
    ASSERT_TRUE(fast.ok()) << fast.status().message();
    fast_ = std::move(fast).value();
    trajectory_.resize(model_->dof(), 6);
    for (int i = 0; i < trajectory_.cols(); ++i)
      trajectory_.col(i) = testing::RandomConfiguration(*model_, 100 + i, 0.5, 2.0, 6.0);
    for (int i = 0; i < trajectory_.cols(); ++i) columns_.push_back(trajectory_.col(i).data());
    // Every frame: vertices at each order and the potential with its Hessian; frame 2 only
    // positions and no potential.
    requests_.resize(trajectory_.cols());
    for (int i = 0; i < trajectory_.cols(); ++i) {
      if (i == 2) {
        requests_[i].Need({1, 4}, Derivatives::kNone);
        continue;
      }
      requests_[i].Need({14, 3}, Derivatives::kFirstAndSecond);
      requests_[i].Need({0, 9, 3}, Derivatives::kFirst);  // 3 stays at second order.
      requests_[i].Need(7, Derivatives::kNone);
      requests_[i].NeedPotential(Derivatives::kFirstAndSecond);
    }
  }

  // The cache's answer for (p, vertices, order) must be the model's, bit for bit.
  void ExpectCachedEqualsDirect(const FrameCache& cache, const Eigen::VectorXd& p,
                                const std::vector<int>& vertices, Derivatives order) {
    VertexEvaluation cached, direct;
    ASSERT_TRUE(cache.EvaluateVertices(p, vertices, order, &cached));
    cache.model().EvaluateVertices(p, vertices, order, &direct);
    EXPECT_EQ(cached.positions, direct.positions);
    ASSERT_EQ(cached.jacobians.size(), direct.jacobians.size());
    ASSERT_EQ(cached.hessians.size(), direct.hessians.size());
    for (size_t k = 0; k < direct.jacobians.size(); ++k)
      EXPECT_EQ(cached.jacobians[k], direct.jacobians[k]) << "vertex " << vertices[k];
    for (size_t k = 0; k < direct.hessians.size(); ++k)
      EXPECT_EQ(cached.hessians[k], direct.hessians[k]) << "vertex " << vertices[k];
  }

  std::unique_ptr<RsModel> model_, fast_;
  Eigen::MatrixXd trajectory_;  // n × F
  std::vector<const double*> columns_;
  std::vector<FrameRequest> requests_;
};

TEST_F(FrameCacheTest, AnswersEqualTheModelAtEveryCachedOrder) {
  for (const RsModel* model : {model_.get(), fast_.get()}) {
    FrameCache cache(*model);
    cache.Update(columns_, requests_);
    ASSERT_EQ(cache.num_frames(), trajectory_.cols());
    for (int i : {0, 1, 5}) {
      const Eigen::VectorXd p = trajectory_.col(i);
      ExpectCachedEqualsDirect(cache, p, {3, 14}, Derivatives::kFirstAndSecond);
      ExpectCachedEqualsDirect(cache, p, {9, 14, 0, 3}, Derivatives::kFirst);
      ExpectCachedEqualsDirect(cache, p, {7, 3, 9}, Derivatives::kNone);
      Eigen::VectorXd gradient, direct_gradient;
      Eigen::MatrixXd hessian, direct_hessian;
      double potential = 0;
      ASSERT_TRUE(cache.Potential(p, &potential, &gradient, &hessian));
      EXPECT_EQ(potential, model->Potential(p, &direct_gradient, &direct_hessian));
      EXPECT_EQ(gradient, direct_gradient);
      EXPECT_EQ(hessian, direct_hessian);
    }
    ExpectCachedEqualsDirect(cache, trajectory_.col(2), {4, 1}, Derivatives::kNone);
    EXPECT_EQ(cache.misses(), 0);
    EXPECT_GT(cache.hits(), 0);
  }
}

TEST_F(FrameCacheTest, RefusesWhatItDoesNotHold) {
  FrameCache cache(*model_);
  cache.Update(columns_, requests_);
  VertexEvaluation out;
  double potential = 0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  const Eigen::VectorXd p = trajectory_.col(1);
  EXPECT_FALSE(cache.EvaluateVertices(p, {0}, Derivatives::kFirstAndSecond, &out));  // Order.
  EXPECT_FALSE(cache.EvaluateVertices(p, {14, 5}, Derivatives::kNone, &out));  // Vertex 5.
  Eigen::VectorXd moved = p;
  moved[0] = std::nextafter(moved[0], 1e9);  // One ulp off: not the cached frame.
  EXPECT_FALSE(cache.EvaluateVertices(moved, {14}, Derivatives::kNone, &out));
  EXPECT_FALSE(cache.Potential(moved, &potential, nullptr, nullptr));
  EXPECT_FALSE(cache.Potential(trajectory_.col(2), &potential, nullptr, nullptr));
  EXPECT_EQ(cache.misses(), 5);
  EXPECT_EQ(cache.hits(), 0);
  // A lower-order request of the potential is served from the higher-order entry.
  EXPECT_TRUE(cache.Potential(p, &potential, &gradient, nullptr));
  EXPECT_EQ(potential, model_->Potential(p, nullptr, nullptr));
}

TEST_F(FrameCacheTest, HoldsTracksTheConfigurationsByValue) {
  FrameCache cache(*model_);
  EXPECT_FALSE(cache.Holds(columns_));
  cache.Update(columns_, requests_);
  EXPECT_TRUE(cache.Holds(columns_));
  const Eigen::MatrixXd copy = trajectory_;  // Other addresses, same values.
  std::vector<const double*> copies;
  for (int i = 0; i < copy.cols(); ++i) copies.push_back(copy.col(i).data());
  EXPECT_TRUE(cache.Holds(copies));
  trajectory_(0, 3) += 1e-12;
  EXPECT_FALSE(cache.Holds(columns_));
}

TEST_F(FrameCacheTest, UpdateAtNewPointsKeepsTheRequestsAndForgetsTheOldPoints) {
  FrameCache cache(*fast_);
  cache.Update(columns_, requests_);
  const Eigen::VectorXd old_point = trajectory_.col(1);
  // Interleaved lookups of two frames: each must come from its own frame.
  ExpectCachedEqualsDirect(cache, trajectory_.col(1), {9, 0}, Derivatives::kFirst);
  ExpectCachedEqualsDirect(cache, trajectory_.col(4), {14}, Derivatives::kFirstAndSecond);
  ExpectCachedEqualsDirect(cache, trajectory_.col(1), {3}, Derivatives::kFirstAndSecond);
  const int64_t misses = cache.misses();
  // New points, the layout of the last requests (the solver's case).
  Eigen::MatrixXd moved = trajectory_;
  moved.row(0).array() += 0.01;
  std::vector<const double*> columns;
  for (int i = 0; i < moved.cols(); ++i) columns.push_back(moved.col(i).data());
  cache.Update(columns);
  EXPECT_TRUE(cache.Holds(columns));
  for (int i : {1, 4}) {
    const Eigen::VectorXd p = moved.col(i);
    ExpectCachedEqualsDirect(cache, p, {3, 14}, Derivatives::kFirstAndSecond);
    ExpectCachedEqualsDirect(cache, p, {9, 0}, Derivatives::kFirst);
  }
  EXPECT_EQ(cache.misses(), misses);
  VertexEvaluation out;
  EXPECT_FALSE(cache.EvaluateVertices(old_point, {9}, Derivatives::kNone, &out));
  ExpectCachedEqualsDirect(cache, moved.col(2), {4, 1}, Derivatives::kNone);  // Frame 2's request.
}

TEST(FrameRequest, NeedKeepsTheHighestOrderAndOneOrderLowerDropsOne) {
  FrameRequest request;
  request.Need(4, Derivatives::kFirstAndSecond);
  request.Need(4, Derivatives::kNone);
  request.Need({2, 4}, Derivatives::kFirst);
  request.NeedPotential(Derivatives::kFirst);
  request.NeedPotential(Derivatives::kNone);
  EXPECT_EQ(request.vertices.at(4), Derivatives::kFirstAndSecond);
  EXPECT_EQ(request.vertices.at(2), Derivatives::kFirst);
  EXPECT_EQ(*request.potential, Derivatives::kFirst);
  const FrameRequest lower = OneOrderLower(request);
  EXPECT_EQ(lower.vertices.at(4), Derivatives::kFirst);
  EXPECT_EQ(lower.vertices.at(2), Derivatives::kNone);
  EXPECT_EQ(*lower.potential, Derivatives::kNone);
  EXPECT_FALSE(OneOrderLower(FrameRequest()).potential.has_value());
}

TEST_F(FrameCacheTest, CachedReducedModelFallsThroughToTheModel) {
  FrameCache cache(*model_);
  cache.Update(columns_, requests_);
  const CachedReducedModel cached(cache);
  EXPECT_EQ(cached.dof(), model_->dof());
  EXPECT_EQ(cached.num_vertices(), model_->num_vertices());
  EXPECT_EQ(cached.total_mass(), model_->total_mass());
  // One hit, one miss (vertex 5 is not cached): both equal the model's answer.
  for (const std::vector<int>& vertices : {std::vector<int>{3, 14}, std::vector<int>{5, 3}}) {
    VertexEvaluation through, direct;
    cached.EvaluateVertices(trajectory_.col(0), vertices, Derivatives::kFirstAndSecond, &through);
    model_->EvaluateVertices(trajectory_.col(0), vertices, Derivatives::kFirstAndSecond, &direct);
    EXPECT_EQ(through.positions, direct.positions);
    for (size_t k = 0; k < vertices.size(); ++k) EXPECT_EQ(through.hessians[k], direct.hessians[k]);
  }
  Eigen::VectorXd gradient, direct_gradient;
  EXPECT_EQ(cached.Potential(trajectory_.col(2), &gradient, nullptr),  // Miss: not cached.
            model_->Potential(trajectory_.col(2), &direct_gradient, nullptr));
  EXPECT_EQ(gradient, direct_gradient);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 2);
}

}  // namespace
}  // namespace deformplan
