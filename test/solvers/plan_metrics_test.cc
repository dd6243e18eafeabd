#include "solvers/plan_metrics.h"

#include <gtest/gtest.h>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

TEST(PlanMetrics, FlightIsTheLongestRunOfFramesClearOfTheWorld) {
  testing_util::TinyContactPlan scene;
  Trajectory frames = scene.StaticStart();
  const int z = scene.model->layout().c() + 2;
  const double threshold = scene.plan.contact_set.distance_threshold;
  // Two hops: frames 2–3 and 6–9 above ε1; frame 5 lifted but within ε1 (still in contact).
  const std::vector<std::pair<int, double>> lifts = {
      {2, 2 * threshold}, {3, 3 * threshold}, {5, 0.5 * threshold}, {6, 2 * threshold},
      {7, 6 * threshold}, {8, 4 * threshold}, {9, 1.5 * threshold}};
  for (const auto& [frame, lift] : lifts) frames(z, frame) += lift;

  PlanState state;
  state.dmp_targets = Eigen::MatrixXd::Zero(scene.model->num_modes(), scene.plan.num_frames);
  const PlanMetrics metrics = ComputePlanMetrics(scene.plan, frames, state);
  EXPECT_EQ(metrics.longest_flight, 4);
  EXPECT_NEAR(metrics.com_rise, 6 * threshold, 1e-14);
  ASSERT_EQ(metrics.clearance.size(), static_cast<size_t>(scene.plan.num_frames + 1));
  // The box rests with its lowest vertex on the ground, so the clearance is the lift.
  for (int i = 0; i <= scene.plan.num_frames; ++i)
    EXPECT_NEAR(metrics.clearance[i], frames(z, i) - frames(z, 0), 1e-14) << "frame " << i;
}

}  // namespace
}  // namespace deformplan
