#include "solvers/block_low_rank_factor.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace deformplan {
namespace {

Eigen::MatrixXd Random(int rows, int cols, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return uniform(*rng); });
}

// Random SPD blocks with condition numbers up to ~1e4, so the capacitance matrix is not trivial.
std::vector<Eigen::Matrix3d> RandomBlocks(int k, std::mt19937* rng) {
  std::vector<Eigen::Matrix3d> blocks(k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Matrix3d q = Eigen::HouseholderQR<Eigen::MatrixXd>(Random(3, 3, rng)).householderQ();
    const Eigen::Vector3d eigenvalues(1e-4, 0.5 + Random(1, 1, rng)(0) * 0.4, 2);
    blocks[j] = q * eigenvalues.asDiagonal() * q.transpose();
  }
  return blocks;
}

Eigen::MatrixXd Dense(const std::vector<Eigen::Matrix3d>& blocks, const Eigen::MatrixXd& u) {
  Eigen::MatrixXd m = u * u.transpose();
  for (size_t j = 0; j < blocks.size(); ++j) m.block<3, 3>(3 * j, 3 * j) += blocks[j];
  return m;
}

TEST(BlockLowRankFactor, SolvesLikeTheDenseCholesky) {
  std::mt19937 rng(29);
  for (const int k : {1, 4, 30}) {
    for (const int p : {0, 1, 6, 3 * k - 1}) {
      const std::vector<Eigen::Matrix3d> blocks = RandomBlocks(k, &rng);
      const Eigen::MatrixXd u = 3 * Random(3 * k, p, &rng);
      BlockLowRankFactor factor;
      ASSERT_TRUE(factor.Compute(blocks, u));
      const Eigen::VectorXd rhs = Random(3 * k, 1, &rng);
      const Eigen::MatrixXd m = Dense(blocks, u);
      const Eigen::VectorXd expected = m.llt().solve(rhs);
      const Eigen::VectorXd x = factor.Solve(rhs);
      // Backward error of the solve, relative to |M| |x|.
      EXPECT_LE((m * x - rhs).norm(), 1e-10 * m.norm() * x.norm()) << "k " << k << ", p " << p;
      EXPECT_LE((x - expected).norm(), 1e-6 * expected.norm()) << "k " << k << ", p " << p;
    }
  }
}

TEST(BlockLowRankFactor, RefusesAnIndefiniteBlock) {
  std::mt19937 rng(31);
  std::vector<Eigen::Matrix3d> blocks = RandomBlocks(3, &rng);
  blocks[1](2, 2) = -1;
  BlockLowRankFactor factor;
  EXPECT_FALSE(factor.Compute(blocks, Random(9, 2, &rng)));
}

}  // namespace
}  // namespace deformplan
