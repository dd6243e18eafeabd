// The one Jacobian check every residual uses: central differences of the residuals against
// the analytic Jacobians, at seeded random points, and no block's Jacobian zero unless declared.
#ifndef DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
#define DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/types.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

#include "test/testing/seeded_random.h"  // RandomVector, for the callers' random points.

namespace deformplan {
namespace testing_util {

// Evaluates `cost` at `blocks`; fills the residuals and, when `jacobians` is non-null, one
// row-major (residuals × block size) Jacobian per block.
inline bool EvaluateCost(const ceres::CostFunction& cost, const std::vector<Eigen::VectorXd>& blocks,
                         Eigen::VectorXd* residuals, std::vector<Eigen::MatrixXd>* jacobians) {
  std::vector<const double*> pointers;
  for (const Eigen::VectorXd& block : blocks) pointers.push_back(block.data());
  residuals->resize(cost.num_residuals());
  if (jacobians == nullptr) return cost.Evaluate(pointers.data(), residuals->data(), nullptr);
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> rows;
  std::vector<double*> jacobian_pointers;
  for (const Eigen::VectorXd& block : blocks)
    rows.emplace_back(cost.num_residuals(), block.size());
  for (auto& m : rows) jacobian_pointers.push_back(m.data());
  if (!cost.Evaluate(pointers.data(), residuals->data(), jacobian_pointers.data())) return false;
  jacobians->assign(rows.begin(), rows.end());
  return true;
}

// What ExpectJacobiansMatchFiniteDifferences accepts.
struct JacobianCheckOptions {
  // Every analytic entry within this × the block's largest entry of the numeric one.
  double relative_precision = 1e-6;
  // Blocks whose Jacobian is zero at the checked point by design (e.g. a hinge that is inactive
  // there, or a block the term does not depend on). Every other block must have a non-zero
  // numeric Jacobian, so that a term whose residual wrongly ignores a block, and whose analytic
  // Jacobian is therefore zero too, does not pass as "analytic = numeric = 0". A declared block
  // must be zero, so declarations cannot hide a live block.
  std::vector<int> zero_blocks;
  // A numeric block is zero when its largest entry is at most this × max(1, |r|_∞): central
  // differences of a residual that does not move are exactly zero or at rounding level
  // (about 1e-16 |r| / 1e-6 step), far below any derivative a test means to check.
  double zero_tolerance = 1e-8;
};

// Checks `cost`'s analytic Jacobians at `parameters` (one vector per block) against central
// differences of its residuals (an independent code path: residuals only, never the
// Jacobians): every entry within `relative_precision` × the block's largest entry; and that
// each block not declared in `zero_blocks` has a non-zero numeric Jacobian (see above).
inline void ExpectJacobiansMatchFiniteDifferences(const ceres::CostFunction& cost,
                                                  const std::vector<Eigen::VectorXd>& parameters,
                                                  const JacobianCheckOptions& options) {
  ASSERT_EQ(parameters.size(), cost.parameter_block_sizes().size());
  for (size_t b = 0; b < parameters.size(); ++b)
    ASSERT_EQ(parameters[b].size(), cost.parameter_block_sizes()[b]) << "block " << b;
  for (int b : options.zero_blocks)
    ASSERT_TRUE(b >= 0 && b < static_cast<int>(parameters.size())) << "zero block " << b;
  Eigen::VectorXd residuals;
  std::vector<Eigen::MatrixXd> analytic;
  ASSERT_TRUE(EvaluateCost(cost, parameters, &residuals, &analytic)) << "evaluation failed";
  const double zero_level =
      options.zero_tolerance *
      std::max(1.0, residuals.size() > 0 ? residuals.cwiseAbs().maxCoeff() : 0.0);
  double analytic_norm = 0, numeric_norm = 0;
  for (size_t b = 0; b < parameters.size(); ++b) {
    Eigen::MatrixXd numeric(cost.num_residuals(), parameters[b].size());
    for (Eigen::Index k = 0; k < parameters[b].size(); ++k) {
      const double step = 1e-6 * std::max(1.0, std::abs(parameters[b][k]));
      std::vector<Eigen::VectorXd> plus = parameters, minus = parameters;
      plus[b][k] += step;
      minus[b][k] -= step;
      Eigen::VectorXd r_plus, r_minus;
      ASSERT_TRUE(EvaluateCost(cost, plus, &r_plus, nullptr));
      ASSERT_TRUE(EvaluateCost(cost, minus, &r_minus, nullptr));
      numeric.col(k) = (r_plus - r_minus) / (2.0 * step);
    }
    const Eigen::MatrixXd& a = analytic[b];
    const double numeric_max = numeric.size() > 0 ? numeric.cwiseAbs().maxCoeff() : 0.0;
    const double analytic_max = a.size() > 0 ? a.cwiseAbs().maxCoeff() : 0.0;
    const double scale = std::max({analytic_max, numeric_max, 1e-12});
    Eigen::Index row = 0, col = 0;
    const double error = a.size() > 0 ? (a - numeric).cwiseAbs().maxCoeff(&row, &col) : 0.0;
    EXPECT_LE(error, options.relative_precision * scale)
        << "block " << b << " entry (" << row << ", " << col << "): analytic " << a(row, col)
        << ", numeric " << numeric(row, col) << "; relative error " << error / scale
        << " against the block's largest entry " << scale;
    const bool declared_zero = std::find(options.zero_blocks.begin(), options.zero_blocks.end(),
                                         static_cast<int>(b)) != options.zero_blocks.end();
    if (declared_zero) {
      EXPECT_LE(numeric_max, zero_level)
          << "block " << b << " is declared zero but its numeric Jacobian reaches " << numeric_max;
    } else {
      EXPECT_GT(numeric_max, zero_level)
          << "block " << b << ": the numeric Jacobian is zero (largest entry " << numeric_max
          << ", analytic " << analytic_max
          << "); a residual that ignores this block passes the comparison vacuously. Check "
             "at a point where the block matters, or declare it in zero_blocks";
    }
    analytic_norm += a.norm();
    numeric_norm += numeric.norm();
  }
  // Guard against a vacuous pass: the Jacobian must not be identically zero unless the
  // numeric one is too.
  if (numeric_norm > 0) {
    EXPECT_GT(analytic_norm, 0.0) << "analytic Jacobians are all zero";
  }
}

// The same with only a precision: every block must have a non-zero numeric Jacobian.
inline void ExpectJacobiansMatchFiniteDifferences(const ceres::CostFunction& cost,
                                                  const std::vector<Eigen::VectorXd>& parameters,
                                                  double relative_precision = 1e-6) {
  JacobianCheckOptions options;
  options.relative_precision = relative_precision;
  ExpectJacobiansMatchFiniteDifferences(cost, parameters, options);
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
