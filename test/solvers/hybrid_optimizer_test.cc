#include "solvers/hybrid_optimizer.h"

#include <cmath>
#include <iostream>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include "solvers/plan_metrics.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

TEST(HybridOptimizer, LowersTheCostAndLeansOnNoHandOfGod) {
  TinyContactPlan scene;
  HybridOptions options;
  options.outer_iterations = 15;
  options.lm.max_iterations = 10;
  options.relative_tolerance = 0;  // Run all iterations: the test inspects every one.
  const StatusOr<HybridResult> result = RunHybridOptimizer(scene.plan, options, scene.StaticStart());
  ASSERT_TRUE(result.ok()) << result.status().message();
  const HybridResult& r = result.value();
  ASSERT_NE(r.status, HybridStatus::kFailed) << r.message;
  for (size_t k = 0; k < r.log.size(); ++k) {
    const OuterIterationLog& now = r.log[k];
    std::cout << "iteration " << k << " cost " << now.total_cost << " contacts " << now.contacts;
    for (const auto& [term, cost] : now.terms) std::cout << " " << ToString(term) << " " << cost;
    std::cout << " dmp " << now.dmp_cost << " " << now.event << "\n";
    if (k > 0 && now.total_cost > r.log[k - 1].total_cost * (1 + 1e-9)) {
      EXPECT_FALSE(now.event.empty()) << "unexplained rise at iteration " << k;
    }
  }
  EXPECT_LT(r.log.back().total_cost, 0.5 * r.log.front().total_cost);
  const PlanMetrics metrics = ComputePlanMetrics(scene.plan, r.frames, r.state);
  std::cout << "rigid_residual_ratio " << metrics.rigid_residual_ratio << " max_cone_violation "
            << metrics.max_cone_violation << " com error "
            << metrics.task_errors.at("com_target").value << " m\n";
  EXPECT_LT(metrics.rigid_residual_ratio, 0.05);
  EXPECT_LT(metrics.max_cone_violation, 1e-6);
}

// Contact at contact (issue 10): from a start that hovers 5 mm above the ground in every frame
// after the first (within ε1 = 1 cm, so its vertices are contacts and the first f_E-step
// loads them from 5 mm away), the plan ends with its loaded contacts within 2 mm of the
// ground and no frame held up from a distance, without leaning on a hand of god.
TEST(HybridOptimizer, AHoveringStartEndsWithForcesOnlyAtContact) {
  TinyContactPlan scene;
  Trajectory start = scene.StaticStart();
  start.row(scene.model->layout().c() + 2).tail(scene.plan.num_frames).array() += 0.005;
  HybridOptions options;
  options.outer_iterations = 15;
  options.lm.max_iterations = 10;
  const StatusOr<HybridResult> result = RunHybridOptimizer(scene.plan, options, start);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_NE(result.value().status, HybridStatus::kFailed) << result.value().message;
  const PlanMetrics metrics = ComputePlanMetrics(scene.plan, result.value().frames, result.value().state);
  std::cout << "max_loaded_contact_distance " << metrics.max_loaded_contact_distance
            << " m, hover_frames " << metrics.hover_frames << ", rigid_residual_ratio "
            << metrics.rigid_residual_ratio << "\n";
  EXPECT_LE(metrics.max_loaded_contact_distance, kTouchingDistance);
  EXPECT_EQ(metrics.hover_frames, 0);
  EXPECT_LT(metrics.rigid_residual_ratio, 0.05);
}

// Issue 10: in vacuum (no gravity, ground, fluid) only a hand of god can move the centre of
// mass, so a plan asked to travel either stays or shows the force it leans on. With a kinetic
// cubature of three vertices (weights giving them the body's mass) the old naive kinetic sum
// let a shape change push c for free. Starting at rest, moving c by d in t_end needs
// Σ_i |M Δ²c_i / h²|² of at least its least-squares minimum over all c paths with
// c_T − c_0 = d, so rigid_residual_ratio ≥ that minimum's RMS / (M L / t_end²).
TEST(HybridOptimizer, InVacuumTheBodyCannotTravelWithoutAHandOfGod) {
  TinyContactPlan scene;
  PlanProblem& plan = scene.plan;
  plan.environment = nullptr;
  plan.contact_candidates.clear();
  plan.gravity.setZero();
  plan.initial = testing_util::RigidPose(*scene.model, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero());
  plan.task.com_target->point = Eigen::Vector3d(0.1, 0, 1);
  const double mass = scene.model->total_mass(), t_end = plan.t_end(), h = plan.time_step;
  plan.eom.force_scale = mass * plan.body_size / (t_end * t_end);
  plan.eom.kinetic_vertices = {0, 5, 11};
  const Eigen::VectorXd& m = scene.model->vertex_masses();
  plan.eom.kinetic_weights = Eigen::Vector3d::Constant(mass / (m[0] + m[5] + m[11]));
  HybridOptions options;
  options.outer_iterations = 15;
  options.lm.max_iterations = 20;
  const StatusOr<HybridResult> result = RunHybridOptimizer(plan, options, scene.StaticStart());
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_NE(result.value().status, HybridStatus::kFailed) << result.value().message;
  const Trajectory& frames = result.value().frames;
  const int c0 = scene.model->layout().c(), T = plan.num_frames;
  const double travel = frames(c0, T) - frames(c0, 0);

  // min |D c|² subject to c_T − c_0 = d, D the second differences of frames 0..T with the start
  // at rest: the path is c = d s, with s the minimizer for d = 1.
  Eigen::MatrixXd second_differences = Eigen::MatrixXd::Zero(T, T + 1);
  second_differences(0, 1) = 1, second_differences(0, 0) = -1;  // p_{−1} = p_0.
  for (int i = 1; i < T; ++i)
    second_differences.row(i).segment(i - 1, 3) << 1, -2, 1;
  // Unknowns c_1..c_{T−1} with c_0 = 0, c_T = 1.
  const Eigen::MatrixXd a = second_differences.middleCols(1, T - 1);
  const Eigen::VectorXd b = -second_differences.col(T);
  const Eigen::VectorXd s = a.colPivHouseholderQr().solve(b);
  const double least_rms = (a * s - b).norm() / std::sqrt(T) / (h * h);  // per unit travel
  const PlanMetrics metrics = ComputePlanMetrics(plan, frames, result.value().state);
  const double bound = std::abs(travel) * least_rms * t_end * t_end / plan.body_size;
  std::cout << "travel " << travel << " m, rigid_residual_ratio " << metrics.rigid_residual_ratio
            << ", least ratio for that travel " << bound << "\n";
  EXPECT_GT(std::abs(travel), 0.01);  // It does travel (the task pulls hard), so the bound bites.
  EXPECT_GE(metrics.rigid_residual_ratio, bound * (1 - 1e-6));
  EXPECT_GT(metrics.rigid_residual_ratio, 0.1);
}

}  // namespace
}  // namespace deformplan
