// The one Jacobian check every residual uses: ceres::GradientChecker (central differences,
// an independent code path from the analytic Jacobians) at seeded random points.
#ifndef DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_
#define DEFORMPLAN_TEST_TESTING_COST_FUNCTION_CHECKER_H_

#include <algorithm>
#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

namespace deformplan {
namespace testing_util {

// Checks `cost`'s Jacobians at `parameters` (one vector per block) against GradientChecker's
// central differences: every entry within `relative_precision` × the block's largest entry.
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
  checker.Probe(blocks.data(), relative_precision, &results);
  // GradientChecker's own verdict divides by each entry's magnitude, which flags round-off on
  // entries that are exactly zero; compare each block relative to its largest entry instead.
  double analytic = 0, numeric = 0;
  for (size_t b = 0; b < parameters.size(); ++b) {
    const ceres::Matrix& a = results.jacobians[b];
    const ceres::Matrix& n = results.numeric_jacobians[b];
    const double scale = std::max({a.cwiseAbs().maxCoeff(), n.cwiseAbs().maxCoeff(), 1e-12});
    Eigen::Index row = 0, col = 0;
    const double error = (a - n).cwiseAbs().maxCoeff(&row, &col);
    EXPECT_LE(error, relative_precision * scale)
        << "block " << b << " entry (" << row << ", " << col << "): analytic " << a(row, col)
        << ", numeric " << n(row, col) << "; relative error " << error / scale
        << " against the block's largest entry " << scale;
    analytic += a.norm();
    numeric += n.norm();
  }
  // Guard against a vacuous pass: the Jacobian must not be identically zero unless the
  // numeric one is too.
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
