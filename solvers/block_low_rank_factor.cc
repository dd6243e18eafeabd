#include "solvers/block_low_rank_factor.h"

#include <glog/logging.h>

namespace deformplan {

bool BlockLowRankFactor::Compute(const std::vector<Eigen::Matrix3d>& blocks,
                                 const Eigen::MatrixXd& u) {
  const int k = static_cast<int>(blocks.size());
  CHECK_EQ(u.rows(), 3 * k);
  blocks_.resize(k);
  for (int j = 0; j < k; ++j) {
    blocks_[j].compute(blocks[j]);
    if (blocks_[j].info() != Eigen::Success) return false;
  }
  u_ = u;
  block_solved_u_.resize(u.rows(), u.cols());
  // A rank-0 update has no columns to solve for (and the rows of an empty matrix must not be
  // addressed: its data is null, UBSan).
  if (u.cols() > 0)
    for (int j = 0; j < k; ++j)
      block_solved_u_.middleRows<3>(3 * j) = blocks_[j].solve(u.middleRows<3>(3 * j));
  Eigen::MatrixXd capacitance = Eigen::MatrixXd::Identity(u.cols(), u.cols());
  capacitance.noalias() += u.transpose() * block_solved_u_;
  capacitance_.compute(capacitance);
  return capacitance_.info() == Eigen::Success;
}

Eigen::VectorXd BlockLowRankFactor::SolveBlocks(const Eigen::VectorXd& rhs) const {
  Eigen::VectorXd out(rhs.size());
  for (size_t j = 0; j < blocks_.size(); ++j)
    out.segment<3>(3 * j) = blocks_[j].solve(rhs.segment<3>(3 * j));
  return out;
}

Eigen::VectorXd BlockLowRankFactor::Solve(const Eigen::VectorXd& rhs) const {
  CHECK_EQ(rhs.size(), 3 * static_cast<Eigen::Index>(blocks_.size()));
  Eigen::VectorXd out = SolveBlocks(rhs);
  if (u_.cols() == 0) return out;
  const Eigen::VectorXd coefficients = capacitance_.solve(u_.transpose() * out);
  out.noalias() -= block_solved_u_ * coefficients;
  return out;
}

}  // namespace deformplan
