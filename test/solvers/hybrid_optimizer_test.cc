#include "solvers/hybrid_optimizer.h"

#include <iostream>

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

}  // namespace
}  // namespace deformplan
