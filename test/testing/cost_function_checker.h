// The one Jacobian check every residual uses: central differences of the residuals against
// the analytic Jacobians, at seeded random points.
#ifndef DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
#define DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_

#include <algorithm>
#include <random>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/types.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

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

// Checks `cost`'s analytic Jacobians at `parameters` (one vector per block) against central
// differences of its residuals (an independent code path: residuals only, never the
// Jacobians): every entry within `relative_precision` × the block's largest entry.
inline void ExpectJacobiansMatchFiniteDifferences(const ceres::CostFunction& cost,
                                                  const std::vector<Eigen::VectorXd>& parameters,
                                                  double relative_precision = 1e-6) {
  ASSERT_EQ(parameters.size(), cost.parameter_block_sizes().size());
  for (size_t b = 0; b < parameters.size(); ++b)
    ASSERT_EQ(parameters[b].size(), cost.parameter_block_sizes()[b]) << "block " << b;
  Eigen::VectorXd residuals;
  std::vector<Eigen::MatrixXd> analytic;
  ASSERT_TRUE(EvaluateCost(cost, parameters, &residuals, &analytic)) << "evaluation failed";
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
    const double scale = std::max({a.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff(), 1e-12});
    Eigen::Index row = 0, col = 0;
    const double error = (a - numeric).cwiseAbs().maxCoeff(&row, &col);
    EXPECT_LE(error, relative_precision * scale)
        << "block " << b << " entry (" << row << ", " << col << "): analytic " << a(row, col)
        << ", numeric " << numeric(row, col) << "; relative error " << error / scale
        << " against the block's largest entry " << scale;
    analytic_norm += a.norm();
    numeric_norm += numeric.norm();
  }
  // Guard against a vacuous pass: the Jacobian must not be identically zero unless the
  // numeric one is too.
  if (numeric_norm > 0) {
    EXPECT_GT(analytic_norm, 0.0) << "analytic Jacobians are all zero";
  }
}

// Uniform random vector in [-scale, scale]^size from a seeded generator.
inline Eigen::VectorXd RandomVector(int size, double scale, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) v[k] = uniform(*rng);
  return v;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
