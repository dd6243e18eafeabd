// PlanObjective with the frame cache against the direct path (every residual evaluating the
// model itself): the same residuals and Jacobians bit for bit, and the same LM steps.
#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include <ceres/crs_matrix.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "solvers/levenberg_marquardt.h"
#include "solvers/plan_objective.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

// A 12-vertex box standing on the ground, wobbling over 8 frames: some bottom vertices
// penetrate (collision and C_ENV non-zero), each frame's two lowest vertices carry forces.
class PlanObjectiveCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    plan_.model = model_.get();
    plan_.environment = &ground_;
    plan_.contact_candidates = testing_util::AllVertices(*model_);
    plan_.num_frames = 8;
    plan_.time_step = 0.05;
    plan_.friction = 0.7;
    plan_.gravity = Eigen::Vector3d(0, 0, -9.81);
    plan_.contact_set = {0.01, 0.01};
    plan_.weights.self_collision = 1.0;
    const double bottom = model_->centred_rest().row(2).minCoeff();
    plan_.initial = testing_util::RigidPose(*model_, {0, 0, -bottom}, Eigen::Vector3d::Zero());
    plan_.eom.kinetic_vertices = {0, 3, 5, 8, 11};
    plan_.eom.kinetic_weights = Eigen::VectorXd::LinSpaced(5, 1.0, 3.0);
    plan_.eom.force_scale = model_->total_mass() * 9.81;
    plan_.weights.env = 1.0;
    plan_.weights.shuffle = 1.0;
    plan_.weights.collision = 10.0;
    plan_.collision_margin = 0.01;
    plan_.touch_distance = 0.01;
    plan_.dmp.num_outputs = model_->num_modes();
    plan_.task.com_target = ComTargetTerm{Eigen::Vector3d(0.05, 0, 0.1), plan_.num_frames, 10.0};
    plan_.task.clearance = ClearanceTerm{0.05, {3, 4}, 2.0};

    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    frames_ = plan_.initial.replicate(1, plan_.num_frames + 1);
    for (int i = 1; i <= plan_.num_frames; ++i)
      for (int k = 0; k < model_->dof(); ++k) frames_(k, i) += 0.01 * unit(rng);
    state_.dmp_targets = Eigen::MatrixXd::NullaryExpr(model_->num_modes(), plan_.num_frames,
                                                      [&] { return unit(rng); });
    state_.contacts.resize(plan_.num_frames);
    state_.forces.assign(plan_.num_frames, Eigen::Matrix3Xd::Zero(3, model_->num_vertices()));
    for (int i = 0; i < plan_.num_frames; ++i) {
      VertexEvaluation eval;
      model_->EvaluateVertices(frames_.col(i + 1), plan_.contact_candidates, Derivatives::kNone,
                               &eval);
      std::vector<int> order = plan_.contact_candidates;
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return eval.positions(2, a) < eval.positions(2, b);
      });
      state_.contacts[i] = {order[0], order[1]};
      for (int c : state_.contacts[i])
        state_.forces[i].col(c) = Eigen::Vector3d(unit(rng), unit(rng), 20.0 + unit(rng));
    }
  }

  struct Evaluation {
    double cost = 0;
    std::vector<double> residuals;
    ceres::CRSMatrix jacobian;
  };
  static Evaluation Evaluate(PlanObjective* objective) {
    Evaluation e;
    ceres::Problem::EvaluateOptions options;
    CHECK(objective->problem()->Evaluate(options, &e.cost, &e.residuals, nullptr, &e.jacobian));
    return e;
  }

  std::unique_ptr<LinearModalModel> model_ = testing_util::MakeSmallLinearModel();
  Environment ground_ = std::move(Environment::Create(GroundPlane(), {}).value());
  PlanProblem plan_;
  PlanState state_;
  Trajectory frames_;
};

TEST_F(PlanObjectiveCacheTest, EveryTermEqualsTheDirectPathBitForBit) {
  Trajectory cached_frames = frames_, direct_frames = frames_;
  PlanObjective cached(plan_, state_, &cached_frames, ModelEvaluation::kFrameCache);
  PlanObjective direct(plan_, state_, &direct_frames, ModelEvaluation::kDirect);
  ASSERT_NE(cached.frame_cache(), nullptr);
  EXPECT_EQ(direct.frame_cache(), nullptr);

  const std::map<PlanTerm, double> terms = cached.TermCosts();
  for (PlanTerm term : {PlanTerm::kEom, PlanTerm::kEnv, PlanTerm::kShuffle, PlanTerm::kCollision})
    EXPECT_GT(terms.at(term), 0.0) << ToString(term) << " is not exercised";
  EXPECT_EQ(terms, direct.TermCosts());

  const Evaluation a = Evaluate(&cached), b = Evaluate(&direct);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.residuals, b.residuals);
  EXPECT_EQ(a.jacobian.rows, b.jacobian.rows);
  EXPECT_EQ(a.jacobian.cols, b.jacobian.cols);
  EXPECT_EQ(a.jacobian.values, b.jacobian.values);
  // Every model evaluation of the terms came from the cache.
  EXPECT_EQ(cached.frame_cache()->misses(), 0);
  EXPECT_GT(cached.frame_cache()->hits(), 0);
}

TEST_F(PlanObjectiveCacheTest, LevenbergMarquardtTakesTheSameSteps) {
  Trajectory cached_frames = frames_, direct_frames = frames_;
  PlanObjective cached(plan_, state_, &cached_frames, ModelEvaluation::kFrameCache);
  PlanObjective direct(plan_, state_, &direct_frames, ModelEvaluation::kDirect);
  LevenbergMarquardtOptions options;
  options.max_iterations = 5;
  const StatusOr<MinimizerSummary> a = SolveLevenbergMarquardt(options, cached.problem());
  const StatusOr<MinimizerSummary> b = SolveLevenbergMarquardt(options, direct.problem());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(cached_frames, frames_);  // LM moved.
  EXPECT_EQ(cached_frames, direct_frames);
  // Inside Solve the evaluation points are in the user's blocks when the callback runs.
  EXPECT_EQ(cached.frame_cache()->misses(), 0);
}

TEST_F(PlanObjectiveCacheTest, CollisionSlackLeavesOutOnlyInactiveCandidates) {
  PlanProblem every = plan_;
  every.collision_slack = std::numeric_limits<double>::infinity();
  Trajectory frames_every = frames_, frames_near = frames_;
  PlanObjective all(every, state_, &frames_every);
  PlanObjective near(plan_, state_, &frames_near);
  EXPECT_LT(near.problem()->NumResidualBlocks(), all.problem()->NumResidualBlocks());
  EXPECT_EQ(near.TermCosts().at(PlanTerm::kCollision), all.TermCosts().at(PlanTerm::kCollision));
}

}  // namespace
}  // namespace deformplan
