// HybridCostConverged on constructed logs: a small fall over the patience window converges;
// a large fall, a rise, or a window inside the λ_EOM or touch-distance ramp does not.
#include "solvers/hybrid_convergence.h"

#include <vector>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

std::vector<OuterIterationLog> LogOfCosts(const std::vector<double>& costs) {
  std::vector<OuterIterationLog> log(costs.size());
  for (size_t k = 0; k < costs.size(); ++k) {
    log[k].iteration = static_cast<int>(k);
    log[k].total_cost = costs[k];
  }
  return log;
}

HybridOptions WindowOfTwo() {
  HybridOptions options;
  options.outer_iterations = 100;
  options.patience = 2;
  options.relative_tolerance = 1e-3;
  return options;
}

TEST(HybridCostConverged, ASmallFallOverThePatienceWindowConverges) {
  EXPECT_TRUE(HybridCostConverged(LogOfCosts({5, 1.0, 0.9999, 0.9995}), WindowOfTwo(), false));
}

TEST(HybridCostConverged, ALargeFallDoesNot) {
  EXPECT_FALSE(HybridCostConverged(LogOfCosts({5, 1.0, 0.9, 0.8}), WindowOfTwo(), false));
}

// The old rule (before − now ≤ tol · before) called any rise convergence, so a run whose cost
// climbed ended "converged".
TEST(HybridCostConverged, ARisingCostIsNotConvergence) {
  EXPECT_FALSE(HybridCostConverged(LogOfCosts({5, 1.0, 2.0, 40.0}), WindowOfTwo(), false));
  EXPECT_FALSE(HybridCostConverged(LogOfCosts({5, 1.0, 0.5, 1.0001}), WindowOfTwo(), false));
}

TEST(HybridCostConverged, AnUnchangedCostConverges) {
  EXPECT_TRUE(HybridCostConverged(LogOfCosts({5, 1.0, 1.0, 1.0}), WindowOfTwo(), false));
}

TEST(HybridCostConverged, NeedsMoreEntriesThanThePatience) {
  EXPECT_FALSE(HybridCostConverged(LogOfCosts({1.0, 1.0}), WindowOfTwo(), false));
  EXPECT_TRUE(HybridCostConverged(LogOfCosts({1.0, 1.0, 1.0}), WindowOfTwo(), false));
}

TEST(HybridCostConverged, NotWhileTheWindowOverlapsARamp) {
  const std::vector<OuterIterationLog> flat = LogOfCosts({1, 1, 1, 1, 1});
  HybridOptions options = WindowOfTwo();
  options.continuation_iterations = 3;
  EXPECT_FALSE(HybridCostConverged(flat, options, false));
  options.continuation_iterations = 2;
  EXPECT_TRUE(HybridCostConverged(flat, options, false));
  options.continuation_iterations = 0;
  options.touch.iterations = 3;
  EXPECT_FALSE(HybridCostConverged(flat, options, /*narrows=*/true));
  EXPECT_TRUE(HybridCostConverged(flat, options, /*narrows=*/false));
}

}  // namespace
}  // namespace deformplan
