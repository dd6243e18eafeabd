#include "residuals/linear_task_residual.h"

#include <cmath>

#include <glog/logging.h>

namespace deformplan {
namespace {

// S = the 3 × n selector of the 3-block starting at `offset`.
Eigen::MatrixXd BlockSelector(const FrameLayout& layout, int offset) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(3, layout.dof());
  s.middleCols(offset, 3).setIdentity();
  return s;
}

}  // namespace

LinearTaskResidual::LinearTaskResidual(Eigen::MatrixXd selection,
                                       std::vector<double> coefficients,
                                       Eigen::VectorXd target, double weight)
    : selection_(std::move(selection)),
      coefficients_(std::move(coefficients)),
      target_(std::move(target)),
      sqrt_weight_(std::sqrt(weight)) {
  CHECK_GE(weight, 0.0);
  CHECK_EQ(selection_.rows(), target_.size());
  CHECK(!coefficients_.empty());
  set_num_residuals(static_cast<int>(target_.size()));
  for (size_t b = 0; b < coefficients_.size(); ++b)
    mutable_parameter_block_sizes()->push_back(static_cast<int>(selection_.cols()));
}

bool LinearTaskResidual::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  const Eigen::Index m = selection_.rows(), n = selection_.cols();
  Eigen::VectorXd sum = -target_;
  for (size_t b = 0; b < coefficients_.size(); ++b)
    sum.noalias() += coefficients_[b] * selection_ * Eigen::Map<const Eigen::VectorXd>(parameters[b], n);
  Eigen::Map<Eigen::VectorXd>(residuals, m) = sqrt_weight_ * sum;
  if (jacobians == nullptr) return true;
  for (size_t b = 0; b < coefficients_.size(); ++b)
    if (jacobians[b] != nullptr)
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[b], m, n) = (sqrt_weight_ * coefficients_[b]) * selection_;
  return true;
}

std::unique_ptr<ceres::CostFunction> MakeComTargetResidual(const FrameLayout& layout,
                                                           const Eigen::Vector3d& point,
                                                           double weight) {
  return std::make_unique<LinearTaskResidual>(BlockSelector(layout, layout.c()),
                                              std::vector<double>{1.0}, point, weight);
}

std::unique_ptr<ceres::CostFunction> MakeComVelocityResidual(const FrameLayout& layout,
                                                             const Eigen::Vector3d& velocity,
                                                             double time_step, double weight) {
  CHECK_GT(time_step, 0.0);
  return std::make_unique<LinearTaskResidual>(BlockSelector(layout, layout.c()),
                                              std::vector<double>{1.0 / time_step, -1.0 / time_step},
                                              velocity, weight);
}

std::unique_ptr<ceres::CostFunction> MakeHeightResidual(const FrameLayout& layout,
                                                        const Eigen::Vector3d& up,
                                                        double height, double weight) {
  CHECK_LT(std::abs(up.norm() - 1.0), 1e-9) << "up must be a unit vector";
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(1, layout.dof());
  s.middleCols(layout.c(), 3) = up.transpose();
  return std::make_unique<LinearTaskResidual>(s, std::vector<double>{1.0},
                                              Eigen::VectorXd::Constant(1, height), weight);
}

}  // namespace deformplan
