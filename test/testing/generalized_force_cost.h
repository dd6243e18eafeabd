// Wraps a GeneralizedForce as a cost function (residuals Q, blocks [p_{i+1}, p_i]) so that the
// shared checker can compare its analytic derivatives with central differences.
#ifndef DEFORMPLAN_TEST_TESTING_GENERALIZED_FORCE_COST_H_
#define DEFORMPLAN_TEST_TESTING_GENERALIZED_FORCE_COST_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "core/model/generalized_force.h"

namespace deformplan {
namespace testing_util {

class GeneralizedForceCost final : public ceres::CostFunction {
 public:
  GeneralizedForceCost(const GeneralizedForce& force, int dof) : force_(force), dof_(dof) {
    set_num_residuals(dof);
    mutable_parameter_block_sizes()->assign(2, dof);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::VectorXd next = Eigen::Map<const Eigen::VectorXd>(parameters[0], dof_);
    const Eigen::VectorXd now = Eigen::Map<const Eigen::VectorXd>(parameters[1], dof_);
    Eigen::VectorXd q;
    Eigen::MatrixXd d_next, d_now;
    const bool want = jacobians != nullptr;
    force_.Evaluate(next, now, &q, want ? &d_next : nullptr, want ? &d_now : nullptr);
    Eigen::Map<Eigen::VectorXd>(residuals, dof_) = q;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    if (want && jacobians[0] != nullptr) Eigen::Map<RowMajor>(jacobians[0], dof_, dof_) = d_next;
    if (want && jacobians[1] != nullptr) Eigen::Map<RowMajor>(jacobians[1], dof_, dof_) = d_now;
    return true;
  }

 private:
  const GeneralizedForce& force_;
  int dof_;
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_GENERALIZED_FORCE_COST_H_
