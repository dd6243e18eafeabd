#include "solvers/initial_guess.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

TEST(InitialGuess, BallisticArcFallsAtGBetweenRestingEnds) {
  testing_util::TinyContactPlan scene;
  PlanProblem& plan = scene.plan;
  plan.num_frames = 40;
  plan.time_step = 0.025;
  const int c = scene.model->layout().c();
  const double z0 = plan.initial[c + 2];
  plan.task.height = HeightTerm{z0 + 0.1, 20, 1.0};
  const StatusOr<Trajectory> guess = BallisticGuess(plan);
  ASSERT_TRUE(guess.ok()) << guess.status().message();
  const Trajectory& frames = guess.value();
  ASSERT_EQ(frames.cols(), 41);
  EXPECT_EQ(frames.col(0), plan.initial);
  EXPECT_NEAR(frames(c + 2, 20), z0 + 0.1, 1e-15);
  // Flight lasts 2 sqrt(2 · 0.1 / g) = 0.2856 s: frames 15..25 are off the ground.
  const double half_flight = std::sqrt(2 * 0.1 / 9.81);
  const double h = plan.time_step;
  for (int i = 0; i <= 40; ++i) {
    const bool flying = std::abs(i * h - 20 * h) < half_flight;
    EXPECT_EQ(frames(c + 2, i) > z0, flying) << "frame " << i;
    // Everything but the height is the start pose.
    Eigen::VectorXd rest = frames.col(i);
    rest[c + 2] = z0;
    EXPECT_EQ(rest, plan.initial) << "frame " << i;
  }
  for (int i = 16; i <= 24; ++i) {  // Three frames in flight: free fall.
    const double acceleration = (frames(c + 2, i + 1) - 2 * frames(c + 2, i) + frames(c + 2, i - 1)) / (h * h);
    EXPECT_NEAR(acceleration, -9.81, 1e-9) << "frame " << i;
  }
}

TEST(InitialGuess, BallisticNeedsAHeightTaskAboveTheStartAndGravity) {
  testing_util::TinyContactPlan scene;
  PlanProblem& plan = scene.plan;
  EXPECT_NE(BallisticGuess(plan).status().message().find("height task"), std::string::npos);
  const double z0 = plan.initial[scene.model->layout().c() + 2];
  plan.task.height = HeightTerm{z0 - 0.01, 6, 1.0};
  EXPECT_NE(BallisticGuess(plan).status().message().find("above the start"), std::string::npos);
  plan.task.height->height = z0 + 0.1;
  plan.gravity.setZero();
  EXPECT_NE(BallisticGuess(plan).status().message().find("gravity"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
