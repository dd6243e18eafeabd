#include "solvers/anderson_acceleration.h"

#include <Eigen/QR>
#include <glog/logging.h>

namespace deformplan {

AndersonAcceleration::AndersonAcceleration(int memory) : memory_(memory) {
  CHECK_GE(memory, 1);
}

Eigen::VectorXd AndersonAcceleration::Next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  CHECK_EQ(x.size(), g.size());
  const Eigen::VectorXd f = g - x;
  if (last_residual_.size() > 0) {
    CHECK_EQ(last_residual_.size(), f.size());
    residual_differences_.push_back(f - last_residual_);
    value_differences_.push_back(g - last_value_);
    if (static_cast<int>(residual_differences_.size()) > memory_) {
      residual_differences_.erase(residual_differences_.begin());
      value_differences_.erase(value_differences_.begin());
    }
  }
  last_residual_ = f;
  last_value_ = g;
  const int m = static_cast<int>(residual_differences_.size());
  if (m == 0) return g;
  Eigen::MatrixXd df(f.size(), m), dg(f.size(), m);
  for (int i = 0; i < m; ++i) {
    df.col(i) = residual_differences_[i];
    dg.col(i) = value_differences_[i];
  }
  // Rank-revealing: two nearly equal residual differences must not blow up γ.
  const Eigen::VectorXd gamma = df.completeOrthogonalDecomposition().solve(f);
  return g - dg * gamma;
}

}  // namespace deformplan
