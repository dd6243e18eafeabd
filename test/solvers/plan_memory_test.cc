#include "solvers/plan_memory.h"

#include <string>

#include <gtest/gtest.h>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

TEST(PlanMemory, GrowsWithTheHorizonAndIsRefusedNamingIt) {
  testing_util::TinyContactPlan scene;
  const PlanProblem& plan = scene.plan;
  // n = 9, 12 candidates, 12 kinetic vertices: 8 (27 (36 + 12) + 3 · 81) bytes per frame.
  EXPECT_DOUBLE_EQ(EstimatePlanBytes(plan), 12 * 8.0 * (27 * 48 + 243));
  EXPECT_TRUE(CheckPlanFitsMemory(plan, 1e9).ok());
  const Status refused = CheckPlanFitsMemory(plan, 1e4);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("horizon.frames = 12: the plan's objective needs about 0.000148 "
                                   "GB, more than the 1e-05 GB memory limit"),
            std::string::npos)
      << refused.message();
}

}  // namespace
}  // namespace deformplan
