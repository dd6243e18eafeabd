#include "solvers/qcqp_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solvers/qcqp_kkt.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_settings.h"
#include "test/testing/contact_test_problems.h"

namespace deformplan {
namespace {

constexpr double kGravity = 9.81;

QcqpResult SolveOrDie(const QcqpProblem& problem, const QcqpSettings& settings = {},
                      const QcqpWarmStart* warm = nullptr) {
  StatusOr<QcqpResult> result = SolveQcqp(problem, settings, warm);
  CHECK(result.ok()) << result.status().message();
  return result.value();
}

void ExpectSolvedNear(const QcqpProblem& problem, const Eigen::Vector3d& expected,
                      double tolerance) {
  const QcqpResult result = SolveOrDie(problem);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  EXPECT_LE((result.forces - expected).norm(), tolerance)
      << "got " << result.forces.transpose() << ", expected " << expected.transpose();
}

TEST(QcqpSolver, ContactAtRestCarriesTheWeight) {
  const double mass = 2.0;
  // At rest: m a = 0 = m g_vec + f, so f = m g upwards (inside the cone: no tangential part).
  const Eigen::Vector3d desired(0, 0, mass * kGravity);
  ExpectSolvedNear(OneContactProblem(desired, Eigen::Vector3d::UnitZ(), 0.5, mass), desired,
                   1e-7 * desired.norm());
}

TEST(QcqpSolver, ContactPulledAwayClampsToZero) {
  const double mass = 2.0;
  // The body must accelerate down at 2 g: the ground would have to pull, so f = clamp = 0.
  const Eigen::Vector3d desired(0.3, 0, -mass * kGravity);
  ExpectSolvedNear(OneContactProblem(desired, Eigen::Vector3d::UnitZ(), 0.5, mass),
                   Eigen::Vector3d::Zero(), 1e-7 * desired.norm());
}

TEST(QcqpSolver, StickingForceInsideATiltedConeIsKept) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const double mu = 0.6;
  const Eigen::Vector3d tangent = normal.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d desired = 10 * normal + 0.9 * mu * 10 * tangent;  // 90% of the limit
  ASSERT_EQ(ProjectOntoFrictionCone(desired, normal, mu), desired);
  ExpectSolvedNear(OneContactProblem(desired, normal, mu, 1.5), desired, 1e-7 * desired.norm());
}

TEST(QcqpSolver, SlidingForceIsProjectedOntoTheConeBoundary) {
  const Eigen::Vector3d normal = Eigen::Vector3d(-0.1, 0.4, 1.0).normalized();
  const double mu = 0.4;
  const Eigen::Vector3d desired(30, -12, 20);
  const Eigen::Vector3d expected = ProjectOntoFrictionCone(desired, normal, mu);
  // Guard that the case is really sliding: the closed form moved the force onto the boundary.
  ASSERT_GT((expected - desired).norm(), 1.0);
  ASSERT_NEAR((expected - normal.dot(expected) * normal).norm(), mu * normal.dot(expected), 1e-9);
  ExpectSolvedNear(OneContactProblem(desired, normal, mu, 0.8), expected, 1e-7 * desired.norm());
}

TEST(QcqpSolver, ForceExactlyOnTheConeBoundaryStaysThere) {
  // The optimum lies on the boundary with a zero multiplier: strict complementarity fails, the
  // hardest case for an interior-point method, whose error in f is then O(√gap), not O(gap).
  // So check the objective to the gap tolerance and f by strong convexity (H = I):
  // ½ |f − f*|² ≤ F(f) − F(f*).
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  const double mu = 0.5;
  const Eigen::Vector3d desired(3, 4, 10);  // |f_t| = 5 = μ f_n
  const QcqpProblem problem = OneContactProblem(desired, normal, mu, 1.0);
  const QcqpSettings settings;
  const QcqpResult result = SolveOrDie(problem, settings);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  const double optimum = problem.Objective(desired);
  const double suboptimality = 2 * settings.gap_tolerance * std::abs(optimum);
  EXPECT_NEAR(result.objective, optimum, suboptimality);
  EXPECT_LE((result.forces - desired).norm(), std::sqrt(2 * suboptimality));
}

TEST(QcqpSolver, ForcePushedFarBeyondTheBoundaryLandsOnIt) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0, 1, 1).normalized();
  const double mu = 0.3;
  const Eigen::Vector3d desired(1e3, 0, 1);  // almost purely tangential push
  const Eigen::Vector3d expected = ProjectOntoFrictionCone(desired, normal, mu);
  ExpectSolvedNear(OneContactProblem(desired, normal, mu, 1.0), expected, 1e-7 * desired.norm());
}

// Checks the KKT conditions from the returned f, w, y with only the problem's own data:
// stationarity H f + g − w + Aᵀy = 0, f_j in the cone, w_j in the dual cone
// {|w_t| ≤ w_n / μ}, complementarity w_jᵀ f_j = 0, y ≥ 0 and y_i (b − A f)_i = 0.
void ExpectKktConditions(const QcqpProblem& problem, const QcqpResult& result, double tolerance) {
  const Eigen::VectorXd& f = result.forces;
  Eigen::VectorXd stationarity = problem.hessian().Times(f) + problem.gradient();
  for (int j = 0; j < problem.num_contacts(); ++j) {
    const Eigen::Vector3d n = problem.normals().col(j), fj = f.segment<3>(3 * j);
    const Eigen::Vector3d wj = result.contact_duals.col(j);
    const double mu = problem.friction()[j];
    stationarity.segment<3>(3 * j) -= wj;
    EXPECT_LE((fj - n.dot(fj) * n).norm(), mu * n.dot(fj) + tolerance) << "contact " << j;
    EXPECT_LE((wj - n.dot(wj) * n).norm(), n.dot(wj) / mu + tolerance) << "contact " << j;
    EXPECT_NEAR(wj.dot(fj), 0, tolerance) << "contact " << j;
  }
  if (problem.num_linear_constraints() > 0) {
    stationarity += problem.linear_rows().transpose() * result.linear_duals;
    const Eigen::VectorXd slack = problem.linear_bounds() - problem.linear_rows() * f;
    EXPECT_GE(slack.minCoeff(), -tolerance);
    EXPECT_GE(result.linear_duals.minCoeff(), -tolerance);
    EXPECT_LE(slack.cwiseProduct(result.linear_duals).cwiseAbs().maxCoeff(), tolerance);
  }
  EXPECT_LE(stationarity.cwiseAbs().maxCoeff(), tolerance);
}

TEST(QcqpSolver, KktResidualsAreBelowTolerance) {
  std::mt19937 rng(7);
  const QcqpSettings settings;
  for (int trial = 0; trial < 5; ++trial) {
    const QcqpProblem problem = RandomContactFrame(2 + 3 * trial, trial % 2 == 1, &rng);
    const QcqpResult result = SolveOrDie(problem, settings);
    ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
    const double scale = std::max(1.0, problem.gradient().cwiseAbs().maxCoeff());
    EXPECT_LE(result.dual_residual, 10 * settings.feasibility_tolerance * scale);
    EXPECT_LE(result.primal_residual, 10 * settings.feasibility_tolerance * scale);
    EXPECT_LE(result.duality_gap, 10 * settings.gap_tolerance * std::abs(result.objective));
    ExpectKktConditions(problem, result, 1e-6 * scale);
  }
}

// One contact, μ = 0.5, n = z, with n·f ≤ f_max and x-component ≥ 3: feasible iff μ f_max ≥ 3.
QcqpProblem BoundedContact(double f_max) {
  Eigen::MatrixXd rows(2, 3);
  rows << 0, 0, 1,  // n·f ≤ f_max
      -1, 0, 0;     // −f_x ≤ −3
  const Eigen::Vector2d bounds(f_max, -3);
  return QcqpProblem::Create(QcqpHessian::Dense(Eigen::Matrix3d::Identity()), Eigen::Vector3d(0, 0, -20),
                             Eigen::Vector3d::UnitZ(), Eigen::VectorXd::Constant(1, 0.5), rows,
                             bounds)
      .value();
}

TEST(QcqpSolver, FeasibleBoundedContactSatisfiesItsConstraints) {
  const QcqpProblem problem = BoundedContact(10);
  const QcqpResult result = SolveOrDie(problem);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  // The objective pulls f toward (0, 0, 20): the normal bound binds at 10, f_x binds at 3.
  EXPECT_NEAR(result.forces[2], 10, 1e-7);
  EXPECT_NEAR(result.forces[0], 3, 1e-7);
  ExpectKktConditions(problem, result, 1e-7);
}

TEST(QcqpSolver, InfeasibleTwinIsReportedPrimalInfeasible) {
  // Only f_max changed (10 → 5): now μ f_n ≤ 2.5 < 3 ≤ |f_t|.
  const QcqpResult result = SolveOrDie(BoundedContact(5));
  EXPECT_EQ(result.status, QcqpStatus::kPrimalInfeasible) << result.BriefReport();
  EXPECT_LT(result.iterations, QcqpSettings().max_iterations);
}

TEST(QcqpSolver, SemidefiniteHessianWithADescentRayIsDualInfeasible) {
  // H acts on the tangential x-component only; g pushes into the cone along n: unbounded.
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  hessian(0, 0) = 1;
  const QcqpProblem problem =
      QcqpProblem::Create(QcqpHessian::Dense(hessian), Eigen::Vector3d(0.1, 0, -1), Eigen::Vector3d::UnitZ(),
                          Eigen::VectorXd::Constant(1, 0.5))
          .value();
  EXPECT_EQ(SolveOrDie(problem).status, QcqpStatus::kDualInfeasible);
}

TEST(QcqpSolver, SemidefiniteHessianWithABoundedOptimumIsSolved) {
  // Same H, but g resists pushing: the regularized KKT still factors and f = 0.
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  hessian(0, 0) = 1;
  const QcqpProblem problem =
      QcqpProblem::Create(QcqpHessian::Dense(hessian), Eigen::Vector3d(0.1, 0, 1), Eigen::Vector3d::UnitZ(),
                          Eigen::VectorXd::Constant(1, 0.5))
          .value();
  const QcqpResult result = SolveOrDie(problem);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  EXPECT_LE(result.forces.norm(), 1e-7);
}

TEST(QcqpSolver, WarmStartFromThePreviousOuterIterationSavesIterations) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  // Tight tolerances, so that the cold and warm solutions can be compared to 1e-6: weakly
  // active cones make f converge like gap / (smallest multiplier).
  QcqpSettings settings;
  settings.feasibility_tolerance = 1e-12;
  settings.gap_tolerance = 1e-12;
  int cold_total = 0, warm_total = 0;
  for (int trial = 0; trial < 8; ++trial) {
    QcqpProblem problem = RandomContactFrame(12, false, &rng);
    const QcqpResult previous = SolveOrDie(problem, settings);
    ASSERT_EQ(previous.status, QcqpStatus::kSolved);
    // A late outer iteration changes the objective a little: g by 0.1% of its RMS entry.
    const double step = 1e-3 * problem.gradient().norm() / std::sqrt(problem.num_variables());
    const Eigen::VectorXd g =
        problem.gradient() +
        step * Eigen::VectorXd::NullaryExpr(problem.num_variables(), [&]() { return normal(rng); });
    ASSERT_TRUE(problem.UpdateObjective(problem.hessian(), g).ok());
    const QcqpResult cold = SolveOrDie(problem, settings);
    const QcqpWarmStart warm_start = QcqpWarmStart::FromResult(previous);
    const QcqpResult warm = SolveOrDie(problem, settings, &warm_start);
    ASSERT_EQ(cold.status, QcqpStatus::kSolved);
    ASSERT_EQ(warm.status, QcqpStatus::kSolved);
    EXPECT_LE((warm.forces - cold.forces).norm(), 1e-6 * cold.forces.norm());
    cold_total += cold.iterations;
    warm_total += warm.iterations;
  }
  LOG(INFO) << "iterations over 8 frames: cold " << cold_total << ", warm " << warm_total;
  EXPECT_LE(warm_total, 0.7 * cold_total);
}

// The Woodbury path (H = D + F Fᵀ with few columns) reaches the solution of the same problem
// with H formed densely, cold and warm, with and without binding linear rows.
TEST(QcqpSolver, LowRankHessianReachesTheDenseSolution) {
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  QcqpSettings settings;
  settings.feasibility_tolerance = 1e-12;
  settings.gap_tolerance = 1e-12;
  for (const int k : {1, 3, 8, 20}) {
    for (const int rank : {0, 2, 6}) {
      for (const bool bounded : {false, true}) {
        SCOPED_TRACE(testing::Message() << "k " << k << ", rank " << rank << ", bounded "
                                        << bounded);
        QcqpProblem low_rank = RandomContactFrame(k, bounded, &rng, rank);
        EXPECT_EQ(KktSystem::UseLowRank(low_rank), rank < 3 * k);  // per-contact rows only
        const QcqpResult woodbury = SolveOrDie(low_rank, settings);
        const QcqpResult dense = SolveOrDie(WithDenseHessian(low_rank), settings);
        ASSERT_EQ(woodbury.status, QcqpStatus::kSolved) << woodbury.BriefReport();
        ASSERT_EQ(dense.status, QcqpStatus::kSolved) << dense.BriefReport();
        // H ≥ 0.01 I, so the optimum is unique; equal objectives (to the gap tolerance) and the
        // KKT conditions at the Woodbury solution pin it.
        EXPECT_NEAR(woodbury.objective, dense.objective, 1e-9 * std::abs(dense.objective));
        ExpectKktConditions(low_rank, woodbury, 1e-7 * std::max(1.0, dense.forces.norm()));

        // A warm start after the objective moved a little (a late outer iteration).
        const double step = 1e-3 * low_rank.gradient().norm() / std::sqrt(3.0 * k);
        const Eigen::VectorXd g = low_rank.gradient() + step * Eigen::VectorXd::NullaryExpr(
                                                                   3 * k, [&] { return normal(rng); });
        ASSERT_TRUE(low_rank.UpdateObjective(low_rank.hessian(), g).ok());
        const QcqpWarmStart warm_start = QcqpWarmStart::FromResult(woodbury);
        const QcqpResult warm = SolveOrDie(low_rank, settings, &warm_start);
        const QcqpResult cold = SolveOrDie(WithDenseHessian(low_rank), settings);
        ASSERT_EQ(warm.status, QcqpStatus::kSolved) << warm.BriefReport();
        EXPECT_NEAR(warm.objective, cold.objective, 1e-9 * std::abs(cold.objective));
      }
    }
  }
}

TEST(QcqpSolver, LowRankHessianWithACouplingRowTakesTheDensePath) {
  std::mt19937 rng(19);
  const QcqpProblem frame = RandomContactFrame(4, false, &rng, 2);
  // Σ_j n_jᵀ f_j ≤ 10: one row over every contact's normal force.
  Eigen::MatrixXd rows(1, 12);
  for (int j = 0; j < 4; ++j) rows.block<1, 3>(0, 3 * j) = frame.normals().col(j).transpose();
  const QcqpProblem coupled = QcqpProblem::Create(frame.hessian(), frame.gradient(),
                                                  frame.normals(), frame.friction(), rows,
                                                  Eigen::VectorXd::Constant(1, 10))
                                  .value();
  EXPECT_FALSE(KktSystem::UseLowRank(coupled));
  const QcqpResult result = SolveOrDie(coupled);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  EXPECT_NEAR((rows * result.forces)(0), 10, 1e-6);  // the bound binds
  ExpectKktConditions(coupled, result, 1e-6);
}

TEST(QcqpSolver, LowRankSemidefiniteHessianStillCertifiesUnboundedness) {
  // H = diag(1, 0, 0) with no low-rank columns, g pushing into the cone: unbounded, as with
  // the dense form (SemidefiniteHessianWithADescentRayIsDualInfeasible).
  const QcqpProblem problem =
      QcqpProblem::Create(QcqpHessian::LowRank(Eigen::Vector3d(1, 0, 0), Eigen::MatrixXd(3, 0)),
                          Eigen::Vector3d(0.1, 0, -1), Eigen::Vector3d::UnitZ(),
                          Eigen::VectorXd::Constant(1, 0.5))
          .value();
  EXPECT_EQ(SolveOrDie(problem).status, QcqpStatus::kDualInfeasible);
}

TEST(QcqpSolver, RejectsAWarmStartOfTheWrongSize) {
  std::mt19937 rng(3);
  const QcqpProblem problem = RandomContactFrame(2, false, &rng);
  const QcqpWarmStart warm{Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(6)};
  const StatusOr<QcqpResult> result = SolveQcqp(problem, QcqpSettings(), &warm);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("QcqpWarmStart"), std::string::npos);
}

TEST(QcqpSolver, RejectsInvalidSettings) {
  std::mt19937 rng(3);
  const QcqpProblem problem = RandomContactFrame(2, false, &rng);
  QcqpSettings settings;
  settings.max_iterations = 0;
  const StatusOr<QcqpResult> result = SolveQcqp(problem, settings);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("max_iterations"), std::string::npos);
}

TEST(QcqpSolver, StopsAtMaxIterations) {
  std::mt19937 rng(5);
  QcqpSettings settings;
  settings.max_iterations = 2;
  const QcqpResult result = SolveOrDie(RandomContactFrame(6, false, &rng), settings);
  EXPECT_EQ(result.status, QcqpStatus::kMaxIterations);
  EXPECT_EQ(result.iterations, 2);
}

}  // namespace
}  // namespace deformplan
