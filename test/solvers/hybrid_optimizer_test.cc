#include "solvers/hybrid_optimizer.h"

#include <iostream>

#include <gtest/gtest.h>

#include "solvers/plan_metrics.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

// A 12-vertex box (0.4 × 0.2 × 0.2 m) resting on the ground, asked to move its centre of mass
// 5 cm along x within 12 frames of 50 ms.
struct TinyScene {
  std::unique_ptr<LinearModalModel> model = testing_util::MakeSmallLinearModel();
  Environment ground = std::move(Environment::Create(GroundPlane(), {}).value());
  PlanProblem plan;

  TinyScene() {
    plan.model = model.get();
    plan.environment = &ground;
    plan.contact_candidates = testing_util::AllVertices(*model);
    plan.friction = 0.8;
    plan.num_frames = 12;
    plan.time_step = 0.05;
    // Rest on the ground: the lowest vertex at z = 0.
    const double bottom = model->centred_rest().row(2).minCoeff();
    plan.initial = testing_util::RigidPose(*model, {0, 0, -bottom}, Eigen::Vector3d::Zero());
    plan.body_size = Eigen::Vector3d(0.4, 0.2, 0.2).norm();
    plan.eom.kinetic_vertices = testing_util::AllVertices(*model);
    plan.eom.kinetic_weights = Eigen::VectorXd::Ones(model->num_vertices());
    plan.eom.eom = 1.0;
    plan.eom.dmp = 0.1;
    plan.eom.force_scale = model->total_mass() * 9.81;
    plan.weights.env = 1.0;
    plan.weights.shuffle = 1.0;
    plan.weights.collision = 100.0;
    plan.collision_margin = 0.0;
    plan.dmp.kind = DmpKind::kNonPeriodic;
    plan.dmp.num_neurons = 4;
    plan.dmp.num_outputs = model->num_modes();
    plan.dmp.t_end = plan.t_end();
    ComTargetTerm target;
    target.point = plan.initial.segment<3>(model->layout().c()) + Eigen::Vector3d(0.05, 0, 0);
    target.frame = plan.num_frames;
    target.weight = 100.0;
    plan.task.com_target = target;
  }

  Trajectory StaticStart() const {
    return plan.initial.replicate(1, plan.num_frames + 1);
  }
};

TEST(HybridOptimizer, LowersTheCostAndLeansOnNoHandOfGod) {
  TinyScene scene;
  HybridOptions options;
  options.outer_iterations = 15;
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

}  // namespace
}  // namespace deformplan
