#include "solvers/task_verdict.h"

#include <gtest/gtest.h>

#include "solvers/initial_guess.h"
#include "test/testing/box_swimmer_plan.h"

namespace deformplan {
namespace {

using testing_util::SwimmerPlan;

// Asked to go 1 m along −x: holding still is 1 m off (relative 1, unmet); ending 5 cm short
// is met at a 10% tolerance and unmet at 1%.
TEST(JudgeTask, MeasuresTheErrorAgainstTheDistanceAsked) {
  SwimmerPlan s(-1.0);
  const int c = s.plan.model->layout().c();
  const Trajectory still = StaticGuess(s.plan);
  const auto at_rest = JudgeTask(s.plan, still, 0.1);
  ASSERT_EQ(at_rest.count("com_target"), 1u);
  EXPECT_DOUBLE_EQ(at_rest.at("com_target").asked, 1.0);
  EXPECT_DOUBLE_EQ(at_rest.at("com_target").relative, 1.0);
  EXPECT_FALSE(at_rest.at("com_target").met);
  EXPECT_FALSE(AllMet(at_rest));

  Trajectory near = still;
  near(c, s.plan.num_frames) = -0.95;
  const auto close = JudgeTask(s.plan, near, 0.1);
  EXPECT_NEAR(close.at("com_target").error.value, 0.05, 1e-12);
  EXPECT_NEAR(close.at("com_target").relative, 0.05, 1e-12);
  EXPECT_TRUE(close.at("com_target").met);
  EXPECT_TRUE(AllMet(close));
  EXPECT_FALSE(JudgeTask(s.plan, near, 0.01).at("com_target").met);
}

// A target at the start asks nothing: the error is judged against the body's size instead
// (finite, so summary.json can hold it), met within the tolerance's share of it.
TEST(JudgeTask, NothingAskedIsJudgedAgainstTheBodySize) {
  SwimmerPlan s(0.0);
  const int c = s.plan.model->layout().c();
  const double size = s.plan.body_size;
  Trajectory moved = StaticGuess(s.plan);
  const TaskTermVerdict still = JudgeTask(s.plan, moved, 0.1).at("com_target");
  EXPECT_EQ(still.asked, 0.0);
  EXPECT_EQ(still.reference, size);
  EXPECT_TRUE(still.met);
  moved(c, s.plan.num_frames) = 0.05 * size;
  const TaskTermVerdict near = JudgeTask(s.plan, moved, 0.1).at("com_target");
  EXPECT_NEAR(near.relative, 0.05, 1e-12);
  EXPECT_TRUE(near.met);
  moved(c, s.plan.num_frames) = 0.2 * size;
  const TaskTermVerdict off = JudgeTask(s.plan, moved, 0.1).at("com_target");
  EXPECT_NEAR(off.relative, 0.2, 1e-12);
  EXPECT_FALSE(off.met);
}

TEST(JudgedStatus, ConvergedFarFromTheTaskIsStalled) {
  EXPECT_EQ(JudgedStatus("converged", false), "stalled");
  EXPECT_EQ(JudgedStatus("converged", true), "converged");
  EXPECT_EQ(JudgedStatus("max_iterations", false), "max_iterations");
  EXPECT_EQ(JudgedStatus("failed", false), "failed");
}

}  // namespace
}  // namespace deformplan
