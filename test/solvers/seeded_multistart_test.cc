#include "solvers/seeded_multistart.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/initial_guess.h"
#include "solvers/random_guess.h"
#include "test/testing/box_swimmer_plan.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

HybridOptions TinyOptions() {
  HybridOptions options;
  options.outer_iterations = 4;
  options.lm.max_iterations = 3;
  options.relative_tolerance = 0;  // Run every iteration.
  return options;
}

// Each seed draws its own random start, so the starts' probe costs differ.
SeededStart RandomStarts(const PlanProblem& plan, std::set<std::uint32_t>* seeds) {
  return [&plan, seeds](std::uint32_t seed) -> StatusOr<Trajectory> {
    seeds->insert(seed);
    RandomGuessOptions random;
    random.seed = seed;
    return RandomGuess(plan, random);
  };
}

// Three seeded starts, two outer iterations each; the lowest cost is kept and continued, and
// the result is that start's probe followed by the rest of the run, numbered on, once: the
// progress lines (the console) and the result's log (log.csv) are the same rows, 0, 1, ...,
// each reported once, in order, the kept start named on the continuation's first row only.
TEST(SeededMultiStart, KeepsTheLowestCostStartAndContinuesIt) {
  TinyContactPlan scene;
  SeededMultiStartOptions multistart;
  multistart.starts = 3;
  multistart.probe_iterations = 2;
  std::set<std::uint32_t> seeds;
  std::vector<OuterIterationLog> reported;
  const StatusOr<SeededMultiStartResult> run = RunSeededMultiStart(
      scene.plan, TinyOptions(), multistart, 7, RandomStarts(scene.plan, &seeds),
      [&](const OuterIterationLog& entry) { reported.push_back(entry); });
  ASSERT_TRUE(run.ok()) << run.status().message();
  const SeededMultiStartResult& r = run.value();
  EXPECT_EQ(seeds, (std::set<std::uint32_t>{7, 8, 9}));
  ASSERT_EQ(r.probe_costs.size(), 3u);
  EXPECT_EQ(r.kept, std::min_element(r.probe_costs.begin(), r.probe_costs.end()) -
                        r.probe_costs.begin());
  EXPECT_NE(r.probe_costs[0], r.probe_costs[1]);
  ASSERT_EQ(r.result.log.size(), 4u);
  ASSERT_EQ(reported.size(), r.result.log.size());
  for (int k = 0; k < 4; ++k) {
    const OuterIterationLog& entry = r.result.log[k];
    EXPECT_EQ(entry.iteration, k);
    EXPECT_EQ(reported[k].iteration, k);
    EXPECT_EQ(reported[k].total_cost, entry.total_cost);
    EXPECT_EQ(reported[k].event, entry.event);
    EXPECT_EQ(entry.event.find("multi-start: kept start") != std::string::npos, k == 2)
        << k << ": " << entry.event;
  }
  EXPECT_EQ(r.result.log[1].total_cost, r.probe_costs[r.kept]);
  // The kept start is the trajectory drawn with the kept seed.
  RandomGuessOptions kept;
  kept.seed = 7 + r.kept;
  EXPECT_EQ(r.start, RandomGuess(scene.plan, kept));
  EXPECT_TRUE(r.result.frames.allFinite());
}

TEST(SeededMultiStart, OneStartIsOneRunOfTheHybridOptimizer) {
  TinyContactPlan scene;
  std::set<std::uint32_t> seeds;
  const StatusOr<SeededMultiStartResult> run = RunSeededMultiStart(
      scene.plan, TinyOptions(), SeededMultiStartOptions(), 3, RandomStarts(scene.plan, &seeds));
  ASSERT_TRUE(run.ok()) << run.status().message();
  RandomGuessOptions random;
  random.seed = 3;
  const StatusOr<HybridResult> direct =
      RunHybridOptimizer(scene.plan, TinyOptions(), RandomGuess(scene.plan, random));
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(run.value().result.frames, direct.value().frames);
  EXPECT_TRUE(run.value().probe_costs.empty());
}

// With spread_periods, start k of K begins at the period grid's position k / (K − 1): after one
// outer iteration (the first Step keeps the initial controller) the kept start's τ is its own
// grid period, 2π/0.2, 2π/2.6 or 2π/5 s on the seed's grid; without it every start has 2π/0.2.
TEST(SeededMultiStart, SpreadPeriodsStartsEachAtItsOwnGridPeriod) {
  testing_util::SwimmerPlan s(-1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  HybridOptions options = TinyOptions();
  options.outer_iterations = 1;
  options.controller.fit_start = false;
  options.controller.excitation = 0.05;
  SeededMultiStartOptions multistart;
  multistart.starts = 3;
  multistart.probe_iterations = 1;
  const SeededStart rest = [&s](std::uint32_t) -> StatusOr<Trajectory> {
    return StaticGuess(s.plan);
  };
  const StatusOr<SeededMultiStartResult> same =
      RunSeededMultiStart(s.plan, options, multistart, 1, rest);
  ASSERT_TRUE(same.ok()) << same.status().message();
  EXPECT_NEAR(same.value().result.tau, 2 * M_PI / 0.2, 1e-9);

  multistart.spread_periods = true;
  const StatusOr<SeededMultiStartResult> spread =
      RunSeededMultiStart(s.plan, options, multistart, 1, rest);
  ASSERT_TRUE(spread.ok()) << spread.status().message();
  const SeededMultiStartResult& r = spread.value();
  const double frequencies[] = {0.2, 2.6, 5.0};
  EXPECT_NEAR(r.result.tau, 2 * M_PI / frequencies[r.kept], 1e-9) << r.kept;
  // Same seeds, other periods: the probes' costs differ from the unspread run's but the first.
  EXPECT_EQ(r.probe_costs[0], same.value().probe_costs[0]);
  EXPECT_NE(r.probe_costs[1], same.value().probe_costs[1]);
  EXPECT_NE(r.probe_costs[2], same.value().probe_costs[2]);
}

TEST(SeededMultiStart, RejectsBadOptionsByName) {
  SeededMultiStartOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
  options.starts = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("starts = 0"), std::string::npos) << why;
  options.starts = 2;
  options.probe_iterations = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("probe_iterations = 0"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
