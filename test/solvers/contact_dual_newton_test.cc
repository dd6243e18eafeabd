// The contact problem's dual Newton (solvers/contact_dual_newton.h): its derivatives against
// finite differences, and its forces against the interior-point QCQP (an independent solver)
// on random contact problems of the forward simulator's shape (3K > m).
#include "solvers/contact_dual_newton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solvers/friction_cone_projection.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {
namespace {

Eigen::Vector3d RandomUnit(std::mt19937* rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng)).normalized();
}

// K contacts on tilted normals, U with m < 3K columns scaled to a unit mean diagonal of
// U Uᵀ (as the simulator scales it), an offset pushing some contacts in, pulling others
// away and shearing all of them.
ContactDualProblem RandomProblem(int k, int m, double compliance, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  ContactDualProblem problem;
  problem.factor = Eigen::MatrixXd::NullaryExpr(3 * k, m, [&] { return normal(*rng); });
  problem.factor /= std::sqrt(problem.factor.squaredNorm() / (3 * k));
  problem.normals.resize(3, k);
  problem.offset.resize(3 * k);
  for (int j = 0; j < k; ++j) {
    problem.normals.col(j) = (Eigen::Vector3d::UnitZ() + 0.3 * RandomUnit(rng)).normalized();
    problem.offset.segment<3>(3 * j) = Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng));
  }
  problem.friction = 0.6;
  problem.compliance = compliance;
  return problem;
}

TEST(FrictionConeProjection, JacobianMatchesFiniteDifferencesInEveryRegion) {
  std::mt19937 rng(5);
  const double mu = 0.7, step = 1e-6;
  const Eigen::Vector3d n = RandomUnit(&rng);
  int regions[3] = {0, 0, 0};  // inside, polar, boundary
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Vector3d w = 2.0 * RandomUnit(&rng);
    const FrictionConeProjection p = ProjectOntoFrictionCone(w, n, mu);
    const double w_n = n.dot(w), t = (w - n * w_n).norm();
    ++regions[t <= mu * w_n ? 0 : (mu * t <= -w_n ? 1 : 2)];
    // The projection lies in K and w − Π ⊥ Π (Moreau).
    const double f_n = n.dot(p.point);
    EXPECT_LE((p.point - n * f_n).norm(), mu * f_n + 1e-12);
    EXPECT_NEAR((w - p.point).dot(p.point), 0.0, 1e-12);
    Eigen::Matrix3d numeric;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d e = step * Eigen::Vector3d::Unit(c);
      numeric.col(c) = (ProjectOntoFrictionCone(w + e, n, mu).point -
                        ProjectOntoFrictionCone(w - e, n, mu).point) / (2 * step);
    }
    EXPECT_LT((numeric - p.jacobian).lpNorm<Eigen::Infinity>(), 1e-7) << "trial " << trial;
  }
  for (int r : regions) EXPECT_GT(r, 5);  // Every region was checked.
}

TEST(ContactDual, GradientAndHessianMatchFiniteDifferences) {
  std::mt19937 rng(7);
  // A large compliance keeps φ's curvature moderate, so central differences resolve it.
  const ContactDualProblem problem = RandomProblem(6, 5, 0.3, &rng);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(5, [&] { return normal(rng); });
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  EvaluateContactDual(problem, x, &gradient, &hessian, nullptr);
  const double step = 1e-6;
  for (int c = 0; c < 5; ++c) {
    const Eigen::VectorXd e = step * Eigen::VectorXd::Unit(5, c);
    Eigen::VectorXd g_plus, g_minus;
    const double plus = EvaluateContactDual(problem, x + e, &g_plus, nullptr, nullptr);
    const double minus = EvaluateContactDual(problem, x - e, &g_minus, nullptr, nullptr);
    EXPECT_NEAR((plus - minus) / (2 * step), gradient[c], 1e-6 * (1 + std::abs(gradient[c])));
    EXPECT_LT(((g_plus - g_minus) / (2 * step) - hessian.col(c)).lpNorm<Eigen::Infinity>(),
              1e-5 * (1 + hessian.lpNorm<Eigen::Infinity>()))
        << "column " << c;
  }
}

// The dual's forces against SolveQcqp on min ½ fᵀ(U Uᵀ + ε I) f + cᵀf over the cones, from a
// cold start (x = 0, so by continuation from ε_0 = 0.1). At ε = 1e-4, with the QCQP at
// tolerances 1e-11, the generalized forces Uᵀf agree to 1e-6 relative. (At its default 1e-9
// its gap leaves f about √1e-9 = 3e-5 relative in weakly curved directions: measured, Uᵀf
// then differed from the dual's by up to 3e-6 relative whatever the dual's tolerance, and
// agreed once the QCQP's were tightened.) At the simulator's ε = 1e-9 one of these problems
// (trial 9) ends the QCQP in a numerical error and is not solved by the dual within 50
// steps either, so the comparison is made where both are reliable.
TEST(ContactDual, AgreesWithTheInteriorPointQcqpOnWellConditionedRandomProblems) {
  const double compliance = 1e-4;
  QcqpSettings settings;
  settings.feasibility_tolerance = settings.gap_tolerance = 1e-11;
  settings.max_iterations = 200;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int k = 2 + trial, m = 3 + trial % 11;  // 3K from 6 to 63 against m ≤ 13.
    const ContactDualProblem problem = RandomProblem(k, m, compliance, &rng);
    Eigen::MatrixXd delassus = problem.factor * problem.factor.transpose();
    delassus.diagonal().array() += compliance;
    const StatusOr<QcqpProblem> qcqp =
        QcqpProblem::Create(QcqpHessian::Dense(delassus), problem.offset, problem.normals,
                            Eigen::VectorXd::Constant(k, problem.friction));
    ASSERT_TRUE(qcqp.ok()) << qcqp.status().message();
    const StatusOr<QcqpResult> reference = SolveQcqp(qcqp.value(), settings);
    ASSERT_TRUE(reference.ok());
    ASSERT_EQ(reference.value().status, QcqpStatus::kSolved) << "trial " << trial;

    const ContactDualResult dual = SolveContactDualByContinuation(
        problem, ContactDualPoint::Zero(m), Eigen::MatrixXd::Identity(m, m), 1e-7, 50, 1e-1, 10);
    ASSERT_TRUE(dual.converged) << "trial " << trial << " after " << dual.iterations;
    const Eigen::VectorXd& f = dual.forces;
    const Eigen::VectorXd generalized = problem.factor.transpose() * f;
    const Eigen::VectorXd expected = problem.factor.transpose() * reference.value().forces;
    EXPECT_LT((generalized - expected).lpNorm<Eigen::Infinity>(),
              1e-6 * std::max(1.0, expected.lpNorm<Eigen::Infinity>()))
        << "trial " << trial;
    EXPECT_NEAR(qcqp.value().Objective(f), reference.value().objective,
                1e-8 * std::max(1.0, std::abs(reference.value().objective)))
        << "trial " << trial;
    // The dual's forces lie in their cones by construction.
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector3d n = problem.normals.col(j), f_j = f.segment<3>(3 * j);
      EXPECT_LE((f_j - n * n.dot(f_j)).norm(), problem.friction * n.dot(f_j) * (1 + 1e-12));
    }
  }
}

TEST(ContactDual, ReportsNotConvergedWhenItsBudgetIsTooSmall) {
  std::mt19937 rng(13);
  const ContactDualProblem problem = RandomProblem(20, 13, 1e-9, &rng);
  const ContactDualResult dual = SolveContactDual(
      problem, ContactDualPoint::Zero(13), Eigen::MatrixXd::Identity(13, 13), 1e-9, 1);
  EXPECT_FALSE(dual.converged);
  EXPECT_EQ(dual.iterations, 1);
}

}  // namespace
}  // namespace deformplan
