#include "solvers/controller_replay.h"

#include <gtest/gtest.h>

#include <string>

#include "solvers/forward_simulator.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// A DMP whose forces visibly deform the tiny box (β ~ 5 kN).
Eigen::VectorXd ActiveController(const PlanProblem& plan) {
  DmpInitOptions init;
  init.beta_scale = 5e3;
  init.seed = 3;
  return Dmp(plan.dmp).InitialParameters(init);
}

TEST(ControllerReplay, ReproducesAPlanThatIsTheControllersOwnSimulation) {
  testing_util::TinyContactPlan tiny;
  const PlanProblem& plan = tiny.plan;
  const Eigen::VectorXd w = ActiveController(plan);
  StatusOr<ForwardSimulator> simulator = ForwardSimulator::Create(
      *plan.model, *plan.environment, SimulationOptionsFor(plan), SimulationCouplingFor(plan));
  ASSERT_TRUE(simulator.ok()) << simulator.status().message();
  StatusOr<ForwardSimulationResult> simulated = simulator.value().Run(
      plan.initial, plan.initial, MakeDmpController(Dmp(plan.dmp), w), plan.num_frames);
  ASSERT_TRUE(simulated.ok()) << simulated.status().message();
  ASSERT_TRUE(simulated.value().AllConverged()) << simulated.value().BriefReport();
  const Trajectory& frames = simulated.value().trajectory;

  const StatusOr<ControllerReplay> replay =
      ReplayController(plan, w, plan.num_frames, &frames);
  ASSERT_TRUE(replay.ok()) << replay.status().message();
  EXPECT_TRUE(replay.value().simulation.AllConverged());
  ASSERT_EQ(replay.value().frames.cols(), plan.num_frames + 1);
  ASSERT_TRUE(replay.value().plan.has_value());
  const PlanComparison& comparison = *replay.value().plan;
  EXPECT_EQ(comparison.max_com_gap, 0.0);  // Same simulation, bit for bit.
  EXPECT_EQ(comparison.com_gaps.size(), static_cast<size_t>(plan.num_frames + 1));
  // The controller does deform the box (static friction holds its centre of mass).
  EXPECT_GT((frames - tiny.StaticStart()).norm(), 1e-4);
  EXPECT_EQ(replay.value().travel, comparison.plan_travel);
  if (comparison.plan_travel > 0) {
    EXPECT_DOUBLE_EQ(comparison.travel_ratio, 1.0);
  }

  // Against a plan that stays put, the gap is the controller's travel.
  const Trajectory still = tiny.StaticStart();
  const StatusOr<ControllerReplay> against_static =
      ReplayController(plan, w, plan.num_frames, &still);
  ASSERT_TRUE(against_static.ok());
  EXPECT_EQ(against_static.value().plan->final_com_gap, replay.value().travel);
  EXPECT_EQ(against_static.value().plan->plan_travel, 0.0);
  EXPECT_EQ(against_static.value().plan->travel_ratio, 0.0);
}

TEST(ControllerReplay, RunsPastThePlansHorizonAndComparesTheSharedFrames) {
  testing_util::TinyContactPlan tiny;
  const PlanProblem& plan = tiny.plan;
  const Eigen::VectorXd w = ActiveController(plan);
  const StatusOr<ControllerReplay> short_run = ReplayController(plan, w, plan.num_frames, nullptr);
  ASSERT_TRUE(short_run.ok()) << short_run.status().message();
  EXPECT_FALSE(short_run.value().plan.has_value());
  const Trajectory& planned = short_run.value().frames;
  const StatusOr<ControllerReplay> long_run =
      ReplayController(plan, w, 2 * plan.num_frames, &planned);
  ASSERT_TRUE(long_run.ok()) << long_run.status().message();
  ASSERT_EQ(long_run.value().frames.cols(), 2 * plan.num_frames + 1);
  // The first T steps are the same simulation.
  EXPECT_EQ(long_run.value().plan->max_com_gap, 0.0);
  EXPECT_EQ(long_run.value().plan->com_gaps.size(), static_cast<size_t>(plan.num_frames + 1));
}

TEST(ControllerReplay, RejectsParametersOfAnotherDmp) {
  testing_util::TinyContactPlan tiny;
  const Trajectory still = tiny.StaticStart();
  const StatusOr<ControllerReplay> replay =
      ReplayController(tiny.plan, Eigen::VectorXd::Zero(3), tiny.plan.num_frames, &still);
  ASSERT_FALSE(replay.ok());
  EXPECT_NE(replay.status().message().find("3 DMP parameters"), std::string::npos)
      << replay.status().message();
}

}  // namespace
}  // namespace deformplan
