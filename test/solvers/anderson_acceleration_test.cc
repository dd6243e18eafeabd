// Anderson acceleration on an affine contraction whose plain iteration is slow, as the De
// Saxcé shift's is on a sliding landing (solvers/step_contacts.cc).
#include "solvers/anderson_acceleration.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <random>

namespace deformplan {
namespace {

struct AffineMap {
  Eigen::MatrixXd matrix;  // Spectral radius 0.9.
  Eigen::VectorXd offset;
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return matrix * x + offset; }
  Eigen::VectorXd FixedPoint() const {
    const int n = static_cast<int>(offset.size());
    return (Eigen::MatrixXd::Identity(n, n) - matrix).colPivHouseholderQr().solve(offset);
  }
};

AffineMap SlowContraction(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::MatrixXd random = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return unit(rng); });
  const Eigen::MatrixXd q = random.householderQr().householderQ();
  const Eigen::VectorXd eigenvalues = Eigen::VectorXd::LinSpaced(n, -0.5, 0.9);
  return {q * eigenvalues.asDiagonal() * q.transpose(),
          Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng); })};
}

// Evaluations of G until |x − x*|∞ ≤ 1e-10, at most `limit` (memory 0: the plain iteration).
int Evaluations(const AffineMap& map, int memory, int limit) {
  const Eigen::VectorXd solution = map.FixedPoint();
  AndersonAcceleration anderson(std::max(memory, 1));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(map.offset.size());
  for (int k = 1; k <= limit; ++k) {
    const Eigen::VectorXd g = map(x);
    x = memory > 0 ? anderson.Next(x, g) : g;
    if ((x - solution).lpNorm<Eigen::Infinity>() <= 1e-10) return k;
  }
  return limit + 1;
}

TEST(AndersonAcceleration, SolvesAnAffineFixedPointInAboutNPlusOneEvaluations) {
  const int n = 6;
  const AffineMap map = SlowContraction(n);
  // The plain iteration gains 0.9 per evaluation: about 230 for 1e-10.
  EXPECT_GT(Evaluations(map, 0, 150), 150);
  // With memory ≥ n it is GMRES: n + 1 evaluations, plus rounding.
  EXPECT_LE(Evaluations(map, n, 150), n + 3);
  // A shorter memory still beats the plain iteration by far.
  EXPECT_LE(Evaluations(map, 3, 150), 40);
}

TEST(AndersonAcceleration, FirstStepIsThePlainIteration) {
  AndersonAcceleration anderson(2);
  const Eigen::Vector2d x(1, 2), g(0.5, 3);
  EXPECT_EQ(anderson.Next(x, g), g);
}

}  // namespace
}  // namespace deformplan
