// HybridOptions::stop_requested: the optimizer stops after the outer iteration in which it is
// asked, with the state so far (how deformplan_optimize keeps its best state on SIGTERM).
#include <gtest/gtest.h>

#include "solvers/hybrid_optimizer.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

TEST(HybridStop, StopsAfterTheIterationInWhichItIsAskedWithTheStateSoFar) {
  testing_util::TinyContactPlan scene;
  HybridOptions options;
  options.outer_iterations = 15;
  options.lm.max_iterations = 5;
  options.relative_tolerance = 0;
  int asked = 0;
  options.stop_requested = [&] { return ++asked == 3; };
  const StatusOr<HybridResult> result = RunHybridOptimizer(scene.plan, options, scene.StaticStart());
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result.value().status, HybridStatus::kInterrupted);
  EXPECT_STREQ(ToString(result.value().status), "interrupted");
  EXPECT_EQ(result.value().log.size(), 3u);
  EXPECT_EQ(result.value().frames.cols(), scene.StaticStart().cols());
  EXPECT_LT(result.value().log.back().total_cost, result.value().log.front().total_cost * (1 + 1e-9));
}

}  // namespace
}  // namespace deformplan
