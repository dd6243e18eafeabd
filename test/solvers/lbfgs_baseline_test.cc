#include "solvers/lbfgs_baseline.h"

#include <gtest/gtest.h>

#include <iostream>

#include "solvers/plan_metrics.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

TEST(LbfgsBaseline, LowersTheJointCostAndKeepsForcesInTheirCones) {
  TinyContactPlan scene;
  LbfgsBaselineOptions options;
  options.max_iterations = 150;
  const StatusOr<LbfgsBaselineResult> result =
      RunLbfgsBaseline(scene.plan, options, scene.StaticStart());
  ASSERT_TRUE(result.ok()) << result.status().message();
  const LbfgsBaselineResult& r = result.value();
  ASSERT_NE(r.status, LbfgsBaselineStatus::kFailed) << r.message;
  ASSERT_FALSE(r.log.empty());
  std::cout << "status " << ToString(r.status) << " initial cost " << r.initial_cost
            << " final cost " << r.log.back().total_cost << " after " << r.log.size()
            << " iterations, " << r.evaluations << " evaluations, " << r.restarts << " restarts\n";
  for (size_t k = 0; k < r.log.size(); k += 50) {
    std::cout << "iteration " << k << " cost " << r.log[k].total_cost;
    for (const auto& [term, cost] : r.log[k].terms)
      std::cout << " " << ToString(term) << " " << cost;
    std::cout << " contacts " << r.log[k].contacts << " " << r.log[k].event << "\n";
  }
  for (size_t k = 1; k < r.log.size(); ++k) {
    const double sum = [&] {
      double total = 0;
      for (const auto& [term, cost] : r.log[k].terms) total += cost;
      return total;
    }();
    EXPECT_NEAR(sum, r.log[k].total_cost, 1e-9 * r.log[k].total_cost) << "iteration " << k;
    // Within one L-BFGS run the Wolfe line search only accepts decreases.
    if (r.log[k].event.empty()) {
      EXPECT_LE(r.log[k].total_cost, r.log[k - 1].total_cost) << "iteration " << k;
    }
  }
  // Off-the-shelf L-BFGS is slow on this ill-conditioned problem (paper §4.3.1; the benchmark
  // hybrid_vs_lbfgs measures how slow): only a decrease is asserted here.
  EXPECT_LT(r.log.back().total_cost, r.initial_cost);
  const PlanMetrics metrics = ComputePlanMetrics(scene.plan, r.frames, r.state);
  EXPECT_LE(metrics.max_cone_violation, 0.0);
  // The state returned reproduces the reported cost.
  Trajectory frames = r.frames;
  PlanObjective objective(scene.plan, r.state, &frames);
  EXPECT_NEAR(objective.TotalCost(), r.log.back().total_cost, 1e-9 * r.log.back().total_cost);
}

// Free flight without gravity, contacts or task: every trajectory is reachable with a
// matching controller, so the minimum is C = 0 (e.g. at rest with β = 0); from a perturbed
// start L-BFGS must approach it: four orders of magnitude in 300 iterations on 4 frames.
TEST(LbfgsBaseline, ApproachesTheZeroMinimumOfAFreeFlight) {
  TinyContactPlan scene;
  const std::unique_ptr<LinearModalModel> weightless =
      testing_util::MakeSmallLinearModel(Eigen::Vector3d::Zero());
  PlanProblem& plan = scene.plan;
  plan.model = weightless.get();
  plan.gravity = Eigen::Vector3d::Zero();
  plan.environment = nullptr;
  plan.contact_candidates.clear();
  plan.task = TaskSettings();
  plan.num_frames = 4;
  plan.dmp.t_end = plan.t_end();
  Trajectory start = scene.StaticStart();
  for (int i = 1; i < start.cols(); ++i)
    start.col(i).head(weightless->num_modes()).setConstant(0.01 * std::sin(i));
  LbfgsBaselineOptions options;
  options.max_iterations = 300;
  options.lbfgs.max_iterations = 300;
  options.lbfgs.function_tolerance = 1e-14;
  const StatusOr<LbfgsBaselineResult> result = RunLbfgsBaseline(plan, options, start);
  ASSERT_TRUE(result.ok()) << result.status().message();
  const LbfgsBaselineResult& r = result.value();
  ASSERT_FALSE(r.log.empty());
  std::cout << "status " << ToString(r.status) << " initial cost " << r.initial_cost
            << " final cost " << r.log.back().total_cost << " after " << r.log.size()
            << " iterations\n";
  EXPECT_LT(r.log.back().total_cost, 1e-4 * r.initial_cost);
}

TEST(LbfgsBaseline, RejectsAWrongSizedStart) {
  TinyContactPlan scene;
  EXPECT_FALSE(RunLbfgsBaseline(scene.plan, {}, Trajectory::Zero(scene.plan.dof(), 3)).ok());
}

TEST(LbfgsBaselineOptions, DefaultsAreValid) {
  EXPECT_TRUE(LbfgsBaselineOptions().IsValid(nullptr));
}

TEST(LbfgsBaselineOptions, RejectsZeroIterations) {
  LbfgsBaselineOptions options;
  options.max_iterations = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_iterations"), std::string::npos) << why;
}

TEST(LbfgsBaselineOptions, RejectsNegativeInitialSupport) {
  LbfgsBaselineOptions options;
  options.initial_support = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("initial_support"), std::string::npos) << why;
}

TEST(LbfgsBaselineOptions, RejectsZeroThreads) {
  LbfgsBaselineOptions options;
  options.num_threads = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("num_threads"), std::string::npos) << why;
}

TEST(LbfgsBaselineOptions, RejectsInvalidRunOptions) {
  LbfgsBaselineOptions options;
  options.lbfgs.lbfgs_rank = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("lbfgs_rank"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
