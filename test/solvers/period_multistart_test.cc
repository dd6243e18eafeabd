#include "solvers/period_multistart.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(ShouldMerge, MergesPeriodsWithinTheRelativeTolerance) {
  EXPECT_TRUE(ShouldMerge(2.0, 2.0, 0.0));
  EXPECT_TRUE(ShouldMerge(2.0, 2.0019, 1e-3));
  EXPECT_TRUE(ShouldMerge(2.0019, 2.0, 1e-3));  // symmetric
  EXPECT_FALSE(ShouldMerge(2.0, 2.0021, 1e-3));
  EXPECT_FALSE(ShouldMerge(2.0, 4.0, 1e-3));  // a period and its double are different gaits
}

TEST(ShouldPrune, DropsACandidateNotChosenDuringTheLastWindow) {
  PeriodCandidate candidate;
  candidate.last_chosen = 0;  // Created at iteration 0, never chosen since.
  EXPECT_FALSE(ShouldPrune(candidate, 0, 100));
  EXPECT_FALSE(ShouldPrune(candidate, 99, 100));
  EXPECT_TRUE(ShouldPrune(candidate, 100, 100));
  candidate.last_chosen = 250;  // Chosen best at iteration 250.
  EXPECT_FALSE(ShouldPrune(candidate, 300, 100));
  EXPECT_FALSE(ShouldPrune(candidate, 349, 100));
  EXPECT_TRUE(ShouldPrune(candidate, 350, 100));
}

// Targets of a one-neuron, one-output periodic DMP with period tau: q(t) = exp(cos(2πt/τ) − 1).
struct Targets {
  Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(100, 0.0, 9.9);
  Eigen::MatrixXd values;
  explicit Targets(double tau) : values(100, 1) {
    for (int i = 0; i < 100; ++i) values(i, 0) = std::exp(std::cos(2 * M_PI * times[i] / tau) - 1);
  }
};

Dmp SmallDmp() {
  DmpShape shape;
  shape.num_neurons = 2;
  shape.num_outputs = 1;
  return Dmp(shape);
}

TEST(PeriodMultiStart, StartsFromTheFrequencyGrid) {
  const Dmp dmp = SmallDmp();
  const PeriodMultiStart multistart(dmp, PeriodMultiStartOptions(), dmp.InitialParameters({}));
  ASSERT_EQ(multistart.num_candidates(), 25);
  for (int k = 0; k < 25; ++k) {
    EXPECT_NEAR(2 * M_PI / dmp.Tau(multistart.candidates()[k].w), 0.2 * (k + 1), 1e-12);
  }
}

// initial_position picks the candidate whose τ drives the first P-step (best() before any Step):
// 0 the first, 1 the last, 0.5 the middle of the grid; the others keep their grid order.
TEST(PeriodMultiStart, InitialPositionPicksTheFirstBest) {
  const Dmp dmp = SmallDmp();
  PeriodMultiStartOptions options;
  for (const auto& [position, frequency] :
       std::vector<std::pair<double, double>>{{0.0, 0.2}, {1.0, 5.0}, {0.5, 2.6}}) {
    options.initial_position = position;
    const PeriodMultiStart multistart(dmp, options, dmp.InitialParameters({}));
    ASSERT_EQ(multistart.num_candidates(), 25);
    EXPECT_NEAR(2 * M_PI / dmp.Tau(multistart.best()), frequency, 1e-12) << position;
    double previous = 0;
    for (int k = 1; k < 25; ++k) {
      const double next = 2 * M_PI / dmp.Tau(multistart.candidates()[k].w);
      EXPECT_GT(next, previous) << position << " " << k;
      previous = next;
    }
  }
}

// Drives the state machine with fixed targets and a short prune window, and checks after every
// outer iteration what the rules promise.
TEST(PeriodMultiStart, MergesDuplicatesAndPrunesStaleCandidates) {
  const Dmp dmp = SmallDmp();
  const Targets targets(2 * M_PI / 1.1);
  PeriodMultiStartOptions options;
  options.prune_window = 30;
  PeriodMultiStart multistart(dmp, options, dmp.InitialParameters({}));
  int count_before = multistart.num_candidates();
  int count_after_first_restart = 0;
  int count_before_window = 0;
  for (int k = 0; k <= 40; ++k) {
    ASSERT_TRUE(multistart.Step(k, targets.values, targets.times).ok());
    const std::vector<PeriodCandidate>& candidates = multistart.candidates();
    if (k % options.restart_interval != 0) {
      EXPECT_EQ(multistart.num_candidates(), count_before) << "only restarts merge or prune";
      continue;
    }
    EXPECT_EQ(candidates.front().last_chosen, k) << "the best was chosen at this restart";
    for (size_t a = 0; a < candidates.size(); ++a) {
      EXPECT_LE(candidates.front().cost, candidates[a].cost);
      EXPECT_FALSE(ShouldPrune(candidates[a], k, options.prune_window)) << "k " << k;
      for (size_t b = a + 1; b < candidates.size(); ++b) {
        EXPECT_FALSE(ShouldMerge(dmp.Tau(candidates[a].w), dmp.Tau(candidates[b].w),
                                 options.merge_tolerance))
            << "k " << k << " candidates " << a << ", " << b;
      }
    }
    count_before = multistart.num_candidates();
    if (k == 0) count_after_first_restart = count_before;
    if (k == 20) count_before_window = count_before;
  }
  // Candidates that reached the same period within 5 iterations were merged at once.
  EXPECT_LT(count_after_first_restart, options.num_candidates);
  // Nothing is pruned before a full window has passed (k = 20 < 30) …
  EXPECT_GT(count_before_window, 4);
  // At k = 30 every candidate not chosen at a restart (k = 0, 10, 20, 30) was pruned.
  EXPECT_LE(multistart.num_candidates(), 4);
  EXPECT_NEAR(dmp.Tau(multistart.best()), 2 * M_PI / 1.1, 1e-2);
}

TEST(PeriodMultiStart, FirstStepRunsEveryCandidateWhateverTheIteration) {
  const Dmp dmp = SmallDmp();
  const Targets targets(2 * M_PI / 1.1);
  PeriodMultiStart multistart(dmp, PeriodMultiStartOptions(), dmp.InitialParameters({}));
  ASSERT_TRUE(multistart.Step(7, targets.values, targets.times).ok());
  for (const PeriodCandidate& candidate : multistart.candidates()) {
    EXPECT_TRUE(std::isfinite(candidate.cost));
    EXPECT_GE(candidate.cost, multistart.best_cost());
  }
  EXPECT_EQ(multistart.candidates().front().last_chosen, 7);
}

TEST(PeriodMultiStart, FirstStepFitsLongerThanTheLaterSteps) {
  const Dmp dmp = SmallDmp();
  const Targets targets(2 * M_PI / 1.1);
  PeriodMultiStartOptions short_first;
  short_first.first_step_iterations = short_first.lbfgs.max_iterations;
  PeriodMultiStart quick(dmp, short_first, dmp.InitialParameters({}));
  PeriodMultiStart thorough(dmp, PeriodMultiStartOptions(), dmp.InitialParameters({}));
  ASSERT_TRUE(quick.Step(0, targets.values, targets.times).ok());
  ASSERT_TRUE(thorough.Step(0, targets.values, targets.times).ok());
  EXPECT_LT(thorough.best_cost(), 0.5 * quick.best_cost())
      << "thorough " << thorough.best_cost() << " quick " << quick.best_cost();
}

TEST(PeriodMultiStart, RejectsMalformedTargets) {
  const Dmp dmp = SmallDmp();
  PeriodMultiStart multistart(dmp, PeriodMultiStartOptions(), dmp.InitialParameters({}));
  const Status status = multistart.Step(0, Eigen::MatrixXd::Zero(10, 2), Eigen::VectorXd::Zero(10));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("targets is 10 x 2"), std::string::npos) << status.message();
}

void ExpectRejected(const PeriodMultiStartOptions& options, const std::string& field) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find(field), std::string::npos) << why;
}

TEST(PeriodMultiStartOptions, DefaultsAreTheSeedSettings) {
  const PeriodMultiStartOptions options;
  EXPECT_TRUE(options.IsValid(nullptr));
  EXPECT_NEAR(options.min_frequency + (options.num_candidates - 1) * options.frequency_step, 5.0,
              1e-12);
  EXPECT_EQ(options.restart_interval, 10);
  EXPECT_EQ(options.prune_window, 100);
}

TEST(PeriodMultiStartOptions, RejectsNonPositiveMinFrequency) {
  PeriodMultiStartOptions options;
  options.min_frequency = 0.0;
  ExpectRejected(options, "min_frequency");
}

TEST(PeriodMultiStartOptions, RejectsNonPositiveFrequencyStep) {
  PeriodMultiStartOptions options;
  options.frequency_step = -0.2;
  ExpectRejected(options, "frequency_step");
}

TEST(PeriodMultiStartOptions, RejectsZeroCandidates) {
  PeriodMultiStartOptions options;
  options.num_candidates = 0;
  ExpectRejected(options, "num_candidates");
}

TEST(PeriodMultiStartOptions, RejectsZeroRestartInterval) {
  PeriodMultiStartOptions options;
  options.restart_interval = 0;
  ExpectRejected(options, "restart_interval");
}

TEST(PeriodMultiStartOptions, RejectsZeroPruneWindow) {
  PeriodMultiStartOptions options;
  options.prune_window = 0;
  ExpectRejected(options, "prune_window");
}

TEST(PeriodMultiStartOptions, RejectsNegativeMergeTolerance) {
  PeriodMultiStartOptions options;
  options.merge_tolerance = -1e-3;
  ExpectRejected(options, "merge_tolerance");
}

TEST(PeriodMultiStartOptions, RejectsZeroFirstStepIterations) {
  PeriodMultiStartOptions options;
  options.first_step_iterations = 0;
  ExpectRejected(options, "first_step_iterations");
}

TEST(PeriodMultiStartOptions, RejectsInitialPositionOutsideTheGrid) {
  PeriodMultiStartOptions options;
  options.initial_position = 1.5;
  ExpectRejected(options, "initial_position");
  options.initial_position = -0.1;
  ExpectRejected(options, "initial_position");
}

TEST(PeriodMultiStartOptions, RejectsInvalidLbfgsOptions) {
  PeriodMultiStartOptions options;
  options.lbfgs.max_iterations = 0;
  ExpectRejected(options, "lbfgs: LbfgsOptions.max_iterations");
}

}  // namespace
}  // namespace deformplan
