#include "core/control/dmp.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

// Random parameters away from the small-β initialization, so every derivative is O(1).
Eigen::VectorXd RandomParameters(const Dmp& dmp, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd w(dmp.num_parameters());
  for (int i = 0; i < w.size(); ++i) w[i] = unit(rng);
  for (int n = 0; n < dmp.num_neurons(); ++n) w[dmp.mu_index(n)] *= 3.0;
  return w;
}

DmpShape Shape(DmpKind kind) {
  DmpShape shape;
  shape.kind = kind;
  shape.num_neurons = 5;
  shape.num_outputs = 3;
  shape.t_end = 2.5;
  return shape;
}

class DmpDerivativeTest : public ::testing::TestWithParam<DmpKind> {};

TEST_P(DmpDerivativeTest, JacobianMatchesCentralDifferences) {
  const Dmp dmp(Shape(GetParam()));
  constexpr double kStep = 1e-6;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const Eigen::VectorXd w = RandomParameters(dmp, seed);
    const double t = 0.37 * seed;
    const Eigen::MatrixXd jacobian = dmp.Jacobian(w, t);
    ASSERT_EQ(jacobian.rows(), dmp.num_outputs());
    ASSERT_EQ(jacobian.cols(), dmp.num_parameters());
    for (int j = 0; j < dmp.num_parameters(); ++j) {
      Eigen::VectorXd plus = w, minus = w;
      plus[j] += kStep;
      minus[j] -= kStep;
      const Eigen::VectorXd numeric = (dmp.Value(plus, t) - dmp.Value(minus, t)) / (2 * kStep);
      EXPECT_LT((jacobian.col(j) - numeric).norm(), 1e-7 * (1.0 + numeric.norm()))
          << "seed " << seed << " parameter " << j << "\nanalytic " << jacobian.col(j).transpose()
          << "\nnumeric  " << numeric.transpose();
    }
  }
}

TEST_P(DmpDerivativeTest, TimeDerivativeMatchesCentralDifferences) {
  const Dmp dmp(Shape(GetParam()));
  constexpr double kStep = 1e-6;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const Eigen::VectorXd w = RandomParameters(dmp, seed);
    for (const double t : {0.0, 0.8, 2.1, 4.4}) {
      const Eigen::VectorXd numeric =
          (dmp.Value(w, t + kStep) - dmp.Value(w, t - kStep)) / (2 * kStep);
      EXPECT_LT((dmp.TimeDerivative(w, t) - numeric).norm(), 1e-7 * (1.0 + numeric.norm()))
          << "seed " << seed << " t " << t;
    }
  }
}

TEST_P(DmpDerivativeTest, JacobianTransposeProductMatchesJacobian) {
  const Dmp dmp(Shape(GetParam()));
  const Eigen::VectorXd w = RandomParameters(dmp, 7);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(dmp.num_outputs(), -1.0, 2.0);
  const Eigen::VectorXd offset = Eigen::VectorXd::Constant(dmp.num_parameters(), 0.5);
  Eigen::VectorXd gradient = offset;
  dmp.AddJacobianTransposeProduct(w, 1.3, v, gradient);
  const Eigen::VectorXd expected = offset + dmp.Jacobian(w, 1.3).transpose() * v;
  EXPECT_LT((gradient - expected).norm(), 1e-12 * (1.0 + expected.norm()));
}

INSTANTIATE_TEST_SUITE_P(BothKinds, DmpDerivativeTest,
                         ::testing::Values(DmpKind::kPeriodic, DmpKind::kNonPeriodic));

TEST(Dmp, PeriodicOutputRepeatsWithPeriodTau) {
  const Dmp dmp(Shape(DmpKind::kPeriodic));
  Eigen::VectorXd w = RandomParameters(dmp, 3);
  dmp.SetTau(1.7, &w);
  EXPECT_DOUBLE_EQ(dmp.Tau(w), 1.7);
  for (const double t : {0.0, 0.3, 1.1, 5.0}) {
    const Eigen::VectorXd value = dmp.Value(w, t);
    EXPECT_LT((dmp.Value(w, t + 1.7) - value).norm(), 1e-12 * (1.0 + value.norm()));
    EXPECT_LT((dmp.Value(w, t + 3 * 1.7) - value).norm(), 1e-12 * (1.0 + value.norm()));
    // Not trivially constant: half a period later the output differs.
    EXPECT_GT((dmp.Value(w, t + 0.85) - value).norm(), 1e-3);
  }
}

TEST(Dmp, ValueIsTheWeightedSumOfNeurons) {
  // One neuron, hand-computed: β exp(α (cos(2π t/τ − μ) − 1)).
  DmpShape shape;
  shape.num_neurons = 1;
  shape.num_outputs = 2;
  const Dmp dmp(shape);
  Eigen::VectorXd w(dmp.num_parameters());
  w << std::log(2.0), 0.5, 3.0, -1.0, std::log(4.0);
  const double phi = std::exp(2.0 * (std::cos(2 * M_PI * 1.0 / 4.0 - 0.5) - 1.0));
  EXPECT_NEAR(dmp.Value(w, 1.0)[0], 3.0 * phi, 1e-14);
  EXPECT_NEAR(dmp.Value(w, 1.0)[1], -1.0 * phi, 1e-14);
}

TEST(Dmp, InitialParametersAreUniformInPhaseAndSmall) {
  const Dmp dmp(Shape(DmpKind::kPeriodic));
  DmpInitOptions options;
  options.tau = 2.0;
  const Eigen::VectorXd w = dmp.InitialParameters(options);
  for (int n = 0; n < dmp.num_neurons(); ++n) {
    EXPECT_DOUBLE_EQ(w[dmp.mu_index(n)], 2 * M_PI * n / dmp.num_neurons());
    EXPECT_LE(std::abs(w[dmp.log_alpha_index(n)]), options.alpha_spread);
    for (int k = 0; k < dmp.num_outputs(); ++k)
      EXPECT_LE(std::abs(w[dmp.beta_index(n) + k]), options.beta_scale);
  }
  EXPECT_DOUBLE_EQ(dmp.Tau(w), 2.0);
  // The seed decides the draw.
  EXPECT_EQ(w, dmp.InitialParameters(options));
  options.seed = 1;
  EXPECT_NE(w, dmp.InitialParameters(options));
}

TEST(Dmp, RejectsInvalidShapes) {
  std::string why;
  DmpShape shape;
  shape.num_neurons = 0;
  EXPECT_FALSE(shape.IsValid(&why));
  EXPECT_NE(why.find("num_neurons"), std::string::npos);
  shape = DmpShape();
  shape.num_outputs = 0;
  EXPECT_FALSE(shape.IsValid(&why));
  EXPECT_NE(why.find("num_outputs"), std::string::npos);
  shape = DmpShape();
  shape.kind = DmpKind::kNonPeriodic;
  shape.t_end = 0.0;
  EXPECT_FALSE(shape.IsValid(&why));
  EXPECT_NE(why.find("t_end"), std::string::npos);
}

TEST(Dmp, RejectsInvalidInitOptions) {
  std::string why;
  DmpInitOptions options;
  options.tau = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("tau"), std::string::npos);
  options = DmpInitOptions();
  options.alpha = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("alpha"), std::string::npos);
  options = DmpInitOptions();
  options.alpha_spread = -0.1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("alpha_spread"), std::string::npos);
  options = DmpInitOptions();
  options.beta_scale = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("beta_scale"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
