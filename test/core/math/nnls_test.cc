#include "core/math/nnls.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <numeric>
#include <random>

namespace deformplan {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(*rng);
  return m;
}

// Independent reference: the NNLS optimum is the least-squares solution on some subset of the
// columns with the others at zero; try every subset and keep the best non-negative one.
Eigen::VectorXd BruteForceNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const int m = static_cast<int>(a.cols());
  Eigen::VectorXd best = Eigen::VectorXd::Zero(m);
  double best_cost = b.squaredNorm();
  for (int mask = 1; mask < (1 << m); ++mask) {
    std::vector<int> cols;
    for (int i = 0; i < m; ++i)
      if (mask & (1 << i)) cols.push_back(i);
    Eigen::MatrixXd a_p(a.rows(), static_cast<Eigen::Index>(cols.size()));
    for (size_t i = 0; i < cols.size(); ++i) a_p.col(i) = a.col(cols[i]);
    const Eigen::VectorXd z = a_p.colPivHouseholderQr().solve(b);
    if ((z.array() < 0).any()) continue;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m);
    for (size_t i = 0; i < cols.size(); ++i) x(cols[i]) = z(i);
    const double cost = (a * x - b).squaredNorm();
    if (cost < best_cost) best_cost = cost, best = x;
  }
  return best;
}

TEST(Nnls, MatchesExhaustiveSubsetSearch) {
  std::mt19937_64 rng(7);
  int constrained = 0;  // Trials whose optimum has a zero entry, i.e. a bound is active.
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd a = RandomMatrix(12, 7, &rng);
    const Eigen::VectorXd b = RandomMatrix(12, 1, &rng);
    NnlsSummary summary;
    const Eigen::VectorXd x = SolveNnls(a, b, &summary);
    const Eigen::VectorXd reference = BruteForceNnls(a, b);
    EXPECT_TRUE(summary.converged) << "trial " << trial;
    EXPECT_TRUE((x.array() >= 0).all()) << "trial " << trial;
    EXPECT_LT((x - reference).norm(), 1e-9) << "trial " << trial << "\n"
                                            << x.transpose() << "\n"
                                            << reference.transpose();
    if ((reference.array() == 0).any()) ++constrained;
  }
  EXPECT_GE(constrained, 10);
}

TEST(Nnls, FeasibleUnconstrainedSolutionIsReturnedAsIs) {
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd a = RandomMatrix(10, 4, &rng);
  const Eigen::VectorXd x_true = (Eigen::VectorXd(4) << 0.5, 1.0, 2.0, 0.25).finished();
  const Eigen::VectorXd x = SolveNnls(a, a * x_true);
  EXPECT_LT((x - x_true).norm(), 1e-10);
}

TEST(Nnls, WarmStartFromAnySupportReachesTheSameOptimum) {
  std::mt19937_64 rng(11);
  const Eigen::MatrixXd a = RandomMatrix(15, 6, &rng);
  const Eigen::VectorXd b = RandomMatrix(15, 1, &rng);
  const Eigen::VectorXd reference = BruteForceNnls(a, b);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(6);  // Every entry starts passive.
  const NnlsSummary summary = SolveNnlsNormal(a.transpose() * a, a.transpose() * b, &x);
  EXPECT_TRUE(summary.converged);
  EXPECT_LT((x - reference).norm(), 1e-9);
}

TEST(Nnls, DuplicatedColumnsDoNotStall) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd base = RandomMatrix(8, 3, &rng);
  Eigen::MatrixXd a(8, 6);
  a << base, base, 2.0 * base.col(0), base.col(2);  // Exact copies and a scaled copy.
  const Eigen::VectorXd b = base * Eigen::Vector3d(1.0, 2.0, 3.0);
  NnlsSummary summary;
  const Eigen::VectorXd x = SolveNnls(a, b, &summary);
  EXPECT_TRUE(summary.converged);
  EXPECT_TRUE((x.array() >= 0).all());
  EXPECT_LT((a * x - b).norm(), 1e-9 * b.norm());
}

// Optimality of min_{x ≥ 0} ½|b − Ax|² + λ Σ p_k x_k: a_kᵀr = λ p_k where x_k > 0, ≤ where 0.
TEST(NonNegativeLassoCd, SatisfiesOptimalityConditions) {
  std::mt19937_64 rng(13);
  Eigen::MatrixXd a = RandomMatrix(30, 20, &rng);
  a.colwise().normalize();
  const Eigen::VectorXd b = RandomMatrix(30, 1, &rng);
  Eigen::VectorXd penalty(20);
  std::uniform_real_distribution<double> uniform(0.2, 1.0);
  for (int k = 0; k < 20; ++k) penalty(k) = uniform(rng);
  const double lambda = 0.1 * (a.transpose() * b).maxCoeff();
  std::vector<int> columns(20);
  std::iota(columns.begin(), columns.end(), 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20), residual = b;
  const NnlsSummary summary =
      SolveNonNegativeLassoCd(a, columns, lambda, penalty, 10000, 1e-12, &x, &residual);
  ASSERT_TRUE(summary.converged);
  EXPECT_LT((residual - (b - a * x)).norm(), 1e-10);  // The kept residual is consistent.
  const Eigen::VectorXd c = a.transpose() * residual;
  int active = 0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_GE(x(k), 0.0);
    if (x(k) > 0) {
      ++active;
      EXPECT_NEAR(c(k), lambda * penalty(k), 1e-8) << "item " << k;
    } else {
      EXPECT_LE(c(k), lambda * penalty(k) + 1e-8) << "item " << k;
    }
  }
  EXPECT_GT(active, 0);
  EXPECT_LT(active, 20);  // The penalty is strong enough to zero some items.
}

TEST(NonNegativeLassoCd, WithoutPenaltyAgreesWithNnls) {
  std::mt19937_64 rng(17);
  Eigen::MatrixXd a = RandomMatrix(25, 6, &rng);
  a.colwise().normalize();
  const Eigen::VectorXd b = RandomMatrix(25, 1, &rng);
  std::vector<int> columns(6);
  std::iota(columns.begin(), columns.end(), 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), residual = b;
  SolveNonNegativeLassoCd(a, columns, 0.0, Eigen::VectorXd::Ones(6), 100000, 1e-14, &x, &residual);
  EXPECT_LT((x - BruteForceNnls(a, b)).norm(), 1e-8);
}

TEST(NonNegativeLassoCd, LeavesColumnsOutsideTheSubsetAtZero) {
  std::mt19937_64 rng(19);
  Eigen::MatrixXd a = RandomMatrix(10, 5, &rng);
  a.colwise().normalize();
  const Eigen::VectorXd b = a * Eigen::VectorXd::Ones(5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5), residual = b;
  SolveNonNegativeLassoCd(a, {1, 3}, 0.0, Eigen::VectorXd::Ones(5), 1000, 1e-12, &x, &residual);
  EXPECT_EQ(x(0), 0.0);
  EXPECT_EQ(x(2), 0.0);
  EXPECT_EQ(x(4), 0.0);
  EXPECT_GT(x(1) + x(3), 0.0);
}

}  // namespace
}  // namespace deformplan
