// The one Jacobian check every residual uses: ceres::GradientChecker (central differences,
// an independent code path from the analytic Jacobians) at seeded random points.
#ifndef DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
#define DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_

#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

namespace deformplan {
namespace testing_util {

// Checks `cost`'s Jacobians at `parameters` (one vector per block). Reports the worst
// relative error through gtest; `relative_precision` is GradientChecker's tolerance.
inline void ExpectJacobiansMatchFiniteDifferences(const ceres::CostFunction& cost,
                                                  const std::vector<Eigen::VectorXd>& parameters,
                                                  double relative_precision = 1e-6) {
  ASSERT_EQ(parameters.size(), cost.parameter_block_sizes().size());
  std::vector<const double*> blocks;
  for (size_t b = 0; b < parameters.size(); ++b) {
    ASSERT_EQ(parameters[b].size(), cost.parameter_block_sizes()[b]) << "block " << b;
    blocks.push_back(parameters[b].data());
  }
  ceres::NumericDiffOptions options;
  options.relative_step_size = 1e-6;
  // A typed null manifold list: a bare nullptr is ambiguous in Ceres 2.1.
  const std::vector<const ceres::Manifold*> manifolds(parameters.size(), nullptr);
  ceres::GradientChecker checker(&cost, &manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(blocks.data(), relative_precision, &results);
  EXPECT_TRUE(ok) << "max relative error " << results.maximum_relative_error << "\n"
                  << results.error_log;
  // Guard against a vacuous pass: the Jacobian must not be identically zero unless the
  // numeric one is too.
  double analytic = 0, numeric = 0;
  for (size_t b = 0; b < parameters.size(); ++b) {
    analytic += results.jacobians[b].norm();
    numeric += results.numeric_jacobians[b].norm();
  }
  if (numeric > 0) {
    EXPECT_GT(analytic, 0.0) << "analytic Jacobians are all zero";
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
