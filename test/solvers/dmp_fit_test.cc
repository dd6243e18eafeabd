#include "solvers/dmp_fit.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "solvers/period_multistart.h"

namespace deformplan {
namespace {

constexpr int kOutputs = 2;
constexpr int kFrames = 200;
constexpr double kStep = 0.05;  // h, s: the targets span 10 s.

Eigen::VectorXd FrameTimes() {
  return Eigen::VectorXd::LinSpaced(kFrames, 0.0, (kFrames - 1) * kStep);
}

// Targets q_i = D_true(t_i) (T × r) of a random periodic DMP with three neurons and period tau.
Eigen::MatrixXd KnownDmpTargets(double tau, std::uint32_t seed) {
  DmpShape shape;
  shape.num_neurons = 3;
  shape.num_outputs = kOutputs;
  const Dmp dmp(shape);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd w(dmp.num_parameters());
  for (int n = 0; n < 3; ++n) {
    w[dmp.log_alpha_index(n)] = std::log(1.5 + 0.5 * unit(rng));
    w[dmp.mu_index(n)] = M_PI * unit(rng);
    for (int k = 0; k < kOutputs; ++k) w[dmp.beta_index(n) + k] = unit(rng);
  }
  dmp.SetTau(tau, &w);
  const Eigen::VectorXd times = FrameTimes();
  Eigen::MatrixXd targets(kFrames, kOutputs);
  for (int i = 0; i < kFrames; ++i) targets.row(i) = dmp.Value(w, times[i]).transpose();
  return targets;
}

// The fitted DMP has more neurons (6) than the one that made the targets (3).
Dmp FittedDmp(DmpKind kind) {
  DmpShape shape;
  shape.kind = kind;
  shape.num_neurons = 6;
  shape.num_outputs = kOutputs;
  shape.t_end = kFrames * kStep;
  return Dmp(shape);
}

class DmpFitCostTest : public ::testing::TestWithParam<DmpKind> {};

TEST_P(DmpFitCostTest, GradientMatchesCentralDifferences) {
  const Dmp dmp = FittedDmp(GetParam());
  const Eigen::MatrixXd targets = KnownDmpTargets(3.0, 1);
  const Eigen::VectorXd times = FrameTimes();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd w(dmp.num_parameters());
  for (int i = 0; i < w.size(); ++i) w[i] = unit(rng);
  Eigen::VectorXd gradient;
  const double cost = DmpFitCost(dmp, targets, times, w, &gradient);
  EXPECT_DOUBLE_EQ(cost, DmpFitCost(dmp, targets, times, w, nullptr));
  constexpr double kH = 1e-6;
  for (int j = 0; j < w.size(); ++j) {
    Eigen::VectorXd plus = w, minus = w;
    plus[j] += kH;
    minus[j] -= kH;
    const double numeric = (DmpFitCost(dmp, targets, times, plus, nullptr) -
                            DmpFitCost(dmp, targets, times, minus, nullptr)) /
                           (2 * kH);
    EXPECT_NEAR(gradient[j], numeric, 1e-6 * (1.0 + std::abs(numeric))) << "parameter " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(BothKinds, DmpFitCostTest,
                         ::testing::Values(DmpKind::kPeriodic, DmpKind::kNonPeriodic));

// With the true α, μ, τ and arbitrary β, solving β recovers the targets exactly; with other
// α, μ it reaches the β-optimum: C_DMP falls and its β-gradient vanishes.
TEST(DmpFit, OutputWeightsSolveTheLinearLeastSquares) {
  DmpShape shape;
  shape.num_neurons = 3;
  shape.num_outputs = kOutputs;
  const Dmp dmp(shape);
  const Eigen::VectorXd times = FrameTimes();
  const Eigen::MatrixXd targets = KnownDmpTargets(3.0, 4);
  std::mt19937 rng(4);  // KnownDmpTargets's draws: the same α, μ.
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(dmp.num_parameters());
  for (int n = 0; n < 3; ++n) {
    w[dmp.log_alpha_index(n)] = std::log(1.5 + 0.5 * unit(rng));
    w[dmp.mu_index(n)] = M_PI * unit(rng);
    for (int k = 0; k < kOutputs; ++k) unit(rng);  // β left at zero.
  }
  dmp.SetTau(3.0, &w);
  ASSERT_GT(DmpFitCost(dmp, targets, times, w, nullptr), 1.0);
  SolveDmpOutputWeights(dmp, targets, times, &w);
  EXPECT_LT(DmpFitCost(dmp, targets, times, w, nullptr), 1e-20);

  const Dmp wider = FittedDmp(DmpKind::kPeriodic);
  Eigen::VectorXd v(wider.num_parameters());
  for (int i = 0; i < v.size(); ++i) v[i] = unit(rng);
  const double before = DmpFitCost(wider, targets, times, v, nullptr);
  SolveDmpOutputWeights(wider, targets, times, &v);
  Eigen::VectorXd gradient;
  const double after = DmpFitCost(wider, targets, times, v, &gradient);
  EXPECT_LT(after, before);
  for (int n = 0; n < wider.num_neurons(); ++n)
    EXPECT_LT(gradient.segment(wider.beta_index(n), kOutputs).norm(), 1e-9 * (1 + after))
        << "neuron " << n;
}

// The true frequency 2π/τ = 1.3 rad/s lies between two grid points (1.2, 1.4).
constexpr double kTrueTau = 2 * M_PI / 1.3;

// A few multi-start outer iterations with fixed targets select the basin of the true period;
// finishing the best candidate with a long L-BFGS run then reproduces the targets.
TEST(DmpFit, MultiStartRecoversAKnownDmpAndItsPeriod) {
  const Dmp dmp = FittedDmp(DmpKind::kPeriodic);
  const Eigen::MatrixXd targets = KnownDmpTargets(kTrueTau, 5);
  const Eigen::VectorXd times = FrameTimes();
  PeriodMultiStart multistart(dmp, PeriodMultiStartOptions(), dmp.InitialParameters({}));
  for (int k = 0; k <= 20; ++k) ASSERT_TRUE(multistart.Step(k, targets, times).ok());
  Eigen::VectorXd w = multistart.best();
  LbfgsOptions options;
  options.max_iterations = 3000;
  const StatusOr<MinimizerSummary> summary = FitDmp(dmp, targets, times, options, &w);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  const double initial = DmpFitCost(dmp, targets, times, dmp.InitialParameters({}), nullptr);
  EXPECT_LT(summary.value().final_cost, 1e-8 * initial) << summary.value().BriefReport();
  EXPECT_NEAR(dmp.Tau(w), kTrueTau, 1e-5 * kTrueTau);
}

// The same DMP from one far period (2π/τ = 3 rad/s, above twice the true frequency) with the
// multi-start's total L-BFGS budget (25 × 5 × 3 + 18 × 5 + 1000 ≈ 1500 iterations): the fit
// locks onto a wrong period and keeps a large residual.
TEST(DmpFit, SingleStartFromAFarPeriodStaysInAWorseLocalMinimum) {
  const Dmp dmp = FittedDmp(DmpKind::kPeriodic);
  const Eigen::MatrixXd targets = KnownDmpTargets(kTrueTau, 5);
  const Eigen::VectorXd times = FrameTimes();
  DmpInitOptions init;
  init.tau = 2 * M_PI / 3.0;
  Eigen::VectorXd w = dmp.InitialParameters(init);
  LbfgsOptions options;
  options.max_iterations = 1500;
  const StatusOr<MinimizerSummary> summary = FitDmp(dmp, targets, times, options, &w);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_GT(summary.value().final_cost, 0.1 * summary.value().initial_cost)
      << summary.value().BriefReport();
  EXPECT_GT(std::abs(dmp.Tau(w) - kTrueTau), 0.1 * kTrueTau) << "tau " << dmp.Tau(w);
}

TEST(DmpFit, RejectsMismatchedTargetsTimesAndParameters) {
  const Dmp dmp = FittedDmp(DmpKind::kPeriodic);
  const Eigen::VectorXd times = FrameTimes();
  const Eigen::VectorXd w0 = dmp.InitialParameters({});
  Eigen::VectorXd w = w0;
  const LbfgsOptions options;

  StatusOr<MinimizerSummary> summary =
      FitDmp(dmp, Eigen::MatrixXd::Zero(kFrames, kOutputs + 1), times, options, &w);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find("targets is 200 x 3"), std::string::npos)
      << summary.status().message();

  summary = FitDmp(dmp, Eigen::MatrixXd::Zero(0, kOutputs), Eigen::VectorXd(), options, &w);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find("times is empty"), std::string::npos);

  Eigen::VectorXd short_w = w0.head(5);
  summary = FitDmp(dmp, Eigen::MatrixXd::Zero(kFrames, kOutputs), times, options, &short_w);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.status().message().find("w has 5 entries"), std::string::npos);
  EXPECT_EQ(w, w0);
}

}  // namespace
}  // namespace deformplan
