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

// Loaded contacts (> 1% of the weight) are measured where their force acts, at p_{i+1}: the
// box at rest carries half its weight on one bottom vertex in every frame; lifting it by 5 mm
// under frame 3's force makes a hover frame, 1 mm under frame 6's does not (within 2 mm), and
// 9 mm under frame 8's with only 0.5% of the weight is not a loaded contact at all.
TEST(PlanMetrics, LoadedContactDistanceAndHoverFrames) {
  testing_util::TinyContactPlan scene;
  const PlanProblem& plan = scene.plan;
  Trajectory frames = scene.StaticStart();
  const int z = scene.model->layout().c() + 2;
  const Eigen::Matrix3Xd& rest = scene.model->centred_rest();
  int bottom = 0;
  for (int j = 0; j < rest.cols(); ++j)
    if (rest(2, j) < rest(2, bottom)) bottom = j;
  const double weight = scene.model->total_mass() * 9.81;
  PlanState state;
  state.dmp_targets = Eigen::MatrixXd::Zero(scene.model->num_modes(), plan.num_frames);
  state.contacts.assign(plan.num_frames, {bottom});
  state.forces.assign(plan.num_frames,
                      Eigen::Matrix3Xd::Zero(3, static_cast<int>(plan.contact_candidates.size())));
  for (int i = 0; i < plan.num_frames; ++i) state.forces[i](2, bottom) = 0.5 * weight;
  frames(z, 4) += 0.005;
  frames(z, 7) += 0.001;
  frames(z, 9) += 0.009;
  state.forces[8](2, bottom) = 0.005 * weight;
  const PlanMetrics metrics = ComputePlanMetrics(plan, frames, state);
  EXPECT_NEAR(metrics.max_loaded_contact_distance, 0.005, 1e-12);
  EXPECT_EQ(metrics.hover_frames, 1);

  frames(z, 4) -= 0.005;  // Back on the ground: the loaded contacts all touch.
  const PlanMetrics touching = ComputePlanMetrics(plan, frames, state);
  EXPECT_NEAR(touching.max_loaded_contact_distance, 0.001, 1e-12);
  EXPECT_EQ(touching.hover_frames, 0);
}

}  // namespace
}  // namespace deformplan
