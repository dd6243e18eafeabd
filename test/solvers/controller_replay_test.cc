#include "solvers/controller_replay.h"

#include <gtest/gtest.h>

#include <string>

#include "solvers/forward_simulator.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// A DMP whose forces visibly move the tiny box (β ~ 5 N).
Eigen::VectorXd ActiveController(const PlanProblem& plan) {
  DmpInitOptions init;
  init.beta_scale = 5.0;
  init.seed = 3;
  return Dmp(plan.dmp).InitialParameters(init);
}

TEST(ControllerReplay, ReproducesAPlanThatIsTheControllersOwnSimulation) {
  testing_util::TinyContactPlan tiny;
  const PlanProblem& plan = tiny.plan;
  const Eigen::VectorXd w = ActiveController(plan);
  ForwardSimulationOptions options;
  options.time_step = plan.time_step;
  options.friction = plan.friction;
  options.contact_distance = plan.contact_set.distance_threshold;  // As ReplayController does.
  StatusOr<ForwardSimulator> simulator =
      ForwardSimulator::Create(*plan.model, *plan.environment, options, plan.contact_candidates);
  ASSERT_TRUE(simulator.ok()) << simulator.status().message();
  StatusOr<ForwardSimulationResult> simulated = simulator.value().Run(
      plan.initial, plan.initial, MakeDmpController(Dmp(plan.dmp), w), plan.num_frames);
  ASSERT_TRUE(simulated.ok()) << simulated.status().message();
  const Trajectory& frames = simulated.value().trajectory;

  const StatusOr<ControllerReplay> replay = ReplayController(plan, w, frames);
  ASSERT_TRUE(replay.ok()) << replay.status().message();
  // (The 12-vertex box's steps end at max_contact_iterations; the replay reports the same.)
  EXPECT_EQ(replay.value().all_converged, simulated.value().AllConverged());
  ASSERT_EQ(replay.value().frames.cols(), plan.num_frames + 1);
  EXPECT_EQ(replay.value().max_com_gap, 0.0);  // Same simulation, bit for bit.
  EXPECT_GT(replay.value().plan_travel, 1e-4);  // The controller does move the box.
  EXPECT_EQ(replay.value().replay_travel, replay.value().plan_travel);

  // Against a plan that stays put, the gap is the controller's travel.
  const StatusOr<ControllerReplay> against_static = ReplayController(plan, w, tiny.StaticStart());
  ASSERT_TRUE(against_static.ok());
  EXPECT_EQ(against_static.value().final_com_gap, replay.value().replay_travel);
  EXPECT_EQ(against_static.value().plan_travel, 0.0);
}

TEST(ControllerReplay, RejectsParametersOfAnotherDmp) {
  testing_util::TinyContactPlan tiny;
  const StatusOr<ControllerReplay> replay =
      ReplayController(tiny.plan, Eigen::VectorXd::Zero(3), tiny.StaticStart());
  ASSERT_FALSE(replay.ok());
  EXPECT_NE(replay.status().message().find("3 DMP parameters"), std::string::npos)
      << replay.status().message();
}

}  // namespace
}  // namespace deformplan
